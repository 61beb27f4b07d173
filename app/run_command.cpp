// `labansim run SCORE`: simulate a score with the processor network and write the frames,
// BVH, report, trace and record (docs/cli.md, docs/outputs.md, docs/record.md).
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "app/fatal.hpp"
#include "app/progress_bar.hpp"
#include "app/record_output.hpp"
#include "app/run.hpp"
#include "app/run_checks.hpp"
#include "app/run_outputs.hpp"
#include "app/streamed_outputs.hpp"
#include "app/trace_output.hpp"
#include "exporters/atomic_file.hpp"
#include "exporters/gltf.hpp"
#include "monitor/priority.hpp"
#include "network/simulation.hpp"
#include "study/metrics.hpp"

namespace labansim::app {
namespace {

using messages::Rational;

ProgressMode progress_mode(const std::string& progress) {
  return progress == "always"  ? ProgressMode::always
         : progress == "never" ? ProgressMode::never
                               : ProgressMode::automatic;
}

/// The record writer of a run that writes a record (asked for, or for the trace), attached to
/// `p.options`; nullptr when there is none; an error when its header cannot be made.
Result<std::unique_ptr<actors::RecordWriter>> recorder_of(const RunOptions& o, PreparedRun& p,
                                                          Outputs& outputs) {
  if (!outputs.record_file()) return std::unique_ptr<actors::RecordWriter>();
  auto header = record_header(
      {o.score, p.text, o.rate, o.bpm, o.policy, o.seed, o.easing, o.shape_paths, o.threads},
      p.program);
  if (!header) return failure(header.error());
  return attach_record(outputs.record_file()->stream(), header.value(), p.options);
}

/// The outputs written whole after the simulation: the trace (from the record) and glTF.
bool write_after(const network::SimulationResult& r, Outputs& outputs,
                 std::optional<exporters::AtomicFile>& gltf, const RunOptions& o) {
  if (outputs.trace) {
    outputs.record_file()->stream().flush();
    auto t = write_trace_of_record(outputs.record_file()->temporary().string(),
                                   outputs.trace->stream());
    if (!t) return std::cerr << t.error().render(), false;
  }
  if (gltf) exporters::write_run_gltf(gltf->stream(), r.figures, r.seconds_per_unit, o.gltf);
  return true;
}

}  // namespace

int run(const RunOptions& o, const Simulate& simulate) {
  auto prepared = prepare_run(o);
  if (const int* code = std::get_if<int>(&prepared)) return *code;
  PreparedRun& p = std::get<PreparedRun>(prepared);
  spdlog::info("{}: score read, {} figure(s), the score ends at {}", o.score,
               p.program.figures.size(), messages::to_string(messages::score_end(p.program)));
  network::SimulationOptions& options = p.options;
  // Every output is opened (as a temporary beside its target) before the simulation, so that
  // a path that cannot be written fails at once, and committed together after every one of
  // them was written: an error leaves no output file (docs/cli.md, "Output files").
  Outputs outputs(o);
  if (!outputs.open(p.program)) return 2;
  std::optional<exporters::AtomicFile> gltf;
  if (!o.gltf.empty() && !gltf.emplace(o.gltf).ok()) {
    std::cerr << gltf->commit().error().render();
    return 2;
  }
  ProgressBar bar(std::cerr, progress_mode(o.progress), isatty(fileno(stderr)) != 0,
                  messages::score_end(p.program));
  options.progress = [&bar](const Rational& now) { bar.update(now); };
  std::optional<exporters::AtomicFile> metrics_file;
  if (!o.metrics.empty() && !metrics_file.emplace(o.metrics).ok()) {
    std::cerr << metrics_file->commit().error().render();
    return 2;
  }
  StreamedOutputs streamed(outputs, p.program, options.frame_rate, monitor::policy_label(*p.policy));
  if (!streamed.open(p.dir)) return 2;
  streamed.attach(options);
  study::MetricsCollector metrics;
  if (metrics_file) streamed.collect(&metrics);
  options.keep_poses = gltf.has_value();  // glTF is written whole from the kept poses
  auto recorder = recorder_of(o, p, outputs);
  if (!recorder) return std::cerr << recorder.error().render(), 2;
  std::string().swap(p.text);  // in the record's header now; a long run's memory (issue 23)
  int error_exit = 2;
  auto result = simulate(p, error_exit);
  bar.finish();
  if (!result) {
    std::cerr << result.error().render();
    return error_exit;
  }
  const auto& r = result.value();
  spdlog::info("{}: {} cycles, {} frames, the last processor dormant at {}", o.score, r.cycles,
               streamed.frame_count(), messages::to_string(r.end_time));
  if (outputs.bvh.size() != r.figures.size()) return 2;  // one network per figure of the score
  if (!streamed.finish(r, o.out)) return 2;
  if (!write_after(r, outputs, gltf, o)) return 2;
  if (!outputs.commit()) return 2;
  if (gltf) {
    if (auto c = gltf->commit(); !c) return std::cerr << c.error().render(), 2;
  }
  if (metrics_file) {
    metrics_file->stream() << study::metrics_json(
        {{"score", o.score}, {"policy", o.policy}, {"parameters", p.policy->parameters()}},
        metrics.metrics(), metrics.first_actors());
    if (auto c = metrics_file->commit(); !c) return std::cerr << c.error().render(), 2;
  }
  spdlog::info("{}: outputs written in {}{}{}", o.score, o.out,
               o.trace.empty() ? "" : ", trace " + o.trace,
               o.record.empty() ? "" : ", record " + o.record);
  std::cerr << "labansim: " << o.score << ": " << r.cycles << " cycles, " << streamed.frame_count()
            << " frames, " << r.figures.size() << " figure(s), outputs in " << o.out << "\n";
  return 0;
}

void register_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd =
      app.add_subcommand("run", "Simulate a score and write frames, BVH, report and trace");
  cmd->add_option("score", o->score, "The score file (a score, a gesture .json, an LED .lbn)")
      ->required();
  cmd->add_option("--bpm", o->bpm, "LED scores: beats per minute (default LINTEL's, 124)")
      ->check(finite_number())
      ->check(CLI::Range(1.0, 10000.0));
  cmd->add_option("--rate", o->rate, "Output frames per second (default: the score's, else 25)")
      ->check(finite_number())
      ->check(CLI::Range(0.001, 10000.0));
  cmd->add_option("--out", o->out, "Output folder (default out/)");
  cmd->add_option("--frames", o->frames,
                  "Frames file (JSON Lines; default OUT/<score>.frames.jsonl)");
  cmd->add_option("--bvh", o->bvh, "BVH file (default OUT/<score>.bvh; one per figure)");
  cmd->add_option("--report", o->report, "Report file (default OUT/<score>.report.txt)");
  cmd->add_option("--trace", o->trace, "Chrome trace-event file (none unless given)");
  cmd->add_option("--record", o->record, "Lossless message record (docs/record.md; none unless given)");
  cmd->add_option("--gltf", o->gltf,
                  "glTF 2.0 file of the run (.glb binary, .gltf text; docs/outputs.md)");
  cmd->add_option("--threads", o->threads, "OS threads for the processor fibers")
      ->check(CLI::Range(1, 64));
  std::vector<std::string> names;
  for (auto n : monitor::policy_names()) names.emplace_back(n);
  cmd->add_option("--policy", o->policy, "Priority policy (§5.1; docs/priorities.md)")
      ->check(CLI::IsMember(names));
  cmd->add_option("--seed", o->seed, "Seed of the `random` policy (default 1)");
  cmd->add_option("--metrics", o->metrics,
                  "Metrics of the run as JSON (none unless given; docs/metrics.md)");
  cmd->add_option("--easing", o->easing, "§4.2 easing F")
      ->check(CLI::IsMember({"identity", "smoothstep", "smootherstep"}));
  cmd->add_option("--shape-paths", o->shape_paths,
                  "§4.2.2 shape paths: linear (straight between the points) or cubic (smoothed)")
      ->check(CLI::IsMember({"linear", "cubic"}));
  cmd->add_option("--progress", o->progress,
                  "Progress bar on stderr: auto (when stderr is a terminal and the run is long), "
                  "always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  add_run_limits(*cmd, o->limits);
  install_fatal_handlers();
  cmd->callback([o, &exit_code] {
    try {
      exit_code = run(*o, simulate);
    } catch (...) {  // the outputs' destructors have removed their files on the way here
      std::cerr << "labansim: error: "
                << fatal_message(std::current_exception(), "while running " + o->score)
                << "; no output written\n";
      exit_code = kFatalExit;
    }
  });
}

}  // namespace labansim::app
