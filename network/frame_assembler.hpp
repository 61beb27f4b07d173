#pragma once
// The output frames of a run as its figures' monitors record them (§2.3 step 6, "final
// positions for the graphic processor"): figure f's record of frame k arrives by `add(f, ...)`;
// when every figure has recorded frame k, the sink gets frame k's records in score order. The
// sink sees the frames in time order, once each, whatever the threads the figures run on.
// With each record may come what the figure's network reported since its previous frame (its
// events, contact judgements and generated contacts, FigureEvents); an event sink gets them
// for every figure just before the frame they came with.
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <span>
#include <vector>

#include "messages/pose_record.hpp"
#include "monitor/contact_processor.hpp"
#include "monitor/monitor.hpp"

namespace labansim::network {

/// Gets the records of one output frame, one per figure in score order (valid for the call).
using FrameSink = std::function<void(std::span<const messages::PoseRecord* const> poses)>;

/// What one figure's network reported between two of its frames, in the order it reported
/// them (the monitor's events, the §5.2 contact judgements, the §6.1 generated contacts).
struct FigureEvents {
  std::vector<monitor::TimedEvent> events;
  std::vector<monitor::ContactRecord> contacts;
  std::vector<messages::GeneratedContact> contact_notes;
  std::vector<monitor::FirstActor> first_actors;
};

/// Gets what every figure reported up to one output frame, in score order, before the frame
/// itself goes to the FrameSink.
using EventSink = std::function<void(std::span<FigureEvents> figures)>;

class FrameAssembler {
 public:
  FrameAssembler(std::size_t figures, FrameSink sink, EventSink events = {});
  /// Figure `figure`'s record of its next frame and what it reported since its previous one
  /// (copies are kept until the frame is complete).
  void add(std::size_t figure, const messages::PoseRecord& pose, FigureEvents events = {});

 private:
  struct Pending {
    messages::PoseRecord pose;
    FigureEvents events;
  };
  std::mutex mutex_;
  std::vector<std::deque<Pending>> pending_;
  FrameSink sink_;
  EventSink events_;
};

}  // namespace labansim::network
