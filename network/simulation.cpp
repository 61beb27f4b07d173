#include "network/simulation.hpp"

#include <algorithm>
#include <optional>

#include "actors/runtime.hpp"
#include "monitor/contact_compile.hpp"
#include "network/figure_body.hpp"
#include "network/shared_clock.hpp"

namespace labansim::network {
namespace {

using messages::Rational;

// §5.2: "Contact signs in the monitor input stream are read and interpreted at the very
// beginning of the simulation": the score's contact blocks, compiled against the figures
// standing, and the room they share (with every figure's standing pose).
void prepare_contacts(const messages::Program& program,
                      const std::vector<body::BodyDataBase>& bodies, NetworkSetup& setup) {
  const auto objects = monitor::objects_of(program);
  std::vector<body::BodyDataBase> standing = bodies;
  setup.blocks = monitor::compile_contacts(program, standing, objects, setup.end);
  bool figures_touch = false;
  for (const auto& b : setup.blocks) {
    if (b.figure_1 && b.figure_2 && *b.figure_1 != *b.figure_2) figures_touch = true;
  }
  setup.room = std::make_shared<monitor::Room>(objects, program.figures.size(), figures_touch);
  for (const auto& b : setup.blocks) {
    if (b.figure_1 && b.figure_2 && *b.figure_1 != *b.figure_2)
      setup.room->add_window(b.block.at, b.maintain ? b.block.until : std::nullopt);
  }
  for (std::size_t f = 0; f < bodies.size(); ++f) {
    monitor::Room::Pose pose;
    for (int i = 0; i < body::kJointCount; ++i)
      pose.joints[static_cast<std::size_t>(i)] = bodies[f].position(body::joint_at(i));
    for (int i = 0; i < body::kBodySegmentCount; ++i)
      pose.crosses[static_cast<std::size_t>(i)] = bodies[f].cross(body::segment_at(i));
    setup.room->set_pose(f, pose);
  }
}

// The frames the score's end asks for (and the last one), capped: a reservation, not a limit.
std::size_t expected_frames(const Rational& end, const Rational& frame_step) {
  const Rational frames = end / frame_step;
  return static_cast<std::size_t>(
      std::clamp<std::int64_t>(frames.numerator() / frames.denominator() + 2, 2, 1 << 16));
}

}  // namespace

Result<ScoreNetworks> build_networks(
    const messages::Program& program, const std::string& score_dir,
    const SimulationOptions& options,
    const std::function<std::shared_ptr<actors::InstructionEngine>()>& make_engine,
    std::shared_ptr<const monitor::PriorityPolicy> policy) {
  ScoreNetworks n;
  n.seconds_per_unit = program.settings.seconds_per_time_unit.value_or(Rational(1));
  n.frame_rate = options.frame_rate.value_or(program.settings.frame_rate.value_or(Rational(25)));
  std::vector<body::BodyDataBase> bodies;
  for (const auto& fig : program.figures) {
    auto db = make_body(fig, score_dir);
    if (!db) return failure(db.error());
    bodies.push_back(std::move(db.value()));
  }
  NetworkSetup& setup = n.setup;
  setup.policy = std::move(policy);
  setup.make_engine = make_engine;
  setup.progression.seconds_per_unit = n.seconds_per_unit;
  setup.progression.convention =
      program.settings.convention.value_or(messages::CoordinateConvention::cube);
  // Frames come every 1/rate seconds = 1/(rate * seconds per unit) time units.
  setup.frame_step = Rational(1) / (n.frame_rate * n.seconds_per_unit);
  setup.end = messages::score_end(program);
  setup.record = options.record;
  prepare_contacts(program, bodies, setup);
  for (std::size_t f = 0; f < program.figures.size(); ++f) {
    n.figures.push_back(
        std::make_unique<FigureNetwork>(program.figures[f], f, std::move(bodies[f]), setup));
    if (f < options.record_sinks.size())
      n.figures.back()->router().set_record_sink(options.record_sinks[f], options.keep_record);
    if (options.keep_poses)
      n.figures.back()->reserve_frames(expected_frames(setup.end, setup.frame_step));
  }
  return n;
}

Result<SimulationResult> simulate(
    const messages::Program& program, const std::string& score_dir,
    const SimulationOptions& options,
    const std::function<std::shared_ptr<actors::InstructionEngine>()>& make_engine,
    std::shared_ptr<const monitor::PriorityPolicy> policy) {
  auto built = build_networks(program, score_dir, options, make_engine, std::move(policy));
  if (!built) return failure(built.error());
  return run_networks(built.value(), options);
}

SimulationResult run_networks(ScoreNetworks& n, const SimulationOptions& options) {
  std::vector<std::size_t> thread_of;
  for (std::size_t f = 0; f < n.figures.size(); ++f)
    thread_of.push_back(actors::thread_of_group(f, n.figures.size(), options.threads));
  SharedClock clock(thread_of, n.setup.frame_step, options.progress);
  std::optional<FrameAssembler> assembler;
  if (options.frames) assembler.emplace(n.figures.size(), options.frames, options.events);
  for (std::size_t f = 0; f < n.figures.size(); ++f) {
    if (assembler) {
      FigureNetwork* network = n.figures[f].get();
      const bool events = static_cast<bool>(options.events);
      n.figures[f]->set_pose_sink(
          [&assembler, f, network, events](const messages::PoseRecord& p) {
            assembler->add(f, p, events ? network->take_events() : FigureEvents{});
          },
          options.keep_poses);
    } else if (!options.keep_poses) {
      n.figures[f]->set_pose_sink({}, false);
    }
  }
  std::vector<std::vector<std::function<void()>>> groups;
  for (std::size_t f = 0; f < n.figures.size(); ++f)
    groups.push_back(n.figures[f]->actors(clock.clock_of(f), options.max_cycles));
  actors::run_fiber_groups(groups, options.threads);

  SimulationResult result;
  result.seconds_per_unit = n.seconds_per_unit;
  result.frame_rate = n.frame_rate;
  for (auto& f : n.figures) {
    result.figures.push_back(f->take_result());
    const FigureResult& fr = result.figures.back();
    result.end_time = std::max(result.end_time, fr.run.end);
    result.cycles = std::max(result.cycles, fr.run.cycles);
  }
  return result;
}

}  // namespace labansim::network
