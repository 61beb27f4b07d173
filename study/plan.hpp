#pragma once
// What `labansim study` runs: every score under every policy and, for the seeded policy, every
// seed (docs/study.md). A run is one `labansim run` command line writing into its own folder,
// so that the same runs can go through local processes, GNU parallel or a Slurm array and be
// gathered by one merge (study/aggregate.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "support/result.hpp"

namespace labansim::study {

/// One run of a study.
struct StudyRun {
  /// The score's path as given.
  std::string score;
  /// The policy's name (monitor::policy_names).
  std::string policy;
  /// The seed, for the policies that take one (`random`); none for the others.
  std::optional<std::uint64_t> seed;
  /// Its folder, relative to the study's folder: runs/<score stem>/<policy>[-<seed>].
  std::string folder;

  bool operator==(const StudyRun&) const = default;
};

/// The inclusive range of seeds `--seeds` names.
struct SeedRange {
  std::uint64_t first = 1;
  std::uint64_t last = 1;
};

/// "N" or "A..B" with A <= B (decimal, at most 100000 seeds); a diagnostic naming the option
/// and what was expected otherwise.
Result<SeedRange> parse_seed_range(const std::string& text);

/// True for the policies whose runs differ by seed (`PriorityPolicy::parameters` not empty).
bool takes_seed(const std::string& policy);

/// The runs: scores in the order given, then policies in the order given, then seeds. Two
/// scores with the same file stem get folders `<stem>`, `<stem>-2`, ...
std::vector<StudyRun> plan_runs(const std::vector<std::string>& scores,
                                const std::vector<std::string>& policies, const SeedRange& seeds);

/// The run's command line, argv style: `labansim run SCORE --policy P [--seed S] --out
/// DIR/FOLDER --metrics DIR/FOLDER/metrics.json --progress never`.
std::vector<std::string> run_arguments(const std::string& binary, const std::string& study_dir,
                                       const StudyRun& run);

/// `arguments` as one POSIX shell line, each argument quoted when it needs it, stderr sent to
/// DIR/FOLDER.log (what `--emit-jobs` writes, one run a line).
std::string shell_line(const std::vector<std::string>& arguments, const std::string& log);

/// The plan file (DIR/plan.tsv): one run a line, "score\tpolicy\tseed\tfolder" (seed "-" when
/// none). `read_plan` refuses a malformed line with its file:line:col.
std::string plan_text(const std::vector<StudyRun>& runs);
Result<std::vector<StudyRun>> read_plan(const std::string& path, const std::string& text);

}  // namespace labansim::study
