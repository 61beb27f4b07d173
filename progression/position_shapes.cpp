#include "progression/position_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "progression/horizontal.hpp"
#include "progression/support_geometry.hpp"

namespace labansim::progression {

using body::JointName;

namespace {

// Chosen: two feet's footprints are to stay at least this apart (metres): they may stand close
// but not touch (the collision records would count a touch).
constexpr double kFootGap = 1e-3;
// Chosen: the hip's rise that keeps the staying foot flat, in steps (metres, count).
constexpr double kHipStep = 0.002;
constexpr int kHipSteps = 40;
// A landing farther than this from its place is reported (metres).
constexpr double kLandingTolerance = 1e-3;

std::string millimetres(double metres) {
  const long tenths = std::lround(metres * 1e4);
  return (tenths < 0 ? "-" : "") + std::to_string(std::labs(tenths) / 10) + "." +
         std::to_string(std::labs(tenths) % 10) + " mm";
}

}  // namespace

PositionShapes::PositionShapes(const ProgressionContext& context, Stance& stance, Steps& steps,
                               const SupportLevels& levels)
    : context_(context), stance_(stance), steps_(steps), levels_(levels) {}

std::vector<messages::GeneratedContact> PositionShapes::take_contacts() {
  std::vector<messages::GeneratedContact> out;
  out.swap(contacts_);
  return out;
}

void PositionShapes::times(std::vector<Rational>& out) const {
  for (const auto& [i, t] : context_.whole_body) {
    const auto* shape = std::get_if<messages::ShapeDescription>(i);
    if (!shape || shape->kind != messages::DescriptionKind::position) continue;
    const PositionPhases p = phases_of(t, shape->duration);
    out.push_back(p.lift);
    out.push_back(p.land);
  }
}

void PositionShapes::begin(PositionShape& ps, actors::BodyPort& port) {
  const auto& shape = std::get<messages::ShapeDescription>(*context_.whole_body[ps.index].first);
  ps.moving = moving_foot(stance_.feet().at(JointName::left_ankle),
                          stance_.feet().at(JointName::right_ankle), port);
  ps.staying = ps.moving == JointName::left_ankle ? JointName::right_ankle : JointName::left_ankle;
  const Foot& moving = stance_.feet().at(ps.moving);
  const Foot& staying = stance_.feet().at(ps.staying);
  ps.begun = true;
  // The places are read in the whole body's cross of axes when the shape begins (the stance:
  // X forward, Y left), in metres, from the staying ankle's spot after its pivot.
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  place_position(ps, shape, stance, staying, moving, port);
  const Mat3 q = body::rotation_about(Vec3(0, 0, 1), ps.stay_turn);
  if (std::abs(ps.stay_turn) > 1e-9 && staying.rise > 0) {
    ps.refusal = "the staying foot stands on its ball and cannot pivot on its heel";
    return;
  }
  // The feet's places checked against each other: footprints that overlap are refused.
  const double gap = footprint_gap(port, staying.leg.foot, ps.stay_end, q * staying.frame,
                                   moving.leg.foot, ps.target, ps.frame);
  if (gap < kFootGap) {
    ps.refusal = "the feet would collide at their places (their footprints " + millimetres(gap) +
                 " apart, at least " + millimetres(kFootGap) + " needed)";
    return;
  }
  using Action = messages::GeneratedContact::Action;
  if (moving.planted)
    contacts_.push_back({Action::release, ps.moving, messages::SupportPart::toe, ps.times.lift});
  contacts_.push_back({Action::make, ps.moving, messages::SupportPart::sole, ps.times.land});
}

void PositionShapes::check(const Rational& t, std::vector<messages::InstructionEvent>& events) {
  for (std::size_t i = 0; i < context_.whole_body.size(); ++i) {
    const auto* shape = std::get_if<messages::ShapeDescription>(context_.whole_body[i].first);
    if (!shape || shape->kind != messages::DescriptionKind::position ||
        context_.whole_body[i].second > t || positions_.count(i))
      continue;
    PositionShape& ps = positions_[i];
    ps.index = i;
    ps.times = phases_of(context_.whole_body[i].second, shape->duration);
    ps.relative = right_from_left(*shape);
    // Not assumed (reported once, when it begins).
    const std::string why =
        refusal_of(ps, *shape, context_.plan, context_.hip_twists, stance_.feet().size());
    if (!why.empty()) {
      ps.refused = true;
      events.push_back({messages::InstructionEvent::Kind::limit, 0, JointName::center_of_gravity,
                        "shape " + messages::to_string(shape->duration),
                        "the position of the supports is not assumed: " + why, std::nullopt, 0});
    }
  }
}

bool PositionShapes::assume(const Rational& t, const Rational& t1, actors::BodyPort& port,
                            std::vector<messages::InstructionEvent>& events, bool free) {
  std::optional<std::size_t> index;
  for (const auto& [i, p] : positions_) {
    if (p.times.start <= t && t < p.times.end) index = i;
  }
  if (!index) return false;
  const auto& shape = std::get<messages::ShapeDescription>(*context_.whole_body[*index].first);
  PositionShape& ps = positions_.at(*index);
  if (ps.refused || !free) return false;
  if (!ps.begun) {
    begin(ps, port);
    if (!ps.refusal.empty()) {
      ps.refused = true;
      events.push_back({messages::InstructionEvent::Kind::limit, 0, JointName::center_of_gravity,
                        "shape " + messages::to_string(shape.duration),
                        "the position of the supports is not assumed: " + ps.refusal, std::nullopt,
                        0});
      return false;
    }
  }
  const Foot& moving = stance_.feet().at(ps.moving);
  Foot& staying = stance_.feet().at(ps.staying);
  const int phase = t < ps.times.lift ? 0 : t < ps.times.land ? 1 : 2;
  if (phase != ps.phase) begin_phase(ps, phase, port, events);
  if (phase == 1) {
    // While the foot swings, the centre of gravity is held over the staying ankle, so the
    // pelvis goes back as the leg goes forward (measured: 1 mm short at the landing of a 0.25 m
    // fourth position without this): the hip sinks further as its leg needs to reach the place.
    const Vec3 hip = port.position(moving.leg.hip);
    const Vec3 h = flat(hip - ps.target);
    const double r = levels_.support_radius();
    const double need = ps.target.z + std::sqrt(std::max(0.0, r * r - glm::dot(h, h))) -
                        (hip.z - port.position(JointName::center_hip).z);
    if (need < ps.z_to) ps.z_to = std::max(need, ps.z_floor);
  }
  const Rational from = phase == 0 ? ps.times.start : phase == 1 ? ps.times.lift : ps.times.land;
  const Rational to = phase == 0 ? ps.times.lift : phase == 1 ? ps.times.land : ps.times.end;
  const double w = phase_weight(from, to, t1);
  if (phase == 0 && std::abs(ps.stay_turn) > 1e-12) {
    // The staying foot pivots on its heel to its direction as the weight comes over it.
    const Mat3 q = body::rotation_about(Vec3(0, 0, 1), w * ps.stay_turn);
    staying.spot = ps.heel + q * (ps.stay_spot - ps.heel);
    staying.spot.z = ps.stay_spot.z;
    staying.frame = body::orthonormalized(q * ps.stay_frame);
  }
  const Vec3 c = ps.c_from + w * (ps.c_to - ps.c_from);
  double z = std::max(ps.z_from + w * (ps.z_to - ps.z_from), ps.z_flat);
  settle_at(c, z, t1, port);
  // Chosen: the staying foot stands flat. A turned foot meets its ankle's dorsiflexion limit
  // sooner as the hip sinks (measured: a 45° turned-out left foot lifted its heel at 2.84 in
  // examples/turned_out_positions.score and balance then moved the body 0.15 m onto its toe
  // sphere), so the hip rises in steps of 2 mm until it does, up to 8 cm, and sinks no lower
  // for the rest of the shape (a place then out of reach lands short and is reported); when no
  // rise makes it flat the hip stays where it was.
  if (!staying_flat(staying, port)) {
    double raised = z;
    for (int k = 0; k < kHipSteps; ++k) {
      raised += kHipStep;
      settle_at(c, raised, t1, port);
      if (staying_flat(staying, port)) break;
    }
    if (staying_flat(staying, port)) {
      ps.z_flat = raised;
    } else {
      settle_at(c, z, t1, port);  // no rise helps: as it was
    }
  }
  return true;
}

void PositionShapes::begin_phase(PositionShape& ps, int phase, actors::BodyPort& port,
                                 std::vector<messages::InstructionEvent>& events) {
  const Foot& moving = stance_.feet().at(ps.moving);
  const Foot& staying = stance_.feet().at(ps.staying);
  ps.phase = phase;
  ps.c_from = flat(port.position(JointName::center_of_gravity));
  ps.z_from = port.position(JointName::center_hip).z;
  // Over the staying ankle while the other foot is lifted (the leg upright over its foot, as
  // far from the ankle's dorsiflexion limit as it stands); between the feet at the end.
  const Vec3 over = phase == 2 ? standing_point(port, staying.leg.foot, staying.spot, ps.c_from)
                               : flat(ps.stay_end);
  ps.c_to = phase == 2
                ? 0.5 * (over + standing_point(port, moving.leg.foot, moving.spot, ps.c_from))
                : over;
  if (phase == 1) ps.c_to = ps.c_from;
  phase_height(ps, phase, port);
  if (phase == 1) lift_off(ps, port);
  if (phase == 2 && !ps.reported && moving.planted &&
      glm::length(moving.spot - ps.target) > kLandingTolerance) {
    // The place was out of the leg's reach: it landed short (Steps' clamp to the leg's reach).
    ps.reported = true;
    const auto& shape = std::get<messages::ShapeDescription>(*context_.whole_body[ps.index].first);
    events.push_back({messages::InstructionEvent::Kind::limit, 0, ps.moving,
                      "shape " + messages::to_string(shape.duration),
                      "the position of the supports: the foot landed short of its place",
                      std::nullopt, glm::length(moving.spot - ps.target)});
  }
}

void PositionShapes::phase_height(PositionShape& ps, int phase, actors::BodyPort& port) const {
  const Foot& moving = stance_.feet().at(ps.moving);
  const Foot& staying = stance_.feet().at(ps.staying);
  // The centre hip's height at the phase's end: as high as every leg then reaches its ankle
  // at the support level's reach (the legs' distances are greatest at the phase's ends); the
  // moving foot's place counts from the start, so that the hip is low enough for the landing.
  const Vec3 d = ps.c_to - ps.c_from;
  const double r = levels_.support_radius();
  double dz = 1e300;
  auto reach = [&](const Foot& f, const Vec3& ankle) {
    const Vec3 h = flat(port.position(f.leg.hip) + d - ankle);
    const double up = std::sqrt(std::max(0.0, r * r - glm::dot(h, h)));
    dz = std::min(dz, ankle.z + up - port.position(f.leg.hip).z);
  };
  reach(staying, staying.rise > 0 ? raised_ankle(staying, staying.rise) : ps.stay_end);
  if (moving.planted && phase == 2) reach(moving, moving.spot);
  if (phase == 0) {
    if (moving.planted) reach(moving, moving.spot);
    reach(moving, ps.target);
  }
  if (phase == 1) reach(moving, ps.target);
  // While the foot is in the air the hip does not rise (chosen); it sinks no lower than the
  // staying leg's low-level bend (context_.options.low_reach, the ankle's dorsiflexion: a place
  // beyond the moving leg's reach from there is not reached, the foot lands short and it is
  // reported).
  ps.z_to = ps.z_from + (dz < 1e299 ? (phase == 1 ? std::min(0.0, dz) : dz) : 0.0);
  if (phase != 2) {
    const Vec3 ankle = staying.rise > 0 ? raised_ankle(staying, staying.rise) : ps.stay_end;
    const Vec3 h = flat(port.position(staying.leg.hip) + d - ankle);
    const double low = context_.options.low_reach * context_.figure.reach;
    const double floor = ankle.z + std::sqrt(std::max(0.0, low * low - glm::dot(h, h))) +
                         (ps.z_from - port.position(staying.leg.hip).z);
    ps.z_floor = std::min(floor, ps.z_from);
    ps.z_to = std::max(ps.z_to, ps.z_floor);
  }
}

void PositionShapes::lift_off(const PositionShape& ps, actors::BodyPort& port) {
  // The lift-off: the foot is moved by this processor from its pose to its place, with the
  // swings' clearance (Steps::place_feet); a freed foot, lifted already, from where it is.
  Foot& moving = stance_.feet().at(ps.moving);
  const bool planted = moving.planted;
  if (!planted && steps_.swings(ps.moving)) return;
  if (planted) {
    moving.planted = false;
    moving.crossed = false;
    moving.rise = 0;
  }
  SwingState sw;
  sw.lift = ps.times.lift;
  sw.end = ps.times.land;
  sw.p0 = port.position(ps.moving);
  sw.p1 = ps.target;
  sw.f0 = port.cross(moving.leg.foot);
  sw.f1 = ps.frame;
  sw.dispatched = false;
  if (planted) sw.forward = flat(port.cross(body::SegmentName::whole_body)[0]);
  steps_.swinging()[ps.moving] = sw;
}

void PositionShapes::settle_at(const Vec3& c, double height, const Rational& t1,
                               actors::BodyPort& port) {
  for (int round = 0; round < 5; ++round) {
    const Vec3 cog = port.position(JointName::center_of_gravity);
    const Vec3 delta = flat(c - cog) + Vec3(0, 0, height - port.position(JointName::center_hip).z);
    if (glm::length(delta) > 1e-10)
      port.move(JointName::center_of_gravity, cog + delta, JointName::center_of_gravity);
    steps_.place_feet(t1, port);
    if (glm::length(delta) < 1e-8) break;
  }
}

bool PositionShapes::staying_flat(const Foot& staying, actors::BodyPort& port) const {
  const Vec3 hip = port.position(staying.leg.hip);
  return staying.rise > 0 ||
         (glm::length(hip - staying.spot) <= context_.options.rear_reach * context_.figure.reach &&
          leg_residual(port, staying.leg, staying.spot, staying.frame) < 1e-6);
}

}  // namespace labansim::progression
