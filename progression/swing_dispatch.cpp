#include "progression/swing_dispatch.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "progression/dispatch.hpp"
#include "progression/plan_queries.hpp"

namespace labansim::progression {

using body::JointName;

SwingDispatch::SwingDispatch(const ProgressionContext& context, const Stance& stance,
                             SupportSign& support, const PathFollowing& paths)
    : context_(context),
      stance_(stance),
      support_(support),
      planner_(context, stance, support, paths),
      begun_(context.plan.swings.size(), false) {
  std::vector<Rational> issues, lifts;
  for (const Swing& s : context.plan.swings) {
    issues.push_back(issue_time(context.plan, s.lift));
    lifts.push_back(s.lift);
  }
  issuing_ = DueCursor(std::move(issues));
  lifting_ = DueCursor(std::move(lifts));
}

void SwingDispatch::dispatch_due(const Rational& t, actors::BodyPort& port,
                                 std::vector<messages::Dispatch>& out,
                                 std::vector<InterpretedInstruction>& interpreted) {
  // A swing is dispatched when the last support sign beginning before its lift-off begins (as
  // its contacts are issued: §2.4's right foot at 0 for its lift-off at 1/2), once its foot
  // stands in the stance (until then it waits); a jump's swing is never dispatched.
  const std::vector<std::size_t> issued = issuing_.take(t);
  std::vector<std::size_t> due;
  due.reserve(waiting_.size() + issued.size());
  std::merge(waiting_.begin(), waiting_.end(), issued.begin(), issued.end(),
             std::back_inserter(due));
  waiting_.clear();
  for (const std::size_t i : due) {
    const Swing& s = context_.plan.swings[i];
    if (s.kind == Between::jump) continue;
    if (!stance_.feet().count(s.joint)) {
      waiting_.push_back(i);
      continue;
    }
    dispatch(i, port, out, interpreted);
  }
}

std::vector<std::size_t> SwingDispatch::begin_due(const Rational& t) {
  std::vector<std::size_t> due = lifting_.take(t);
  for (const std::size_t i : due) begun_[i] = true;
  return due;
}

std::optional<SwingState> SwingDispatch::take_planned(std::size_t i) {
  const auto p = planned_.find(i);
  if (p == planned_.end()) return std::nullopt;
  SwingState sw = p->second;
  planned_.erase(p);
  return sw;
}

void SwingDispatch::turn_landings(const Vec3& centre, const Mat3& q) {
  auto round = [&](const Vec3& v) { return centre + q * (v - centre); };
  for (auto& [i, sw] : planned_) {
    if (i < begun_.size() && begun_[i]) continue;
    sw.p1 = round(sw.p1);
    sw.f1 = body::orthonormalized(q * sw.f1);
  }
}

void SwingDispatch::dispatch(std::size_t i, actors::BodyPort& port,
                             std::vector<messages::Dispatch>& out,
                             std::vector<InterpretedInstruction>& interpreted) {
  const Swing& s = context_.plan.swings[i];
  const PlannedSwing p = planner_.plan(s, port);
  planned_[i] = p.swing;
  if (p.steer) support_.steer(*p.steer);
  if (p.swing.dispatched) send(s, p, port, out, interpreted);
}

void SwingDispatch::send(const Swing& s, const PlannedSwing& p, actors::BodyPort& port,
                         std::vector<messages::Dispatch>& out,
                         std::vector<InterpretedInstruction>& interpreted) const {
  const Foot& f = stance_.feet().at(s.joint);
  const SwingState& sw = p.swing;
  const std::size_t source = p.source;
  // §6.1 "the direction instructions passed on to the ankle processors": the ankle from the
  // hip to the landing point, in the cross the ankle processor will have at the end; its
  // clearance a §2.2.1 deviation upward over the whole swing.
  const Mat3 cross = processor_cross(p.stance);
  const Rational duration = s.swing_end - s.lift;
  const Rational start = std::max(s.lift, context_.now);
  Vec3 ankle_at = sw.p1;
  Mat3 frame_at = sw.f1;
  if (sw.lands && sw.rise > 0) {
    Foot landing = f;
    landing.spot = sw.p1;
    landing.frame = sw.f1;
    ankle_at = raised_ankle(landing, sw.rise);
    frame_at = raised_frame(landing, sw.rise);
  }
  messages::DirectionSign ankle = reaching_sign(glm::transpose(cross) * (ankle_at - p.hip_end),
                                                f.leg.hip, s.joint, duration, port);
  ankle.modifiers.deviations.push_back(
      {duration,
       messages::CoordinateTriple{messages::Horizontal::place, messages::Level::high,
                                  messages::Sagittal::place},
       messages::Degree::normal});
  // The foot from the ankle to its landing frame: direction instructions to the end-of-foot
  // processor, the first bringing it level over the first quarter of the swing (so that the
  // toes, pointing down at toe-off, clear the floor), the second holding it there while the
  // leg swings (its twist about the foot's own axis stays as the leg carries it).
  const Vec3 toe = port.position(f.leg.toe) - port.position(s.joint);
  const Vec3 toe_local = glm::transpose(cross) * (frame_at * (glm::transpose(sw.f0) * toe));
  const Rational level = duration / 4;
  const messages::DirectionSign foot = reaching_sign(toe_local, s.joint, f.leg.toe, level, port);
  const messages::DirectionSign hold =
      reaching_sign(toe_local, s.joint, f.leg.toe, duration - level, port);
  InterpretedInstruction in;
  in.agent = context_.plan.signs.empty() ? s.joint : context_.plan.signs[source].joint;
  in.start = context_.plan.signs.empty() ? s.lift : context_.plan.signs[source].start;
  if (context_.sign_at(source)) in.original = *context_.sign_at(source);
  in.dispatched = {
      {s.joint, start, ankle}, {f.leg.toe, start, foot}, {f.leg.toe, start + level, hold}};
  for (const auto& d : in.dispatched) out.push_back(d);
  interpreted.push_back(std::move(in));
}

}  // namespace labansim::progression
