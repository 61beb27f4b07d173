#include "network/frame_assembler.hpp"

#include <algorithm>

namespace labansim::network {

FrameAssembler::FrameAssembler(std::size_t figures, FrameSink sink, EventSink events)
    : pending_(figures), sink_(std::move(sink)), events_(std::move(events)) {}

void FrameAssembler::add(std::size_t figure, const messages::PoseRecord& pose,
                         FigureEvents events) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_[figure].push_back({pose, std::move(events)});
  std::vector<const messages::PoseRecord*> frame(pending_.size());
  std::vector<FigureEvents> reported(pending_.size());
  while (std::all_of(pending_.begin(), pending_.end(), [](const auto& q) { return !q.empty(); })) {
    for (std::size_t f = 0; f < pending_.size(); ++f) {
      frame[f] = &pending_[f].front().pose;
      reported[f] = std::move(pending_[f].front().events);
    }
    if (events_) events_(reported);
    sink_(frame);
    for (auto& q : pending_) q.pop_front();
  }
}

}  // namespace labansim::network
