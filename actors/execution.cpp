#include "actors/execution.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "actors/body_geometry.hpp"
#include "actors/interpret.hpp"

namespace labansim::actors {
namespace {

using body::JointName;
using body::Vec3;

// Metres: a joint this close to its target is where the MOVE would put it (rounding of the
// reference cross's round trip is ~1e-16 m).
constexpr double kUnmovedJoint = 1e-12;

/// One step's cycle: the fraction of the instruction's duration it covers, and its times.
/// The duration remaining after the cycle is computed once, here; the times at the cycle's
/// start and end (exact sums) only when a step asks for them (a hold asks for neither:
/// docs/performance.md "Seventh round").
class Cycle {
 public:
  Cycle(const Rational& duration, const Rational& remaining, const Rational& interval,
        Easing easing)
      : duration_(duration), remaining_(remaining), last_(remaining <= interval) {
    if (!last_) after_ = remaining - interval;
    // Without easing, step_fraction(elapsed, interval, duration) with its `duration - elapsed`
    // known: `remaining` (exact).
    fraction = easing != Easing::identity ? step_fraction(elapsed(), interval, duration, easing)
               : last_ || duration <= Rational{0}
                   ? 1.0
                   : messages::quotient_to_double(interval, remaining);
  }
  /// The time from the instruction's start to the cycle's start.
  Rational elapsed() const { return duration_ - remaining_; }
  /// The time from the instruction's start to the cycle's end: min(duration, elapsed +
  /// interval), which is `duration - (remaining - interval)` while more than an interval
  /// remains (the same exact number).
  Rational end() const { return last_ ? duration_ : duration_ - after_; }
  /// The duration remaining after the cycle (none when at most an interval remained).
  const Rational& after() const { return after_; }

  double fraction = 1.0;

 private:
  Rational duration_;
  Rational remaining_;
  bool last_;
  Rational after_{0};
};
void end_cycle(Rational& remaining, const Cycle& c, StepReport& report) {
  remaining = c.after();
  report.finished = remaining == Rational{0};
}

void refuse_degenerate_cross(Rational& remaining, const Cycle& c, StepReport& report) {
  report.completed = false;
  report.refusals.push_back("the cross of axes is degenerate");
  end_cycle(remaining, c, report);
}

/// The instruction's cross of axes now; when it is degenerate the cycle is refused (and ends).
std::optional<body::Frame> resolve_cross(const body::Reference& cross, BodyPort& port,
                                         Rational& remaining, const Cycle& c, StepReport& report) {
  auto frame = port.resolve(cross);
  if (!frame) refuse_degenerate_cross(remaining, c, report);
  return frame;
}

/// The fraction of its full bend toward `toward` (reference cross) that a segment has now.
double current_bend_fraction(BodyPort& port, body::SegmentName s, const Vec3& toward) {
  const auto& seg = port.segment(s);
  const Vec3 dir = port.relation(s).direction;
  Vec3 t = toward - glm::dot(toward, seg.stop.rest) * seg.stop.rest;
  if (glm::length(t) < 1e-9) t = seg.stop.flexion_toward;
  const double limit = seg.stop.limit_toward(glm::normalize(t));
  return limit > 1e-9 ? std::min(1.0, body::angle_between(dir, seg.stop.rest) / limit) : 0.0;
}

/// §4.1.1 bends active during (elapsed, end]; intermediate ones are realised by the MOVE.
void execute_bends(std::vector<Bend>& bends, const Cycle& c, BodyPort& port, StepReport& report) {
  for (auto& b : bends) {
    if (b.role == BendRole::intermediate || !b.achieve) continue;
    const Rational end = c.end();
    if (b.begin >= end || b.begin + b.duration < c.elapsed()) continue;
    const auto seg = body::segment_between(b.location, b.distal);
    if (!seg) continue;
    const Vec3 toward = b.surface.vector;
    const bool has_direction = glm::length(toward) > 1e-9;
    if (!b.start_fraction) b.start_fraction = current_bend_fraction(port, *seg, toward);
    const double progress =
        b.duration > Rational{0}
            ? std::clamp(boost::rational_cast<double>((end - b.begin) / b.duration), 0.0, 1.0)
            : 1.0;
    const double goal = boost::rational_cast<double>(*b.achieve);
    const double f = *b.start_fraction + progress * (goal - *b.start_fraction);
    report.add(
        port.bend(b.location, b.distal, f,
                  has_direction ? std::optional<Vec3>(glm::normalize(toward)) : std::nullopt));
  }
}

}  // namespace

void StepReport::add(const body::PrimitiveResult& r) {
  ++primitives;
  if (!r.completed) completed = false;
  limits.insert(limits.end(), r.limits.begin(), r.limits.end());
  if (r.refused) {
    completed = false;
    refusals.push_back(*r.refused);
  }
  residual = std::max(residual, r.residual);
}

std::string describe(const body::LimitHit& hit) {
  static constexpr const char* kinds[] = {"stop limit", "twist limit", "forbidden direction",
                                          "out of reach"};
  return std::string(body::name(hit.joint)) + ": " + kinds[static_cast<int>(hit.kind)] + " of " +
         std::string(body::name(hit.segment));
}

JointName move_fixed_end(const body::Rooting& rooting, JointName fixed_end, JointName joint) {
  // body_path(rooting, fixed_end, joint) without its vectors (this runs in every direction
  // step): up from the fixed end to the nearest common ancestor, then down to the joint.
  std::array<JointName, body::kJointCount + 1> up{}, down{};
  std::size_t nu = 0, nd = 0;
  for (std::optional<JointName> p = fixed_end; p && nu < up.size(); p = rooting.parent(*p))
    up[nu++] = *p;
  for (std::optional<JointName> p = joint; p && nd < down.size(); p = rooting.parent(*p))
    down[nd++] = *p;
  // The path is up[0..iu] and then down[id - 1], ..., down[0]; without a common ancestor, up.
  std::size_t iu = nu, id = 0;
  for (std::size_t i = 0; i < nu && iu == nu; ++i) {
    for (std::size_t k = 0; k < nd; ++k) {
      if (down[k] == up[i]) {
        iu = i;
        id = k;
        break;
      }
    }
  }
  const std::size_t size = iu == nu ? nu : iu + 1 + id;
  if (size <= 4) return fixed_end;
  const std::size_t t = size - 4;
  return t <= iu || iu == nu ? up[t] : down[id + iu - t];
}

void rotate_transmitted(BodyPort& port, JointName joint, const Vec3& axis, double angle,
                        JointName fixed_end, StepReport& report) {
  body::PrimitiveResult r = port.rotate(joint, axis, angle, fixed_end);
  const double sign = angle < 0 ? -1.0 : 1.0;
  while (!r.completed && !r.refused && r.residual > 1e-9 && transmits_rotation(fixed_end)) {
    const auto up = port.rooting().parent(fixed_end);
    if (!up) break;
    fixed_end = *up;  // §4.2.1: the hinge transmits the rest to the proximal segment
    report.transmitted_to.push_back(fixed_end);
    ++report.primitives;
    r = port.rotate(joint, axis, sign * r.residual, fixed_end);
  }
  report.add(r);
}

namespace {
// A transmitted rotation physically forces an inclusion (§4.1.1): the scope grows.
void widen_augmented_scope(Environment& env, const StepReport& report, BodyPort& port) {
  const auto& rooting = port.rooting();
  for (JointName j : report.transmitted_to)
    if (rooting.depth(j) < rooting.depth(env.augmented_scope_joint)) env.augmented_scope_joint = j;
}
// The signed angle about `along` (right-hand rule) that turns `area` toward `goal` as seen along
// it; none when either lies along the line (a twist cannot change it).
std::optional<double> twist_toward(const Vec3& area, const Vec3& goal, const Vec3& along) {
  const double length = glm::length(along);
  if (length < 1e-12) return std::nullopt;
  const Vec3 u = along / length;
  const Vec3 a = area - glm::dot(area, u) * u;
  const Vec3 g = goal - glm::dot(goal, u) * u;
  if (glm::length(a) < 1e-9 || glm::length(g) < 1e-9) return std::nullopt;
  return std::atan2(glm::dot(glm::cross(a, g), u), glm::dot(a, g));
}
}  // namespace

StepReport step(DirectionRegisters& r, const Rational& interval, BodyPort& port,
                const ExecutionOptions& options) {
  StepReport report;
  const Cycle c(r.duration, r.duration_remaining, interval, options.easing);
  // Bends first (docs: so that the position is achieved at the end, §4.3), then the move.
  execute_bends(r.modifiers.bends, c, port, report);
  // The cross and the joint's position: one batched exchange.
  const auto [frame, position] = port.resolve_with_position(r.env.cross, r.joint);
  if (!frame) {
    refuse_degenerate_cross(r.duration_remaining, c, report);
    return report;
  }
  // §4.2: "the joint determines its current position with respect to the appropriate reference
  // system" (other processors may have moved it); the deviation of the last cycle is removed.
  r.env.current_position = body::from_room_point(*frame, position);
  const Vec3 base = r.env.current_position - r.applied_deviation;
  Vec3 target;
  if (const auto* p = std::get_if<PositionDestination>(&r.goal)) {
    target = p->path == PathKind::radial ? nvri(base, p->to, c.fraction, p->axis)  // §4.2.1
                                         : nvli(base, p->to, c.fraction);
  } else {
    const auto& m = std::get<MovementDestination>(r.goal);
    // §4.2.2: a hold re-establishes `from` every cycle; a movement goes straight (NVLI).
    target = m.hold ? m.from : nvli(base, m.from + m.toward, c.fraction);
  }
  // §4.3: "The deviation function is applied to obtain an absolute displacement which is added".
  r.applied_deviation =
      r.modifiers.deviation.pieces.empty() ? Vec3(0.0) : r.modifiers.deviation.at(c.end());
  target += r.applied_deviation;
  // A MOVE to where the joint already is (a hold whose reference did not move) would change
  // nothing: it is not sent (docs/execution.md, "Holds"). The instruction's own fixed end: a
  // longer chain's intermediate joints share the movement (body::move).
  const Vec3 room_target = body::to_room_point(*frame, target);
  if (glm::length(room_target - position) > kUnmovedJoint) {
    report.add(port.move(r.joint, room_target, r.env.fixed_end));
  }
  end_cycle(r.duration_remaining, c, report);
  return report;
}

StepReport step(RevolutionRegisters& r, const Rational& interval, BodyPort& port,
                const ExecutionOptions& options) {
  StepReport report;
  const Cycle c(r.duration, r.duration_remaining, interval, options.easing);
  const auto frame = resolve_cross(r.env.cross, port, r.duration_remaining, c, report);
  if (!frame) return report;
  // §4.2.1 NPRI: the fraction of the change remaining. §4.1.2: only this instruction's own
  // execution changes "change remaining".
  const double delta = c.fraction * r.change_remaining;
  r.change_remaining -= delta;
  const Vec3 axis = glm::normalize(body::to_room_direction(*frame, r.axis));
  if (r.revolution_modifier == messages::RevolutionKind::twist) {
    const Vec3 along = port.position(r.joint) - port.position(r.env.fixed_end);
    const double sense = glm::dot(axis, along) < 0 ? -1.0 : 1.0;
    report.add(port.twist(r.joint, sense * delta, r.env.fixed_end));
  } else {
    // §4.2.1: what a hinge's limit stops passes on toward the root ("universal joint"); a
    // ball joint absorbs and the rest is reported.
    rotate_transmitted(port, r.joint, axis, delta, r.env.fixed_end, report);
    widen_augmented_scope(r.env, report, port);
  }
  end_cycle(r.duration_remaining, c, report);
  return report;
}

StepReport step(FacingRegisters& r, const Rational& interval, BodyPort& port,
                const ExecutionOptions& options) {
  StepReport report;
  const Cycle c(r.duration, r.duration_remaining, interval, options.easing);
  const auto frame = resolve_cross(r.env.cross, port, r.duration_remaining, c, report);
  if (!frame) return report;
  const body::Mat3 cross = port.cross(r.segment);
  const Vec3 area = cross * r.action.area;
  const Vec3 goal = glm::normalize(body::to_room_direction(*frame, r.action.goal));
  const Vec3 goal_local = glm::transpose(cross) * goal;
  // §4.1.3: the axis is derived (acute angle; opposed: nearest the segment's Z; else X).
  const auto axis_local = facing_axis(r.action.area, goal_local);
  if (axis_local) {
    r.action.axis = *axis_local;
    const Vec3 axis = cross * *axis_local;
    const double total = body::angle_between(area, goal);
    const double delta = c.fraction * total;  // NPRI(area, axis, total, fraction)
    const JointName moved = port.segment(r.segment).distal;
    if (r.facing_modifier == messages::RevolutionKind::twist) {
      // A twist turns only about the segment's own line: the angle is the one between area and
      // goal seen along that line (both projected onto the plane across it).
      const Vec3 along = port.position(moved) - port.position(r.env.fixed_end);
      if (const auto twist = twist_toward(area, goal, along))
        report.add(port.twist(moved, c.fraction * *twist, r.env.fixed_end));
    } else {
      rotate_transmitted(port, moved, axis, delta, r.env.fixed_end, report);
      widen_augmented_scope(r.env, report, port);
    }
  }
  end_cycle(r.duration_remaining, c, report);
  return report;
}

StepReport step(ShapeRegisters& r, const Rational& interval, BodyPort& port,
                const ExecutionOptions& options) {
  StepReport report;
  const Cycle c(r.duration, r.duration_remaining, interval, options.easing);
  const auto frame = resolve_cross(r.env.cross, port, r.duration_remaining, c, report);
  if (!frame) return report;
  const Polyline& shape = r.action.configuration;
  if (r.action.kind == messages::DescriptionKind::position) {
    // §4.2.1: "Starting at the fixed end, successive joints are adjusted by radial
    // interpolation (NVRI) to approach the tangent to the shape at the appropriate distance."
    const auto path = body_path(port.rooting(), r.env.fixed_end, r.joint);
    double s = 0;
    for (std::size_t k = 1; k < path.size(); ++k) {
      const double l = port.segment(segment_of(path[k - 1], path[k])).distance;
      const Vec3 chord = shape.at(s + l) - shape.at(s);
      s += l;
      if (glm::length(chord) < 1e-12 || l < 1e-12) continue;
      const Vec3 a = port.position(path[k - 1]);
      const Vec3 current = glm::normalize(port.position(path[k]) - a);
      const Vec3 goal = glm::normalize(body::to_room_direction(*frame, chord));
      const Vec3 next = glm::normalize(nvri(current, goal, c.fraction));
      // ROTATE by the minimal rotation rather than MOVE: the segments beyond turn with it, so a
      // hinge's plane is carried along (a one-segment MOVE keeps the swing-twist decomposition's
      // twist, which turns the plane).
      const double angle = body::angle_between(current, next);
      if (angle < 1e-12) continue;
      const Vec3 axis = glm::cross(current, next);
      report.add(port.rotate(
          path[k],
          glm::length(axis) > 1e-12 ? glm::normalize(axis) : body::any_perpendicular(current),
          angle, path[k - 1]));
    }
  } else {
    // §4.2.2: the movement "distributed evenly over the total length of the path".
    const double s = ease(options.easing, boost::rational_cast<double>(c.end() / r.duration));
    const Vec3 target = body::to_room_point(*frame, shape.at(s * shape.length()));
    report.add(port.move(r.joint, target, r.env.fixed_end));
  }
  r.env.current_position = body::from_room_point(*frame, port.position(r.joint));
  end_cycle(r.duration_remaining, c, report);
  return report;
}

StepReport step(Registers& r, const Rational& interval, BodyPort& port,
                const ExecutionOptions& options) {
  return std::visit([&](auto& regs) { return step(regs, interval, port, options); }, r);
}

}  // namespace labansim::actors
