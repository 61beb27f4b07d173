#pragma once
// The study's tables from its runs' folders (study/plan.hpp): every run's metrics.json and
// frames, gathered into study.csv (tidy: one row per score, policy, seed and metric) and
// study.md (a table per score, policies side by side, the best per metric marked, and the
// largest pose difference between two runs). The same function serves a local study and
// `--merge`, so that both give the same bytes (docs/study.md).
#include <string>
#include <vector>

#include "study/plan.hpp"

namespace labansim::study {

/// What a study gathered.
struct StudyTables {
  std::string csv;
  std::string markdown;
  /// pose_curves.csv: per run other than `paper` and per frame, the largest distance between a
  /// joint of this run and the same joint of its score's `paper` run (metres):
  /// `score,policy,seed,time,metres`, runs in plan order, frames in time order.
  std::string curves;
  /// first_actors.csv: per run and per cycle with pairs to execute, the processor the priority
  /// order served first: `score,policy,seed,time,figure,processor`, runs in plan order.
  std::string first_actors;
  /// The runs whose folder holds no readable metrics.json (a score that failed to read, a
  /// run that stopped), in plan order.
  std::vector<StudyRun> failed;
};

/// Reads every run of `runs` from `study_dir`/<folder> and makes the tables. A run's pose
/// difference from `paper` (the largest distance between the same joint of the same figure
/// at the same frame, metres) is one more metric when the study ran `paper` on its score.
StudyTables gather(const std::string& study_dir, const std::vector<StudyRun>& runs);

}  // namespace labansim::study
