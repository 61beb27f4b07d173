#include "monitor/simulation.hpp"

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
  Clock(std::size_t figures, Rational frame_step) : figures_(figures), frame_step_(frame_step) {}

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
  };
  static const messages::Stream kEmpty{};
  std::vector<Network> networks;
  for (const auto& fig : program.figures) {
    auto db = make_body(fig, score_dir);
    if (!db) return failure(db.error());
    FigureResult fr{fig.name, body::BodyDataBase::standard(), {}, {}, {}, {}, 0};
    fr.standard = db.value();
    result.figures.push_back(std::move(fr));
    Network n;
    n.router = std::make_unique<actors::Router>(messages::kActorCount, options.record);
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
    n.progression = std::make_unique<progression::ProgressionProcessor>(fig.progression, popt);
    auto ledger = std::make_shared<SupportLedger>();
    SupportSource supports = [ledger](const body::BodyDataBase& d) {
      return ledger->supporting_joints(d);
    };
    n.monitor =
        std::make_unique<Monitor>(fig.name, std::move(db.value()), joints, *n.router,
                                  make_scheduler(policy, supports), progression_hooks(ledger));
    networks.push_back(std::move(n));
  }

  Clock clock(networks.size(), frame_step);
  std::vector<std::function<void()>> actors;
  std::vector<Rational> end_times(networks.size(), Rational(0));
  std::vector<std::uint64_t> cycles(networks.size(), 0);
  for (std::size_t f = 0; f < networks.size(); ++f) {
    Network& n = networks[f];
    for (auto& p : n.processors) {
      actors::JointProcessor* proc = p.get();
      actors::Router* router = n.router.get();
      actors.push_back([proc, router] { proc->run(*router); });
    }
    progression::ProgressionProcessor* prog = n.progression.get();
    actors::Router* prog_router = n.router.get();
    actors.push_back([prog, prog_router] { prog->run(*prog_router); });
    Monitor* m = n.monitor.get();
    actors.push_back([m, &clock, &options, &end_times, &cycles, f] {
      Rational time(0), elapsed(0);
      m->start(time);
      m->record_pose(time);
      for (std::uint64_t c = 0; options.max_cycles == 0 || c < options.max_cycles; ++c) {
        const auto proposal = m->begin_cycle(time, elapsed);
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
  actors::run_fibers(actors, options.threads);

  for (std::size_t f = 0; f < networks.size(); ++f) {
    FigureResult& fr = result.figures[f];
    fr.poses = networks[f].monitor->poses();
    fr.events = networks[f].monitor->events();
    fr.contact_notes = networks[f].monitor->contact_notes();
    fr.record = networks[f].router->record();
    fr.messages = networks[f].router->message_count();
    result.end_time = std::max(result.end_time, end_times[f]);
    result.cycles = std::max(result.cycles, cycles[f]);
  }
  return result;
}

}  // namespace labansim::monitor
