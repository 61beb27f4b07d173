#include "network/stepping.hpp"

#include <boost/fiber/operations.hpp>

namespace labansim::network {

Result<std::unique_ptr<SteppingNetwork>> SteppingNetwork::make(
    const messages::Program& program, std::size_t figure, const std::string& score_dir,
    const std::function<std::shared_ptr<actors::InstructionEngine>()>& make_engine,
    std::shared_ptr<const monitor::PriorityPolicy> policy) {
  auto built =
      build_networks(program, score_dir, SimulationOptions{}, make_engine, std::move(policy));
  if (!built) return failure(built.error());
  return std::unique_ptr<SteppingNetwork>(new SteppingNetwork(std::move(built.value()), figure));
}

SteppingNetwork::SteppingNetwork(ScoreNetworks networks, std::size_t figure)
    : networks_(std::move(networks)),
      network_(networks_.figures.at(figure).get()),
      clock_(std::vector<std::size_t>{0}, networks_.setup.frame_step, {}) {
  network_->router().set_gate(this);
  auto bodies = network_->actors(clock_.clock_of(0), SimulationOptions{}.max_cycles);
  ids_ = network_->actor_ids();
  done_.assign(bodies.size(), false);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    fibers_.emplace_back([this, i, body = std::move(bodies[i])] {
      body();
      done_[i] = true;
      ++returned_;
    });
  }
}

SteppingNetwork::~SteppingNetwork() {
  run_to_end();
  for (auto& f : fibers_) f.join();
}

void SteppingNetwork::settle() {
  for (;;) {
    bool waits = true;
    for (std::size_t i = 0; i < ids_.size() && waits; ++i)
      waits = done_[i] || network_->router().waiting(ids_[i]);
    if (waits) return;
    boost::this_fiber::yield();
  }
}

const actors::Envelope* SteppingNetwork::next() {
  settle();
  return held_.empty() ? nullptr : held_.front().get();
}

bool SteppingNetwork::deliver() {
  settle();
  if (held_.empty()) return false;
  actors::Letter l = std::move(held_.front());
  held_.pop_front();
  network_->router().deliver(std::move(l));
  settle();
  return true;
}

void SteppingNetwork::run_to_end() {
  while (deliver()) {
  }
}

}  // namespace labansim::network
