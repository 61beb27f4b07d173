#pragma once
// The output frames of a run as its figures' monitors record them (§2.3 step 6, "final
// positions for the graphic processor"): figure f's record of frame k arrives by `add(f, ...)`;
// when every figure has recorded frame k, the sink gets frame k's records in score order. The
// sink sees the frames in time order, once each, whatever the threads the figures run on.
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <span>
#include <vector>

#include "messages/pose_record.hpp"

namespace labansim::network {

/// Gets the records of one output frame, one per figure in score order (valid for the call).
using FrameSink = std::function<void(std::span<const messages::PoseRecord* const> poses)>;

class FrameAssembler {
 public:
  FrameAssembler(std::size_t figures, FrameSink sink);
  /// Figure `figure`'s record of its next frame (a copy is kept until the frame is complete).
  void add(std::size_t figure, const messages::PoseRecord& pose);

 private:
  std::mutex mutex_;
  std::vector<std::deque<messages::PoseRecord>> pending_;
  FrameSink sink_;
};

}  // namespace labansim::network
