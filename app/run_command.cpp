// `labansim run SCORE`: simulate a score with the processor network and write the frames,
// BVH, report and trace (docs/cli.md, docs/outputs.md).
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <unistd.h>

#include "actors/register_engine.hpp"
#include "app/budget.hpp"
#include "app/commands.hpp"
#include "app/fatal.hpp"
#include "app/input_file.hpp"
#include "app/progress_bar.hpp"
#include "app/run_checks.hpp"
#include "app/run_events.hpp"
#include "app/run_outputs.hpp"
#include "exporters/atomic_file.hpp"
#include "exporters/bvh.hpp"
#include "exporters/frames.hpp"
#include "exporters/gltf.hpp"
#include "exporters/report.hpp"
#include "exporters/spooled_file.hpp"
#include "exporters/temporaries.hpp"
#include "exporters/trace.hpp"
#include "frontends/read_program.hpp"
#include "monitor/priority.hpp"
#include "network/figure_body.hpp"
#include "network/simulation.hpp"
#include "notation/score.hpp"
#include "study/metrics.hpp"

namespace labansim::app {
namespace {

namespace fs = std::filesystem;
using messages::Rational;


std::string actor_name(messages::ActorId id) {
  if (id == messages::kMonitor) return "monitor";
  if (id == messages::kProgression) return "progression";
  return std::string(body::name(body::joint_at(id - 1)));
}

// The routers' records, figure by figure within each cycle: every send, and its receipt as
// the receiver's mailbox gave it (the routing point records both).
std::vector<exporters::MessageRecord> records_of(const network::SimulationResult& r) {
  struct Item {
    std::uint64_t cycle;
    std::size_t figure;
    const actors::RecordEntry* entry;
  };
  std::vector<std::vector<actors::RecordEntry>> entries;
  for (const auto& fig : r.figures) entries.push_back(fig.record.entries());
  std::vector<Item> items;
  for (std::size_t f = 0; f < r.figures.size(); ++f) {
    for (const auto& e : entries[f]) items.push_back({e.cycle, f, &e});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return std::tie(a.cycle, a.figure, a.entry->sequence) <
           std::tie(b.cycle, b.figure, b.entry->sequence);
  });
  std::vector<exporters::MessageRecord> out;
  std::uint64_t seq = 0;
  for (const Item& it : items) {
    const auto& e = *it.entry;
    exporters::MessageRecord sent;
    sent.sequence = seq++;
    sent.phase = exporters::MessagePhase::sent;
    sent.message = sent.sequence;
    sent.time = e.time;
    sent.cycle = e.cycle;
    sent.sender = {r.figures[it.figure].name, actor_name(e.from)};
    sent.receiver = {r.figures[it.figure].name, actor_name(e.to)};
    sent.type = e.type;
    sent.payload = e.payload;
    const bool taken = e.receipt_order.has_value();
    out.push_back(std::move(sent));
    if (!taken) continue;
    exporters::MessageRecord receipt = out.back();
    receipt.sequence = seq++;
    receipt.phase = exporters::MessagePhase::handled;
    receipt.receipt_order = *e.receipt_order;
    out.push_back(std::move(receipt));
  }
  return out;
}


std::optional<Rational> rate_of(const RunOptions& o) {
  if (o.rate <= 0) return std::nullopt;
  return messages::make_rational(static_cast<__int128>(std::llround(o.rate * 1000)), 1000);
}

/// What is refused before anything is opened: a file with no figure, a run over its budget.
Result<void> check_run(const messages::Program& program, const RunOptions& o) {
  if (program.figures.empty()) {
    Diagnostics d;
    d.add(no_figure(o.score));
    return failure(std::move(d));
  }
  return check_budget(program, o.score, rate_of(o), o.limits, !o.trace.empty());
}

/// The report's options: the defaults, and the policy for its head.
exporters::ReportOptions report_options(const std::string& policy) {
  exporters::ReportOptions options;
  options.policy = policy;
  return options;
}

/// The outputs written as the simulation produces the frames (the frames file, the BVH motion
/// lines, the report's tables and events), so that the run keeps neither frames nor events;
/// the BVH and report heads, which count what follows, are written by `finish`.
class StreamedOutputs {
 public:
  StreamedOutputs(Outputs& outputs, const messages::Program& program,
                  const std::optional<Rational>& frame_rate, const std::string& policy)
      : outputs_(outputs),
        program_(program),
        per_unit_(program.settings.seconds_per_time_unit.value_or(Rational(1))),
        rate_(frame_rate.value_or(program.settings.frame_rate.value_or(Rational(25)))),
        report_(report_options(policy)) {
    for (const auto& fig : program.figures) names_.push_back(fig.name);
    report_events_.emplace(names_);
  }

  /// The BVH writers, on each figure's standard position; false (with a message) when a body
  /// cannot be made.
  bool open(const std::string& score_dir) {
    for (const auto& fig : program_.figures) {
      auto standard = network::make_body(fig, score_dir);
      if (!standard) {
        std::cerr << standard.error().render();
        return false;
      }
      bvh_.emplace_back(messages::pose_of(standard.value(), Rational(0)),
                        messages::to_double(rate_));
    }
    return true;
  }

  /// The sinks of `options`. A frame's events are written when the next frame comes (an event
  /// of a frame's time may come from the cycle that begins then).
  void attach(network::SimulationOptions& options) {
    options.events = [this](std::span<network::FigureEvents> figures) {
      for (std::size_t f = 0; f < figures.size(); ++f) add_events(report_events_->reported(f, figures[f]));
    };
    options.frames = [this](std::span<const messages::PoseRecord* const> poses) {
      const exporters::Frame frame = exporters::frame_of(names_, poses, per_unit_);
      exporters::write_frame(outputs_.frames->stream(), frame);
      if (metrics_) metrics_->add_frame(frame);
      for (std::size_t f = 0; f < poses.size(); ++f) {
        bvh_[f].add(*poses[f], outputs_.bvh[f]->spool());
        add_events(report_events_->collisions(f, *poses[f]));
      }
      report_.add_frame(frame, outputs_.report->spool());
    };
  }

  /// What came after the last frame, the report's close, the heads; false (with a message)
  /// when a spool cannot be read back or an event came after its frame was written.
  bool finish(const network::SimulationResult& r, const std::string& out) {
    for (std::size_t f = 0; f < r.figures.size(); ++f) {
      const auto& fig = r.figures[f];
      add_events(report_events_->reported(
          f, network::FigureEvents{fig.events, fig.contacts, fig.contact_notes}));
    }
    if (metrics_) metrics_->set_cycles(r.cycles);
    report_.close(outputs_.report->spool());
    if (report_.late_events() > 0) {
      std::cerr << "labansim: internal error: " << report_.late_events()
                << " event(s) reported after their frame was written\n";
      return false;
    }
    bool read_back = true;
    for (std::size_t i = 0; i < bvh_.size(); ++i) {
      read_back = read_back && outputs_.bvh[i]->finish([&](std::ostream& o) {
        bvh_[i].write_head(o, bvh_[i].frame_count());
      });
    }
    read_back =
        read_back && outputs_.report->finish([&](std::ostream& o) { report_.write_head(o); });
    if (!read_back) std::cerr << out << ": error: cannot read back a spooled output\n";
    return read_back;
  }

  std::size_t frame_count() const { return report_.frame_count(); }
  /// Collects the run's metrics too (`--metrics`).
  void collect(study::MetricsCollector* metrics) { metrics_ = metrics; }

 private:
  void add_events(std::vector<exporters::OrderedEvent> events) {
    if (metrics_) metrics_->add_events(events);
    report_.add_events(std::move(events));
  }

  Outputs& outputs_;
  const messages::Program& program_;
  Rational per_unit_, rate_;
  std::vector<std::string> names_;
  std::vector<exporters::BvhWriter> bvh_;
  exporters::ReportWriter report_;
  std::optional<ReportEvents> report_events_;
  study::MetricsCollector* metrics_ = nullptr;
};

int run(const RunOptions& o) {
  int failed = 0;
  const auto input = read_input_or_report(o.score, o.limits.input, std::cerr, failed);
  if (!input) return failed;
  const std::string& text = *input;
  frontends::ReadOptions read_options;
  if (o.bpm > 0) read_options.bpm = messages::make_rational(std::llround(o.bpm * 1000), 1000);
  read_options.max_bytes = o.limits.input;
  auto reading = frontends::read_program(o.score, text, read_options);
  if (!reading) {
    std::cerr << reading.error().render(text);
    return 1;
  }
  std::cerr << frontends::render_warnings(reading.value().warnings, text);
  if (auto fits = check_run(reading.value().program, o); !fits) {
    std::cerr << fits.error().render(text);
    return 1;
  }
  Result<messages::Program> program(std::move(reading).value().program);
  auto policy = monitor::make_policy(o.policy, monitor::PolicyParameters{o.seed});
  const std::string policy_label = monitor::policy_label(*policy);
  const std::string policy_parameters = policy->parameters();
  actors::ExecutionOptions exec;
  exec.easing = o.easing == "smoothstep"     ? actors::Easing::smoothstep
                : o.easing == "smootherstep" ? actors::Easing::smootherstep
                                             : actors::Easing::identity;
  actors::InterpretOptions interp;
  interp.convention =
      program.value().settings.convention.value_or(messages::CoordinateConvention::cube);
  interp.shape_paths =
      o.shape_paths == "cubic" ? actors::ShapePaths::cubic : actors::ShapePaths::linear;
  network::SimulationOptions options;
  options.threads = o.threads;
  options.frame_rate = rate_of(o);
  // Every output is opened (as a temporary beside its target) before the simulation, so that
  // a path that cannot be written fails at once, and committed together after every one of
  // them was written: an error leaves no output file (docs/cli.md, "Output files").
  Outputs outputs(o);
  if (!outputs.open(program.value())) return 2;
  std::optional<exporters::AtomicFile> gltf;
  if (!o.gltf.empty() && !gltf.emplace(o.gltf).ok()) {
    std::cerr << gltf->commit().error().render();
    return 2;
  }
  std::optional<exporters::AtomicFile> metrics_file;
  if (!o.metrics.empty() && !metrics_file.emplace(o.metrics).ok()) {
    std::cerr << metrics_file->commit().error().render();
    return 2;
  }
  const std::string dir = fs::path(o.score).parent_path().string();
  ProgressBar bar(std::cerr,
                  o.progress == "always"  ? ProgressMode::always
                  : o.progress == "never" ? ProgressMode::never
                                          : ProgressMode::automatic,
                  isatty(fileno(stderr)) != 0, messages::score_end(program.value()));
  options.progress = [&bar](const Rational& now) { bar.update(now); };
  StreamedOutputs streamed(outputs, program.value(), options.frame_rate, policy_label);
  if (!streamed.open(dir)) return 2;
  streamed.attach(options);
  study::MetricsCollector metrics;
  if (metrics_file) streamed.collect(&metrics);
  options.keep_poses = gltf.has_value();  // glTF is written whole from the kept poses
  options.record = outputs.trace != nullptr;
  auto result = network::simulate(
      program.value(), dir, options,
      [&] { return std::make_shared<actors::RegisterEngine>(interp, exec); },
      std::shared_ptr<const monitor::PriorityPolicy>(std::move(policy)));
  bar.finish();
  if (!result) {
    std::cerr << result.error().render();
    return 2;
  }
  const auto& r = result.value();
  if (outputs.bvh.size() != r.figures.size()) return 2;  // one network per figure of the score
  if (!streamed.finish(r, o.out)) return 2;
  if (outputs.trace) {
    exporters::TraceOptions topt;
    topt.microseconds_per_time_unit = 1e6 * messages::to_double(r.seconds_per_unit);
    topt.policy = policy_label;
    exporters::write_trace(outputs.trace->stream(), records_of(r), topt);
  }
  if (gltf) exporters::write_run_gltf(gltf->stream(), r.figures, r.seconds_per_unit, o.gltf);
  if (!outputs.commit()) return 2;
  if (gltf) {
    if (auto c = gltf->commit(); !c) return std::cerr << c.error().render(), 2;
  }
  if (metrics_file) {
    const auto list = metrics.metrics();
    metrics_file->stream() << study::metrics_json(
        {{"score", o.score}, {"policy", o.policy}, {"parameters", policy_parameters}}, list);
    if (auto c = metrics_file->commit(); !c) return std::cerr << c.error().render(), 2;
  }
  std::cerr << "labansim: " << o.score << ": " << r.cycles << " cycles, " << streamed.frame_count()
            << " frames, " << r.figures.size() << " figure(s), outputs in " << o.out << "\n";
  return 0;
}

}  // namespace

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
  cmd->add_option("--gltf", o->gltf, "glTF 2.0 file of the run (.glb binary, .gltf text; docs/outputs.md)");
  cmd->add_option("--metrics", o->metrics, "Metrics of the run as JSON (none unless given; docs/metrics.md)");
  cmd->add_option("--threads", o->threads, "OS threads for the processor fibers")
      ->check(CLI::Range(1, 64));
  std::vector<std::string> names;
  for (auto n : monitor::policy_names()) names.emplace_back(n);
  cmd->add_option("--policy", o->policy, "Priority policy (§5.1; docs/priorities.md)")
      ->check(CLI::IsMember(names));
  cmd->add_option("--seed", o->seed, "Seed of the `random` policy (default 1)");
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
      exit_code = run(*o);
    } catch (...) {  // the outputs' destructors have removed their files on the way here
      std::cerr << "labansim: error: "
                << fatal_message(std::current_exception(), "while running " + o->score)
                << "; no output written\n";
      exit_code = kFatalExit;
    }
  });
}

}  // namespace labansim::app
