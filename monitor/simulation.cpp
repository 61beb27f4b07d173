#include "monitor/simulation.hpp"

#include <algorithm>
#include <boost/fiber/all.hpp>
#include <filesystem>

#include "actors/joint_processor.hpp"
#include "actors/runtime.hpp"
#include "body/body_file.hpp"
#include "monitor/progression_hooks.hpp"
#include "monitor/scheduler.hpp"
#include "progression/progression_processor.hpp"

namespace labansim::monitor {

using messages::Rational;

namespace {

double to_double(const Rational& r) {
  return static_cast<double>(r.numerator()) / static_cast<double>(r.denominator());
}

// The one clock of all figures: each figure's monitor proposes its shortest delay; the agreed
// interval is the smallest proposal, cut at the next frame time. A fiber barrier, so the
// agreement is the same whichever monitor arrives first.
class Clock {
 public:
  Clock(std::size_t figures, Rational frame_step, std::function<void(const Rational&)> progress)
      : figures_(figures), frame_step_(frame_step), progress_(std::move(progress)) {}

  struct Agreement {
    bool over = true;
    Rational interval{0};
    bool frame = false;
  };

  Agreement agree(std::optional<Rational> proposal) {
    std::unique_lock<boost::fibers::mutex> lock(mutex_);
    const std::uint64_t generation = generation_;
    if (proposal && (!best_ || *proposal < *best_)) best_ = proposal;
    if (++arrived_ == figures_) {
      Agreement a;
      if (best_) {
        const Rational to_frame = next_frame_ - now_;
        a.over = false;
        a.interval = std::min(*best_, to_frame);
        now_ += a.interval;
        a.frame = now_ == next_frame_;
        if (a.frame) next_frame_ += frame_step_;
        if (progress_) progress_(now_);
      }
      last_ = a;
      arrived_ = 0;
      best_.reset();
      ++generation_;
      lock.unlock();
      all_.notify_all();
      return a;
    }
    all_.wait(lock, [&] { return generation_ != generation; });
    return last_;
  }

 private:
  std::size_t figures_;
  Rational frame_step_;
  std::function<void(const Rational&)> progress_;
  Rational now_{0};
  Rational next_frame_{frame_step_};
  boost::fibers::mutex mutex_;
  boost::fibers::condition_variable all_;
  std::size_t arrived_ = 0;
  std::uint64_t generation_ = 0;
  std::optional<Rational> best_;
  Agreement last_;
};

}  // namespace

Rational score_end(const messages::Program& program) {
  Rational end(0);
  for (const auto& fig : program.figures) {
    for (const auto& s : fig.streams) end = std::max(end, total_duration(s.stream).value_or(end));
    for (const auto& p : fig.progression.instructions) {
      if (auto d = total_duration(p.action)) end = std::max(end, p.start + *d);
    }
    for (const auto& c : fig.contacts.signs) end = std::max(end, c.time);
  }
  return end;
}

Result<body::BodyDataBase> make_body(const messages::FigureProgram& figure,
                                     const std::string& score_dir) {
  body::BodyOverrides o;
  if (figure.body_file) {
    std::filesystem::path p(*figure.body_file);
    if (p.is_relative() && !score_dir.empty()) p = std::filesystem::path(score_dir) / p;
    auto r = body::read_body_file(p.string());
    if (!r) return failure(r.error());
    o = r.value();
  }
  if (figure.height) o.height = to_double(*figure.height);
  if (figure.mass) o.mass = to_double(*figure.mass);
  auto db = body::BodyDataBase::standard(o);
  if (figure.root) db.reroot(*figure.root);
  return db;
}

Result<SimulationResult> simulate(
    const messages::Program& program, const std::string& score_dir,
    const SimulationOptions& options,
    const std::function<std::shared_ptr<actors::InstructionEngine>()>& make_engine,
    std::shared_ptr<const PriorityPolicy> policy) {
  SimulationResult result;
  result.seconds_per_unit = program.settings.seconds_per_time_unit.value_or(Rational(1));
  result.frame_rate =
      options.frame_rate.value_or(program.settings.frame_rate.value_or(Rational(25)));
  // Frames come every 1/rate seconds = 1/(rate * seconds per unit) time units.
  const Rational frame_step = Rational(1) / (result.frame_rate * result.seconds_per_unit);

  struct Network {
    std::unique_ptr<actors::Router> router;
    std::vector<std::unique_ptr<actors::JointProcessor>> processors;
    std::unique_ptr<progression::ProgressionProcessor> progression;
    std::unique_ptr<Monitor> monitor;
    std::unique_ptr<ContactProcessor> contacts;
  };
  static const messages::Stream kEmpty{};
  // §5.2: "Contact signs in the monitor input stream are read and interpreted at the very
  // beginning of the simulation".
  std::vector<body::BodyDataBase> bodies;
  for (const auto& fig : program.figures) {
    auto db = make_body(fig, score_dir);
    if (!db) return failure(db.error());
    bodies.push_back(std::move(db.value()));
  }
  const auto objects = objects_of(program);
  const Rational end = score_end(program);
  std::vector<body::BodyDataBase> standing = bodies;
  const auto blocks = compile_contacts(program, standing, objects, end);
  bool figures_touch = false;
  for (const auto& b : blocks) {
    if (b.figure_1 && b.figure_2 && *b.figure_1 != *b.figure_2) figures_touch = true;
  }
  auto room = std::make_shared<Room>(objects, program.figures.size(), figures_touch);
  for (const auto& b : blocks) {
    if (b.figure_1 && b.figure_2 && *b.figure_1 != *b.figure_2)
      room->add_window(b.block.at, b.maintain ? b.block.until : std::nullopt);
  }
  std::vector<Network> networks;
  for (std::size_t f = 0; f < program.figures.size(); ++f) {
    const auto& fig = program.figures[f];
    Result<body::BodyDataBase> db = bodies[f];
    {
      Room::Pose pose;
      for (int i = 0; i < body::kJointCount; ++i)
        pose.joints[static_cast<std::size_t>(i)] = bodies[f].position(body::joint_at(i));
      for (int i = 0; i < body::kBodySegmentCount; ++i)
        pose.crosses[static_cast<std::size_t>(i)] = bodies[f].cross(body::segment_at(i));
      room->set_pose(f, pose);
    }
    FigureResult fr{fig.name, db.value(), {}, {}, {}, {}, 0, {}};
    result.figures.push_back(std::move(fr));
    Network n;
    // A network's fibers all run on one thread (run_fiber_groups): its router needs no lock.
    n.router = std::make_unique<actors::Router>(messages::kActorCount, options.record,
                                                /*concurrent=*/false);
    std::vector<body::JointName> joints;
    for (int i = 0; i < body::kBodyJointCount; ++i) {
      const auto j = body::joint_at(i);
      const messages::Stream* stream = &kEmpty;
      for (const auto& s : fig.streams) {
        if (s.joint == j) stream = &s.stream;
      }
      n.processors.push_back(std::make_unique<actors::JointProcessor>(j, *stream, make_engine()));
      joints.push_back(j);
    }
    progression::ProgressionOptions popt;
    popt.seconds_per_unit = result.seconds_per_unit;
    popt.convention = program.settings.convention.value_or(messages::CoordinateConvention::cube);
    n.progression = std::make_unique<progression::ProgressionProcessor>(fig.progression, popt);
    auto ledger = std::make_shared<SupportLedger>();
    // §5.2.1 "the single simulation interval prior to the contact": one frame step (docs).
    n.contacts = std::make_unique<ContactProcessor>(f, blocks, room, frame_step, end);
    ContactProcessor* cp = n.contacts.get();
    CycleHooks hooks = progression_hooks(ledger);
    hooks.contacts = [cp](Monitor& m, const Rational& time) { cp->step(m, time); };
    // §5.1 heuristics 1 and 2: the supports of the progression processor's ledger and of the
    // score's support contacts, and the passive contact points. The ledger reads the pose.
    auto data_base = std::make_shared<const body::BodyDataBase*>(nullptr);
    auto context = [cp, ledger, data_base] {
      ContactContext c;
      for (const auto& s : cp->supports()) c.supporting_joints.set(body::index(s.joint));
      if (*data_base != nullptr) {
        for (auto j : ledger->supporting_joints(**data_base))
          c.supporting_joints.set(body::index(j));
      }
      for (auto j : cp->passive_points()) c.passive_contact_points.set(body::index(j));
      return c;
    };
    n.monitor = std::make_unique<Monitor>(fig.name, std::move(db.value()), joints, *n.router,
                                          make_scheduler(policy, context), hooks);
    *data_base = &n.monitor->data_base();
    n.monitor->set_contact_processor(cp);
    networks.push_back(std::move(n));
  }

  Clock clock(networks.size(), frame_step, options.progress);
  // The frames the score's end asks for (and the last one), capped: a reservation, not a limit.
  const Rational frames = score_end(program) / frame_step;
  const auto expected = static_cast<std::size_t>(
      std::clamp<std::int64_t>(frames.numerator() / frames.denominator() + 2, 2, 1 << 16));
  for (auto& n : networks) n.monitor->reserve_poses(expected);
  std::vector<std::vector<std::function<void()>>> groups(networks.size());
  std::vector<Rational> end_times(networks.size(), Rational(0));
  std::vector<std::uint64_t> cycles(networks.size(), 0);
  for (std::size_t f = 0; f < networks.size(); ++f) {
    Network& n = networks[f];
    auto& group = groups[f];
    for (auto& p : n.processors) {
      actors::JointProcessor* proc = p.get();
      actors::Router* router = n.router.get();
      group.push_back([proc, router] { proc->run(*router); });
    }
    progression::ProgressionProcessor* prog = n.progression.get();
    actors::Router* prog_router = n.router.get();
    group.push_back([prog, prog_router] { prog->run(*prog_router); });
    Monitor* m = n.monitor.get();
    ContactProcessor* cp = n.contacts.get();
    group.push_back([m, cp, &clock, &options, &end_times, &cycles, f] {
      Rational time(0), elapsed(0);
      m->start(time);
      m->record_pose(time);
      for (std::uint64_t c = 0; options.max_cycles == 0 || c < options.max_cycles; ++c) {
        auto proposal = m->begin_cycle(time, elapsed);
        // §5.2: contact times, the starts of generated approaches and `until`s begin cycles.
        if (const auto t = cp->next_time(time)) {
          if (!proposal || *t - time < *proposal) proposal = *t - time;
        }
        const auto a = clock.agree(proposal);
        if (a.over) break;
        m->run_cycle(a.interval, a.frame);
        time += a.interval;
        elapsed = a.interval;
        cycles[f] = c + 1;
      }
      end_times[f] = time;
      m->stop();
    });
  }
  actors::run_fiber_groups(groups, options.threads);

  for (std::size_t f = 0; f < networks.size(); ++f) {
    FigureResult& fr = result.figures[f];
    fr.poses = networks[f].monitor->take_poses();
    fr.events = networks[f].monitor->events();
    fr.contact_notes = networks[f].monitor->contact_notes();
    fr.record = networks[f].router->take_record();
    fr.messages = networks[f].router->message_count();
    fr.contacts = networks[f].contacts->records();
    result.end_time = std::max(result.end_time, end_times[f]);
    result.cycles = std::max(result.cycles, cycles[f]);
  }
  return result;
}

}  // namespace labansim::monitor
