// The processor network's cost per cycle (docs/performance.md, "Processor network"): a score in
// which every joint processor is active in every cycle, run by the fiber network, against the
// same cycles executed by direct calls (the same joint and progression processors, engine,
// scheduler, data base and step 6 pose record, no fibers, no router, no messages).
#include <benchmark/benchmark.h>

#include "actors/joint_processor.hpp"
#include "actors/register_engine.hpp"
#include "monitor/scheduler.hpp"
#include "monitor/support_ledger.hpp"
#include "network/simulation.hpp"
#include "progression/progression_processor.hpp"

namespace labansim::monitor {
namespace {

using messages::Rational;
constexpr int kUnits = 4;   // time units of the score
constexpr int kRate = 250;  // frames (and cycles) per time unit

// Every joint but the root holds its place relative to its parent (a direction sign of the
// movement kind without direction: §4.2.2's hold), and the root rests: 24 processors, each
// with an active instruction every cycle.
messages::Program full_body() {
  messages::Program p;
  p.settings.frame_rate = Rational(kRate);
  messages::FigureProgram f;
  f.name = "all";
  const body::Rooting rooting;
  for (int i = 0; i < body::kBodyJointCount; ++i) {
    const auto j = body::joint_at(i);
    messages::Substream s;
    if (const auto parent = rooting.parent(j)) {
      messages::DirectionSign d;
      d.duration = Rational(kUnits);
      d.proximal_joint = *parent;
      d.kind = messages::DescriptionKind::movement;
      d.direction = messages::CoordinateTriple{messages::Horizontal::place, messages::Level::middle,
                                               messages::Sagittal::place};
      s.instructions.push_back(d);
    } else {
      s.instructions.push_back(messages::NullInstruction{Rational(kUnits)});
    }
    messages::JointStream js;
    js.joint = j;
    js.stream.elements.push_back(s);
    f.streams.push_back(js);
  }
  p.figures.push_back(f);
  return p;
}

std::shared_ptr<actors::InstructionEngine> engine() {
  return std::make_shared<actors::RegisterEngine>(actors::InterpretOptions{},
                                                  actors::ExecutionOptions{});
}

// The arms really move (a second score, since holds are one-segment MOVEs of a body that does
// not change): each wrist goes from its shoulder to a position every time unit (forward high,
// side middle, forward low, side high: two-segment MOVEs along §4.2.1 paths); the elbows
// rest; every other joint holds as in full_body, the root rests.
messages::Program arms_moving() {
  messages::Program p = full_body();
  using H = messages::Horizontal;
  using L = messages::Level;
  using S = messages::Sagittal;
  for (auto& js : p.figures[0].streams) {
    // The elbows rest (their holds would fight the wrists' MOVEs, which move them).
    if (js.joint == body::JointName::left_elbow || js.joint == body::JointName::right_elbow) {
      messages::Substream rest;
      rest.instructions.push_back(messages::NullInstruction{Rational(kUnits)});
      js.stream.elements = {rest};
      continue;
    }
    const bool left = js.joint == body::JointName::left_wrist;
    if (!left && js.joint != body::JointName::right_wrist) continue;
    const H side = left ? H::left : H::right;
    messages::Substream s;
    for (const auto& to : {messages::CoordinateTriple{H::place, L::high, S::forward},
                           messages::CoordinateTriple{side, L::middle, S::place},
                           messages::CoordinateTriple{H::place, L::low, S::forward},
                           messages::CoordinateTriple{side, L::high, S::place}}) {
      messages::DirectionSign d;
      d.duration = Rational(kUnits / 4);
      d.proximal_joint = left ? body::JointName::left_shoulder : body::JointName::right_shoulder;
      d.kind = messages::DescriptionKind::position;
      d.direction = to;
      s.instructions.push_back(d);
    }
    js.stream.elements = {s};
  }
  return p;
}

template <messages::Program (*Score)()>
void network_cycles(benchmark::State& state) {
  const auto program = Score();
  network::SimulationOptions o;
  o.threads = static_cast<int>(state.range(0));
  o.record = state.range(1) != 0;
  std::uint64_t cycles = 0, messages = 0;
  for (auto _ : state) {
    auto r = network::simulate(program, "", o, engine, make_policy("paper"));
    cycles += r.value().cycles;
    messages += r.value().figures[0].messages;
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["messages/cycle"] = static_cast<double>(messages) / static_cast<double>(cycles);
}
void BM_NetworkCycles(benchmark::State& state) { network_cycles<full_body>(state); }
void BM_NetworkMoving(benchmark::State& state) { network_cycles<arms_moving>(state); }
BENCHMARK(BM_NetworkCycles)->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NetworkMoving)->Args({1, 0})->Unit(benchmark::kMillisecond);
// Two OS threads: the rate is per wall-clock second (the main thread's CPU time would miss
// the second thread's).
BENCHMARK(BM_NetworkCycles)->Args({2, 0})->UseRealTime()->Unit(benchmark::kMillisecond);

// The same cycles by direct calls: what the monitor's six steps do (monitor.cpp and the
// progression hooks, progression_hooks.cpp), with the calls made directly instead of by
// messages: the joint processors (step 2, 4), the progression processor (steps 2, 3, 5, and
// before the first frame) with the support ledger, the scheduler with the same context, and
// step 6 (every cycle is a frame here).
template <messages::Program (*Score)()>
void direct_cycles(benchmark::State& state) {
  const auto program = Score();
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    auto db = body::BodyDataBase::standard();
    actors::DirectBodyPort port(db);
    std::vector<std::unique_ptr<actors::JointProcessor>> processors;
    for (const auto& s : program.figures[0].streams) {
      processors.push_back(std::make_unique<actors::JointProcessor>(s.joint, s.stream, engine()));
    }
    progression::ProgressionOptions popt;
    popt.seconds_per_unit = Rational(1);
    progression::ProgressionProcessor progression(program.figures[0].progression, popt);
    SupportLedger ledger;
    auto scheduler = make_scheduler(make_policy("paper"), [&ledger](const body::BodyDataBase& db) {
      ContactContext c;
      for (auto j : ledger.supporting_joints(db)) c.supporting_joints.set(body::index(j));
      return c;
    });
    Rational time(0), elapsed(0);
    auto start = std::get<messages::ProgressReport>(
        progression.handle(messages::ProgressionStart{time}, port));
    ledger.assimilate(start.contacts);
    ledger.update(time);
    std::vector<messages::PoseRecord> poses{pose_of(db, time)};
    const Rational step(1, kRate);
    for (;;) {
      db.begin_cycle();
      std::vector<messages::ActivePair> pairs;
      bool live = false;
      for (auto& p : processors) {
        auto report =
            std::get<messages::CycleReport>(p->handle(messages::BeginCycle{time, elapsed}, port));
        for (auto& a : report.active) pairs.push_back(a);
        live |= !report.dormant;
      }
      progression.handle(messages::BeginCycle{time, elapsed}, port);
      if (!live) break;
      ledger.update(time);  // step 1
      const auto order = scheduler(pairs, db);
      db.begin_step();
      auto progress = std::get<messages::ProgressReport>(
          progression.handle(messages::Progress{time, step}, port));  // step 3
      ledger.assimilate(progress.contacts);
      db.begin_step();
      for (const auto& group : order) {  // step 4
        const auto joint = (group.front() >> 24) - 1;
        processors[joint]->handle(messages::Execute{group, step}, port);
      }
      ledger.update(time + step);  // step 5
      progression.handle(messages::Balance{time + step, ledger.supports(db)}, port);
      time += step;
      poses.push_back(pose_of(db, time));  // step 6
      ledger.update(time);
      poses.back().supports = ledger.names(db);
      poses.back().support_points = ledger.supports(db);
      elapsed = step;
      ++cycles;
    }
    benchmark::DoNotOptimize(poses.back().joints[0]);
  }
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}
void BM_DirectCycles(benchmark::State& state) { direct_cycles<full_body>(state); }
void BM_DirectMoving(benchmark::State& state) { direct_cycles<arms_moving>(state); }
BENCHMARK(BM_DirectCycles)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DirectMoving)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace labansim::monitor

BENCHMARK_MAIN();
