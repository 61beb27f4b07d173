#pragma once
// The text of study.csv and study.md from gathered runs (study/aggregate.hpp).
#include <string>
#include <vector>

#include "study/metrics.hpp"
#include "study/plan.hpp"

namespace labansim::study {

/// One run's metrics, in docs/metrics.md's order, then the pose difference from `paper`.
struct RunResult {
  StudyRun run;
  std::vector<Metric> metrics;
};

/// The largest distance between the same joint of two runs at the same frame.
struct PoseDifference {
  double metres = 0;
  std::string where, when;
};

/// A score's largest pose difference between two of its runs, and which two.
struct ScoreDifference {
  std::string score;
  PoseDifference difference;
  std::string first, second;
};

/// "paper", "random seed=3": how the tables name a run.
std::string label_of(const StudyRun& run);

/// A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line end.
std::string csv_field(const std::string& s);

/// Tidy CSV: a header line "score,policy,seed,metric,value,where,when", then one row per run
/// and metric in run order, values with 9 decimals, fields quoted (RFC 4180) when they hold
/// a comma, a quote or a line end.
std::string csv_table(const std::vector<RunResult>& results);

/// One table per score (metrics down, runs across, the best value of each metric in bold
/// where the metric has a better direction), its largest pose difference, and the failed runs.
std::string markdown_tables(const std::vector<RunResult>& results,
                            const std::vector<ScoreDifference>& largest,
                            const std::vector<StudyRun>& failed);

}  // namespace labansim::study
