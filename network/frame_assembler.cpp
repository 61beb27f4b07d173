#include "network/frame_assembler.hpp"

#include <algorithm>

namespace labansim::network {

FrameAssembler::FrameAssembler(std::size_t figures, FrameSink sink)
    : pending_(figures), sink_(std::move(sink)) {}

void FrameAssembler::add(std::size_t figure, const messages::PoseRecord& pose) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_[figure].push_back(pose);
  std::vector<const messages::PoseRecord*> frame(pending_.size());
  while (std::all_of(pending_.begin(), pending_.end(), [](const auto& q) { return !q.empty(); })) {
    for (std::size_t f = 0; f < pending_.size(); ++f) frame[f] = &pending_[f].front();
    sink_(frame);
    for (auto& q : pending_) q.pop_front();
  }
}

}  // namespace labansim::network
