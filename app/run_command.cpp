// `labansim run SCORE`: simulate a score with the processor network and write the frames,
// BVH, report and trace (docs/cli.md, docs/outputs.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "actors/register_engine.hpp"
#include "app/commands.hpp"
#include "exporters/bvh.hpp"
#include "exporters/frames.hpp"
#include "exporters/report.hpp"
#include "exporters/trace.hpp"
#include "monitor/priority.hpp"
#include "monitor/simulation.hpp"
#include "notation/score.hpp"

namespace labansim::app {
namespace {

namespace fs = std::filesystem;
using messages::Rational;

struct RunOptions {
  std::string score;
  double rate = 0;  // 0: the score's
  std::string out = "out";
  std::string frames, bvh, report, trace;
  int threads = 1;
  std::string policy = "paper";
  std::string easing = "identity";
};

double seconds_of(const Rational& t, const Rational& per_unit) {
  const Rational s = t * per_unit;
  return static_cast<double>(s.numerator()) / static_cast<double>(s.denominator());
}

std::vector<exporters::Frame> frames_of(const monitor::SimulationResult& r) {
  std::vector<exporters::Frame> out;
  if (r.figures.empty()) return out;
  for (std::size_t k = 0; k < r.figures.front().poses.size(); ++k) {
    exporters::Frame f;
    f.time = r.figures.front().poses[k].time;
    f.seconds = seconds_of(f.time, r.seconds_per_unit);
    for (const auto& fig : r.figures) {
      exporters::FigureFrame ff;
      ff.figure = fig.name;
      ff.joints = fig.poses[k].joints;
      ff.segment_crosses = fig.poses[k].crosses;
      ff.supports = fig.poses[k].supports;
      f.figures.push_back(std::move(ff));
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<exporters::ReportEvent> events_of(const monitor::SimulationResult& r) {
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
    // §6.1: the contacts the progression processor generated, made and broken.
    for (const auto& c : fig.contact_notes) {
      static constexpr const char* kParts[] = {"heel", "sole", "toe"};
      out.push_back({c.at, fig.name,
                     exporters::ContactEvent{
                         std::string(body::name(c.joint)) + ":" + kParts[static_cast<int>(c.part)],
                         "floor", c.action == messages::GeneratedContact::Action::make}});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.time < b.time; });
  return out;
}

std::string actor_name(messages::ActorId id) {
  if (id == messages::kMonitor) return "monitor";
  if (id == messages::kProgression) return "progression";
  return std::string(body::name(body::joint_at(id - 1)));
}

// The routers' records, figure by figure within each cycle, as sends with their handling.
std::vector<exporters::MessageRecord> records_of(const monitor::SimulationResult& r) {
  struct Item {
    std::uint64_t cycle;
    std::size_t figure;
    const actors::RecordEntry* entry;
  };
  std::vector<Item> items;
  for (std::size_t f = 0; f < r.figures.size(); ++f) {
    for (const auto& e : r.figures[f].record) items.push_back({e.cycle, f, &e});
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
    exporters::MessageRecord handled = sent;
    handled.sequence = seq++;
    handled.phase = exporters::MessagePhase::handled;
    out.push_back(std::move(sent));
    out.push_back(std::move(handled));
  }
  return out;
}

int run(const RunOptions& o) {
  std::ifstream in(o.score, std::ios::binary);
  if (!in) {
    std::cerr << o.score << ": error: cannot read the score\n";
    return 2;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto program = notation::read_score(text, o.score);
  if (!program) {
    std::cerr << program.error().render(text);
    return 1;
  }
  auto policy = monitor::make_policy(o.policy);
  actors::ExecutionOptions exec;
  exec.easing = o.easing == "smoothstep"     ? actors::Easing::smoothstep
                : o.easing == "smootherstep" ? actors::Easing::smootherstep
                                             : actors::Easing::identity;
  actors::InterpretOptions interp;
  interp.convention =
      program.value().settings.convention.value_or(messages::CoordinateConvention::cube);
  monitor::SimulationOptions options;
  options.threads = o.threads;
  if (o.rate > 0) {
    auto rate = messages::make_rational(static_cast<__int128>(o.rate * 1000 + 0.5), 1000);
    options.frame_rate = rate;
  }
  const std::string dir = fs::path(o.score).parent_path().string();
  auto result = monitor::simulate(
      program.value(), dir, options,
      [&] { return std::make_shared<actors::RegisterEngine>(interp, exec); },
      std::shared_ptr<const monitor::PriorityPolicy>(std::move(policy)));
  if (!result) {
    std::cerr << result.error().render();
    return 2;
  }
  const auto& r = result.value();
  const fs::path out(o.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::cerr << o.out << ": error: cannot create the output folder: " << ec.message() << "\n";
    return 2;
  }
  const std::string stem = fs::path(o.score).stem().string();
  auto path = [&](const std::string& given, const std::string& name) {
    return given.empty() ? out / name : fs::path(given);
  };
  const auto frames = frames_of(r);
  const double fps = static_cast<double>(r.frame_rate.numerator()) /
                     static_cast<double>(r.frame_rate.denominator());
  std::vector<Result<void>> written;
  written.push_back(exporters::write_frames_file(path(o.frames, stem + ".frames.jsonl"), frames));
  for (const auto& fig : r.figures) {
    const auto rest = exporters::figure_frame_of(fig.standard, fig.name);
    written.push_back(exporters::write_bvh_file(
        exporters::bvh_path_for(path(o.bvh, stem + ".bvh"), fig.name, r.figures.size()), rest,
        frames, fig.name, fps));
  }
  written.push_back(
      exporters::write_report_file(path(o.report, stem + ".report.txt"), frames, events_of(r)));
  exporters::TraceOptions topt;
  topt.microseconds_per_time_unit = 1e6 * static_cast<double>(r.seconds_per_unit.numerator()) /
                                    static_cast<double>(r.seconds_per_unit.denominator());
  written.push_back(
      exporters::write_trace_file(path(o.trace, stem + ".trace.json"), records_of(r), topt));
  for (const auto& w : written) {
    if (!w) {
      std::cerr << w.error().render();
      return 2;
    }
  }
  std::cerr << "labansim: " << o.score << ": " << r.cycles << " cycles, " << frames.size()
            << " frames, " << r.figures.size() << " figure(s), outputs in " << o.out << "\n";
  return 0;
}

}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd =
      app.add_subcommand("run", "Simulate a score and write frames, BVH, report and trace");
  cmd->add_option("score", o->score, "The score file")->required();
  cmd->add_option("--rate", o->rate, "Output frames per second (default: the score's, else 25)")
      ->check(CLI::Range(0.001, 10000.0));
  cmd->add_option("--out", o->out, "Output folder (default out/)");
  cmd->add_option("--frames", o->frames,
                  "Frames file (JSON Lines; default OUT/<score>.frames.jsonl)");
  cmd->add_option("--bvh", o->bvh, "BVH file (default OUT/<score>.bvh; one per figure)");
  cmd->add_option("--report", o->report, "Report file (default OUT/<score>.report.txt)");
  cmd->add_option("--trace", o->trace, "Chrome trace-event file (default OUT/<score>.trace.json)");
  cmd->add_option("--threads", o->threads, "OS threads for the processor fibers")
      ->check(CLI::Range(1, 64));
  std::vector<std::string> names;
  for (auto n : monitor::policy_names()) names.emplace_back(n);
  cmd->add_option("--policy", o->policy, "Priority policy (§5.1)")->check(CLI::IsMember(names));
  cmd->add_option("--easing", o->easing, "§4.2 easing F")
      ->check(CLI::IsMember({"identity", "smoothstep", "smootherstep"}));
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace labansim::app
