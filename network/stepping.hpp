#pragma once
// One figure's network run one message at a time, after CAF's deterministic test fixture: every
// message an actor sends is held at the routing point (recorded as in any run, not yet
// delivered); `deliver` hands the oldest held message to its receiver and runs the network on
// the calling thread until every actor waits for a message again, or has returned. What the
// network computes is what `simulate` computes (every exchange is a request and its reply
// through the monitor; the record is ordered by its key), so a test can follow the messages
// between actors in order and still get the run's poses and record.
#include <boost/fiber/fiber.hpp>
#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "network/shared_clock.hpp"
#include "network/simulation.hpp"

namespace labansim::network {

class SteppingNetwork final : private actors::Gate {
 public:
  /// The network of figure number `figure` of `program` (the other figures are not run: a
  /// score whose figures touch each other is not for this fixture). `program` must outlive the
  /// network (its processors read their streams). Its fibers start on the calling thread; the
  /// first messages are held once `deliver` or `next` is first called.
  static Result<std::unique_ptr<SteppingNetwork>> make(
      const messages::Program& program, std::size_t figure, const std::string& score_dir,
      const std::function<std::shared_ptr<actors::InstructionEngine>()>& make_engine,
      std::shared_ptr<const monitor::PriorityPolicy> policy);
  SteppingNetwork(const SteppingNetwork&) = delete;
  SteppingNetwork& operator=(const SteppingNetwork&) = delete;
  /// Delivers whatever is still held, so that every actor returns, and joins the fibers.
  ~SteppingNetwork() override;

  /// The oldest message sent and not yet delivered, once the network waits; nullptr when
  /// nothing is held (the run is over).
  const actors::Envelope* next();
  /// Delivers `next()` and runs the network until it waits again. False when nothing was held.
  bool deliver();
  /// Delivers every message until the run is over.
  void run_to_end();
  /// Every actor has returned.
  bool finished() const { return returned_ == fibers_.size(); }
  /// The run's results (after `run_to_end`).
  FigureResult take_result() { return network_->take_result(); }

 private:
  SteppingNetwork(ScoreNetworks networks, std::size_t figure);
  void hold(actors::Letter&& l) override { held_.push_back(std::move(l)); }
  /// Yields to the network's fibers until each waits in its mailbox or has returned.
  void settle();

  ScoreNetworks networks_;
  FigureNetwork* network_;
  SharedClock clock_;
  std::deque<actors::Letter> held_;
  std::vector<boost::fibers::fiber> fibers_;
  std::vector<messages::ActorId> ids_;  // the actor of each fiber
  std::size_t returned_ = 0;
  std::vector<bool> done_;
};

}  // namespace labansim::network
