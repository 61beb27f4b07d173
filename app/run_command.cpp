// `labansim run SCORE`: simulate a score with the processor network and write the frames,
// BVH, report and trace (docs/cli.md, docs/outputs.md).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "actors/register_engine.hpp"
#include "app/commands.hpp"
#include "app/progress_bar.hpp"
#include "app/record_output.hpp"
#include "app/run.hpp"
#include "app/trace_output.hpp"
#include "exporters/atomic_file.hpp"
#include "exporters/bvh.hpp"
#include "exporters/frames.hpp"
#include "exporters/report.hpp"
#include "exporters/trace.hpp"
#include "frontends/read_program.hpp"
#include "monitor/priority.hpp"
#include "network/simulation.hpp"
#include "notation/score.hpp"

namespace labansim::app {
namespace {

namespace fs = std::filesystem;
using messages::Rational;


std::vector<exporters::ReportEvent> events_of(const network::SimulationResult& r) {
  using K = messages::InstructionEvent::Kind;
  std::vector<exporters::ReportEvent> out;
  for (const auto& fig : r.figures) {
    std::size_t pose = 0;
    for (const auto& e : fig.events) {
      // Collisions of the poses recorded up to this event's time come first.
      for (; pose < fig.poses.size() && fig.poses[pose].time <= e.time; ++pose) {
        for (const auto& c : fig.poses[pose].collisions) {
          out.push_back({fig.poses[pose].time, fig.name, exporters::CollisionEvent{c}});
        }
      }
      const std::string processor(body::name(e.event.processor));
      switch (e.event.kind) {
        case K::started:
          out.push_back(
              {e.time, fig.name,
               exporters::InstructionStarted{processor, e.event.instruction, "", Rational(0)}});
          break;
        case K::finished:
          out.push_back({e.time, fig.name,
                         exporters::InstructionFinished{processor, e.event.instruction, "", true}});
          break;
        case K::limit:
          if (e.event.limit) {
            out.push_back({e.time, fig.name,
                           exporters::limit_event_of(*e.event.limit, processor, e.event.instruction,
                                                     e.event.residual)});
            break;
          }
          [[fallthrough]];
        case K::refused:
          out.push_back({e.time, fig.name,
                         exporters::NoteEvent{(e.event.kind == K::limit ? "limit: " : "refused: ") +
                                              processor + " " + e.event.instruction + ": " +
                                              e.event.detail}});
          break;
      }
    }
    for (; pose < fig.poses.size(); ++pose) {
      for (const auto& c : fig.poses[pose].collisions) {
        out.push_back({fig.poses[pose].time, fig.name, exporters::CollisionEvent{c}});
      }
    }
    // §5.2: contacts made, maintained, broken and failed, with their distances.
    for (const auto& c : fig.contacts) {
      exporters::ContactEvent ce;
      ce.point = c.place_1;
      ce.with = c.place_2;
      ce.made = c.status != monitor::ContactRecord::Status::failed;
      ce.status = std::string(monitor::name(c.status));
      ce.distance = c.distance;
      ce.angle = c.angle;
      ce.limit = c.limit;
      out.push_back({c.time, fig.name, ce});
    }
    // §6.1: the contacts the progression processor generated, made and broken.
    for (const auto& c : fig.contact_notes) {
      static constexpr const char* kParts[] = {"heel", "sole", "toe"};
      exporters::ContactEvent ce;
      // A kneel's knee (progression/kneel.cpp) is named as the frames' supports name it.
      const bool knee =
          c.joint == body::JointName::left_knee || c.joint == body::JointName::right_knee;
      ce.point = std::string(body::name(c.joint)) + ":" +
                 (knee ? "knee" : kParts[static_cast<int>(c.part)]);
      ce.with = "floor";
      ce.made = c.action == messages::GeneratedContact::Action::make;
      out.push_back({c.at, fig.name, ce});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.time < b.time; });
  return out;
}

/// The run's output files, each an AtomicFile: opened before the simulation, committed together.
/// Destroyed uncommitted (any error), the temporaries go, and so does an output folder that this
/// run created and left empty.
class Outputs {
 public:
  explicit Outputs(const RunOptions& o) : o_(o) {}
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;
  ~Outputs() {
    if (committed_) return;
    frames.reset();
    bvh.clear();
    report.reset();
    trace.reset();
    record.reset();
    scratch_record.reset();
    std::error_code ec;
    if (!created_.empty() && fs::is_empty(created_, ec)) fs::remove(created_, ec);
  }

  /// Creates the output folder if needed and every temporary; false (with a message on stderr)
  /// when one cannot be made.
  bool open(const messages::Program& program) {
    const fs::path out(o_.out);
    std::error_code ec;
    if (!fs::exists(out, ec)) {
      fs::create_directories(out, ec);
      if (ec) {
        std::cerr << o_.out << ": error: cannot create the output folder: " << ec.message() << "\n";
        return false;
      }
      created_ = out;
    }
    const std::string stem = fs::path(o_.score).stem().string();
    auto path = [&](const std::string& given, const std::string& name) {
      return given.empty() ? out / name : fs::path(given);
    };
    frames = std::make_unique<exporters::AtomicFile>(path(o_.frames, stem + ".frames.jsonl"));
    for (const auto& fig : program.figures)
      bvh.push_back(std::make_unique<exporters::AtomicFile>(
          exporters::bvh_path_for(path(o_.bvh, stem + ".bvh"), fig.name, program.figures.size())));
    report = std::make_unique<exporters::AtomicFile>(path(o_.report, stem + ".report.txt"));
    if (!o_.trace.empty()) trace = std::make_unique<exporters::AtomicFile>(o_.trace);
    if (!o_.record.empty()) record = std::make_unique<exporters::AtomicFile>(o_.record);
    // The trace is written from a record: a temporary one, never committed, when none is asked.
    if (!o_.trace.empty() && !record)
      scratch_record = std::make_unique<exporters::AtomicFile>(o_.trace + ".record");
    if (scratch_record && !scratch_record->ok()) std::cerr << scratch_record->commit().error().render();
    if (scratch_record && !scratch_record->ok()) return false;
    bool ok = true;
    for (exporters::AtomicFile* f : all()) {
      if (f->ok()) continue;
      std::cerr << f->commit().error().render();  // the reason it could not be opened
      ok = false;
    }
    return ok;
  }

  /// Checks every stream, then renames every temporary over its target.
  bool commit() {
    for (exporters::AtomicFile* f : all()) {
      f->stream().flush();
      if (!f->stream()) {
        std::cerr << f->target().string() << ": error: cannot write the output\n";
        return false;
      }
    }
    for (exporters::AtomicFile* f : all()) {
      if (auto c = f->commit(); !c) {
        std::cerr << c.error().render();
        return false;
      }
    }
    committed_ = true;
    return true;
  }

  std::unique_ptr<exporters::AtomicFile> frames, report, trace, record, scratch_record;
  /// The record the run writes (asked for, or the trace's), or nullptr.
  exporters::AtomicFile* record_file() { return record ? record.get() : scratch_record.get(); }
  std::vector<std::unique_ptr<exporters::AtomicFile>> bvh;

 private:
  std::vector<exporters::AtomicFile*> all() {
    std::vector<exporters::AtomicFile*> v{frames.get()};
    for (auto& b : bvh) v.push_back(b.get());
    v.push_back(report.get());
    if (trace) v.push_back(trace.get());
    if (record) v.push_back(record.get());
    return v;
  }

  const RunOptions& o_;
  fs::path created_;
  bool committed_ = false;
};

}  // namespace

std::variant<PreparedRun, int> prepare_run(const RunOptions& o) {
  std::string text;
  if (o.score_text) {
    text = *o.score_text;
  } else {
    std::ifstream in(o.score, std::ios::binary);
    if (!in) {
      std::cerr << o.score << ": error: cannot read the score\n";
      return 2;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  frontends::ReadOptions read_options;
  if (o.bpm > 0) read_options.bpm = messages::make_rational(std::llround(o.bpm * 1000), 1000);
  auto reading = frontends::read_program(o.score, text, read_options);
  if (!reading) {
    std::cerr << reading.error().render(text);
    return 1;
  }
  std::cerr << frontends::render_warnings(reading.value().warnings, text);
  Result<messages::Program> program(std::move(reading).value().program);
  auto policy = monitor::make_policy(o.policy);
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
  options.record = false;
  if (o.rate > 0) {
    auto rate = messages::make_rational(static_cast<__int128>(std::llround(o.rate * 1000)), 1000);
    options.frame_rate = rate;
  }
  const std::string dir = fs::path(o.score).parent_path().string();
  return PreparedRun{text, std::move(program).value(),
                     [interp, exec] { return std::make_shared<actors::RegisterEngine>(interp, exec); },
                     std::shared_ptr<const monitor::PriorityPolicy>(std::move(policy)), options, dir};
}

Result<network::SimulationResult> simulate(PreparedRun& p, int&) {
  return network::simulate(p.program, p.dir, p.options, p.make_engine, p.policy);
}

int run(const RunOptions& o, const Simulate& simulate) {
  auto prepared = prepare_run(o);
  if (const int* code = std::get_if<int>(&prepared)) return *code;
  PreparedRun& p = std::get<PreparedRun>(prepared);
  spdlog::info("{}: score read, {} figure(s), the score ends at {}", o.score, p.program.figures.size(),
               messages::to_string(messages::score_end(p.program)));
  network::SimulationOptions& options = p.options;
  const std::string& text = p.text;
  const messages::Program& program = p.program;
  // Every output is opened (as a temporary beside its target) before the simulation, so that
  // a path that cannot be written fails at once, and committed together after every one of
  // them was written: an error leaves no output file (docs/cli.md, "Output files").
  Outputs outputs(o);
  if (!outputs.open(program)) return 2;
  ProgressBar bar(std::cerr,
                  o.progress == "always"  ? ProgressMode::always
                  : o.progress == "never" ? ProgressMode::never
                                          : ProgressMode::automatic,
                  isatty(fileno(stderr)) != 0, messages::score_end(program));
  options.progress = [&bar](const Rational& now) { bar.update(now); };
  std::unique_ptr<actors::RecordWriter> recorder;
  if (outputs.record_file()) {
    auto header = record_header({o.score, text, o.rate, o.bpm, o.policy, o.easing, o.shape_paths,
                                 o.threads}, program);
    if (!header) return std::cerr << header.error().render(), 2;
    recorder = attach_record(outputs.record_file()->stream(), header.value(), options);
  }
  // The frames file is written as the simulation produces the frames.
  std::vector<std::string> names;
  for (const auto& fig : program.figures) names.push_back(fig.name);
  const Rational per_unit = program.settings.seconds_per_time_unit.value_or(Rational(1));
  std::size_t frame_count = 0;
  options.frames = [&](std::span<const messages::PoseRecord* const> poses) {
    exporters::write_frame(outputs.frames->stream(), exporters::frame_of(names, poses, per_unit));
    ++frame_count;
  };
  int error_exit = 2;
  auto result = simulate(p, error_exit);
  bar.finish();
  if (!result) {
    std::cerr << result.error().render();
    return error_exit;
  }
  const auto& r = result.value();
  spdlog::info("{}: {} cycles, {} frames, the last processor dormant at {}", o.score, r.cycles,
               frame_count, messages::to_string(r.end_time));
  const auto frames = exporters::frames_of(r.figures, r.seconds_per_unit);
  const double fps = messages::to_double(r.frame_rate);
  if (outputs.bvh.size() != r.figures.size()) return 2;  // one network per figure of the score
  for (std::size_t i = 0; i < r.figures.size(); ++i) {
    const auto& fig = r.figures[i];
    exporters::write_bvh(outputs.bvh[i]->stream(), messages::pose_of(fig.standard, Rational(0)),
                         fig.poses, fps);
  }
  exporters::write_report(outputs.report->stream(), frames, events_of(r));
  if (outputs.trace) {
    outputs.record_file()->stream().flush();
    auto t = write_trace_of_record(outputs.record_file()->temporary().string(), outputs.trace->stream());
    if (!t) return std::cerr << t.error().render(), 2;
  }
  if (!outputs.commit()) return 2;
  spdlog::info("{}: outputs written in {}{}{}", o.score, o.out, o.trace.empty() ? "" : ", trace " + o.trace,
               o.record.empty() ? "" : ", record " + o.record);
  std::cerr << "labansim: " << o.score << ": " << r.cycles << " cycles, " << frame_count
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
      ->check(CLI::Range(1.0, 10000.0));
  cmd->add_option("--rate", o->rate, "Output frames per second (default: the score's, else 25)")
      ->check(CLI::Range(0.001, 10000.0));
  cmd->add_option("--out", o->out, "Output folder (default out/)");
  cmd->add_option("--frames", o->frames,
                  "Frames file (JSON Lines; default OUT/<score>.frames.jsonl)");
  cmd->add_option("--bvh", o->bvh, "BVH file (default OUT/<score>.bvh; one per figure)");
  cmd->add_option("--report", o->report, "Report file (default OUT/<score>.report.txt)");
  cmd->add_option("--trace", o->trace, "Chrome trace-event file (default: none)");
  cmd->add_option("--record", o->record, "Lossless message record (docs/record.md; default: none)");
  cmd->add_option("--threads", o->threads, "OS threads for the processor fibers")
      ->check(CLI::Range(1, 64));
  std::vector<std::string> names;
  for (auto n : monitor::policy_names()) names.emplace_back(n);
  cmd->add_option("--policy", o->policy, "Priority policy (§5.1)")->check(CLI::IsMember(names));
  cmd->add_option("--easing", o->easing, "§4.2 easing F")
      ->check(CLI::IsMember({"identity", "smoothstep", "smootherstep"}));
  cmd->add_option("--shape-paths", o->shape_paths,
                  "§4.2.2 shape paths: linear (straight between the points) or cubic (smoothed)")
      ->check(CLI::IsMember({"linear", "cubic"}));
  cmd->add_option("--progress", o->progress,
                  "Progress bar on stderr: auto (when stderr is a terminal and the run is long), "
                  "always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  cmd->callback([o, &exit_code] { exit_code = run(*o, simulate); });
}

}  // namespace labansim::app
