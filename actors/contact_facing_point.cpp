#include "actors/contact_facing_point.hpp"

#include <algorithm>
#include <iterator>
#include <optional>
#include <vector>

#include "actors/contact_achievement.hpp"
#include "actors/contact_facing.hpp"

namespace labansim::actors {

using body::Vec3;

namespace {

// The room crosses of the segments from the joint `from` down to `segment` (top first), kept
// so that a trial can be taken back. Empty when `from` is not proximal to the segment.
struct ChainPose {
  std::vector<std::pair<body::SegmentName, body::Mat3>> crosses;
};

ChainPose save_chain(BodyPort& port, body::JointName from, body::SegmentName segment) {
  ChainPose out;
  const body::Rooting& rooting = port.rooting();
  std::vector<body::SegmentName> down{segment};
  for (body::JointName j = port.segment(segment).proximal; j != from;) {
    const auto s = rooting.proximal_segment(j);
    const auto p = rooting.parent(j);
    if (!s || !p) return {};
    down.push_back(*s);
    j = *p;
  }
  for (auto it = down.rbegin(); it != down.rend(); ++it)
    out.crosses.emplace_back(*it, port.cross(*it));
  return out;
}

// Puts the saved segments back, top first, each by one ROTATE about its proximal joint (the
// data base still checks every limit; the saved pose was admissible).
void restore_chain(BodyPort& port, const ChainPose& saved, StepReport& report) {
  for (const auto& [segment, frame] : saved.crosses) {
    Vec3 axis;
    const double angle = body::axis_angle(frame * glm::transpose(port.cross(segment)), axis);
    const body::Segment& seg = port.segment(segment);
    if (angle > 1e-15) report.add(port.rotate(seg.distal, axis, angle, seg.proximal));
  }
}

// `rounds` rounds of the facing with the search (the first by `fraction`), each followed by the
// MOVE of the point to `target`; `each` sees the angle left and the point's distance from its
// target after each round. Returns the last limit the facing met.
template <typename Each>
std::optional<body::LimitHit> trial_rounds(BodyPort& port, body::JointName joint,
                                           body::JointName fixed_end, const ContactChain& chain,
                                           const messages::VirtualContact& own, const Vec3& goal,
                                           const Vec3& target, double fraction, int rounds,
                                           StepReport& report, Each each) {
  std::optional<body::LimitHit> limit;
  for (int k = 0; k < rounds; ++k) {
    const std::size_t before = report.limits.size();
    face_contact(port, own, fixed_end, goal, k == 0 ? fraction : 1.0, true, true, report);
    if (report.limits.size() > before) limit = report.limits.back();
    move_contact_point(port, joint, chain, own, target, report);
    each(k, body::angle_between(*contact_direction(port, own), goal),
         glm::length(contact_point(port, own) - target));
  }
  return limit;
}

}  // namespace

void face_with_point(BodyPort& port, body::JointName joint, body::JointName fixed_end,
                     const ContactChain& chain, const messages::VirtualContact& own,
                     const Vec3& goal, const Vec3& target, StepReport& report,
                     messages::ContactProgress& out) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&own.source);
  const auto direction = contact_direction(port, own);
  if (b == nullptr || !direction) return;
  const ChainPose saved = save_chain(port, chain.whole, b->which);
  if (saved.crosses.empty()) return;
  const double left = body::angle_between(*direction, goal);
  const double allowed = std::max(glm::length(contact_point(port, own) - target), kPointHeld);
  double best_left = left - kTrialGain;
  int best_f = -1, best_k = -1;
  StepReport scratch;
  for (int f = 0; f < static_cast<int>(std::size(kTrialFractions)); ++f) {
    if (f > 0) restore_chain(port, saved, scratch);
    trial_rounds(port, joint, fixed_end, chain, own, goal, target, kTrialFractions[f], kTrialRounds,
                 scratch, [&](int k, double angle, double off) {
                   if (off <= allowed && angle < best_left)
                     best_left = angle, best_f = f, best_k = k;
                 });
  }
  restore_chain(port, saved, scratch);
  if (best_f < 0) return;
  const auto limit =
      trial_rounds(port, joint, fixed_end, chain, own, goal, target, kTrialFractions[best_f],
                   best_k + 1, report, [](int, double, double) {});
  out.facing_left = body::angle_between(*contact_direction(port, own), goal);
  out.facing_limit = limit;
}

}  // namespace labansim::actors
