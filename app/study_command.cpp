// `labansim study SCORE... --policy a,b --seeds A..B --jobs N --out DIR`: every score under
// every policy (and seed), each run a `labansim run` child process, gathered into
// DIR/study.csv and DIR/study.md; `--emit-jobs FILE` writes the runs' command lines instead,
// `--merge DIR...` gathers runs made elsewhere (docs/study.md, docs/cli.md).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.hpp"
#include "app/progress_bar.hpp"
#include "app/run_checks.hpp"
#include "app/study_runner.hpp"
#include "exporters/atomic_file.hpp"
#include "monitor/priority.hpp"
#include "study/aggregate.hpp"
#include "study/tables.hpp"

namespace labansim::app {
namespace {

namespace fs = std::filesystem;

struct StudyOptions {
  std::vector<std::string> scores;
  std::string policies;  // comma separated; empty: every policy
  std::string seeds = "1";
  int jobs = 1;
  std::string out;
  std::string emit_jobs;
  std::vector<std::string> merge;
  std::string progress = "auto";
};

/// The policies named by `list` (every policy when empty); a message naming the known ones
/// for an unknown one.
std::optional<std::vector<std::string>> policies_of(const std::string& list) {
  std::vector<std::string> out;
  if (list.empty()) {
    for (auto n : monitor::policy_names()) out.emplace_back(n);
    return out;
  }
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (monitor::make_policy(name)) {
      out.push_back(name);
      continue;
    }
    std::string known;
    for (auto n : monitor::policy_names()) known += (known.empty() ? "" : ", ") + std::string(n);
    std::cerr << "--policy: error: unknown policy \"" << name << "\"\n  expected one of: " << known
              << "\n";
    return std::nullopt;
  }
  return out;
}

/// Writes `text` to `path` atomically; false (with the reason on stderr) when it cannot.
bool write_atomically(const fs::path& path, const std::string& text) {
  auto written = exporters::write_file_atomically(path, [&](std::ostream& o) { o << text; });
  if (!written) std::cerr << written.error().render();
  return static_cast<bool>(written);
}

/// Gathers `runs` from `dir` and writes OUT/study.csv, OUT/study.md, OUT/pose_curves.csv and
/// OUT/first_actors.csv, all or none;
/// reports the failed runs. Exit status: 0, 1 when a run failed, 2 when a table cannot be
/// written.
int gather_and_write(const std::string& dir, const std::vector<study::StudyRun>& runs,
                     const fs::path& out) {
  const study::StudyTables tables = study::gather(dir, runs);
  exporters::AtomicFile csv(out / "study.csv"), md(out / "study.md"),
      curves(out / "pose_curves.csv"), firsts(out / "first_actors.csv");
  for (auto* f : {&csv, &md, &curves, &firsts}) {
    if (!f->ok()) return std::cerr << f->commit().error().render(), 2;
  }
  csv.stream() << tables.csv;
  md.stream() << tables.markdown;
  curves.stream() << tables.curves;
  firsts.stream() << tables.first_actors;
  for (auto* f : {&csv, &md, &curves, &firsts}) {
    if (auto c = f->commit(); !c) return std::cerr << c.error().render(), 2;
  }
  for (const auto& f : tables.failed) {
    std::cerr << "labansim: study: " << f.score << " under " << study::label_of(f)
              << " failed (its diagnostics: " << (fs::path(dir) / (f.folder + ".log")).string()
              << ")\n";
  }
  std::cerr << "labansim: study: " << runs.size() << " runs, " << tables.failed.size()
            << " failed; " << (out / "study.csv").string() << ", " << (out / "study.md").string()
            << "\n";
  return tables.failed.empty() ? 0 : 1;
}

int merge(const StudyOptions& o) {
  std::vector<study::StudyRun> runs;
  for (const auto& dir : o.merge) {
    const fs::path plan = fs::path(dir) / "plan.tsv";
    std::ifstream in(plan, std::ios::binary);
    if (!in) return std::cerr << plan.string() << ": error: cannot read the study's plan\n", 2;
    std::stringstream text;
    text << in.rdbuf();
    auto read = study::read_plan(plan.string(), text.str());
    if (!read) return std::cerr << read.error().render(text.str()), 2;
    for (auto r : read.value()) {
      r.folder = (fs::path(dir) / r.folder).lexically_normal().string();
      runs.push_back(std::move(r));
    }
  }
  const fs::path out = o.out.empty() ? fs::path(o.merge.front()) : fs::path(o.out);
  if (auto made = make_output_folder(out); !made) return std::cerr << made.error().render(), 2;
  return gather_and_write(".", runs, out);
}

int study_command(const StudyOptions& o) {
  if (!o.merge.empty()) return merge(o);
  const auto policies = policies_of(o.policies);
  if (!policies) return 2;
  const auto seeds = study::parse_seed_range(o.seeds);
  if (!seeds) return std::cerr << seeds.error().render(), 2;
  if (o.scores.empty() || o.out.empty()) {
    std::cerr << "labansim study: error: give the scores and --out DIR (or --merge DIR...)\n";
    return 2;
  }
  const auto runs = study::plan_runs(o.scores, *policies, seeds.value());
  const fs::path out = fs::absolute(o.out).lexically_normal();
  if (auto made = make_output_folder(out); !made) return std::cerr << made.error().render(), 2;
  std::error_code ec;
  const std::string binary = fs::read_symlink("/proc/self/exe", ec).string();
  std::vector<ChildCommand> commands;
  for (const auto& r : runs) {
    study::StudyRun absolute = r;
    absolute.score = fs::absolute(r.score).lexically_normal().string();
    fs::create_directories((out / r.folder).parent_path(), ec);
    commands.push_back({study::run_arguments(binary, out.string(), absolute),
                        (out / (r.folder + ".log")).string()});
  }
  if (!write_atomically(out / "plan.tsv", study::plan_text(runs))) return 2;
  if (!o.emit_jobs.empty()) {
    std::string lines;
    for (const auto& c : commands) lines += study::shell_line(c.arguments, c.log) + "\n";
    return write_atomically(o.emit_jobs, lines) ? 0 : 2;
  }
  ProgressBar bar(std::cerr,
                  o.progress == "always"  ? ProgressMode::always
                  : o.progress == "never" ? ProgressMode::never
                                          : ProgressMode::automatic,
                  isatty(fileno(stderr)) != 0, messages::Rational(static_cast<long>(runs.size())));
  std::size_t finished = 0;
  run_children(commands, o.jobs, [&](std::size_t, int) {
    bar.update(messages::Rational(static_cast<long>(++finished)));
  });
  bar.finish();
  return gather_and_write(out.string(), runs, out);
}

}  // namespace

void register_study_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "study", "Run scores under several priority policies and compare them (docs/study.md)");
  cmd->add_option("scores", o->scores, "The score files");
  cmd->add_option("--policy", o->policies,
                  "Policies, comma separated (default: every one; docs/priorities.md)");
  cmd->add_option("--seeds", o->seeds, "Seeds of the seeded policies: N or A..B (default 1)");
  cmd->add_option("--jobs", o->jobs, "Runs at once, each a process (default 1)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", o->out, "The study's folder (runs/, plan.tsv, study.csv, study.md)");
  cmd->add_option("--emit-jobs", o->emit_jobs,
                  "Write the runs' command lines to FILE (one a line, for GNU parallel or a "
                  "Slurm array) instead of running them");
  cmd->add_option("--merge", o->merge, "Gather the runs of these study folders")->expected(1, -1);
  cmd->add_option("--progress", o->progress, "Progress bar on stderr: auto, always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  cmd->callback([o, &exit_code] { exit_code = study_command(*o); });
}

}  // namespace labansim::app
