#include "progression/shape_positions.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"
#include "progression/support_geometry.hpp"

namespace labansim::progression {

using body::JointName;
using messages::to_double;

namespace {

// Chosen: places farther apart than this (metres) are not read (nothing two feet could stand on).
constexpr double kMaxSeparation = 1e4;
// Chosen: the feet's weights are taken as equal (the right foot moves) when the centre of gravity
// is within this of the same distance from both contact centres (metres).
constexpr double kEvenWeight = 0.01;

double heading(const Mat3& frame, const Vec3& toe) {
  const Vec3 d = frame * toe;
  return std::atan2(d.y, d.x);
}

// An angle wrapped into (−π, π].
double wrapped(double a) {
  while (a > body::kPi) a -= 2 * body::kPi;
  while (a <= -body::kPi) a += 2 * body::kPi;
  return a;
}

}  // namespace

std::optional<Vec3> right_from_left(const messages::ShapeDescription& shape) {
  if (shape.path.size() != 2 && shape.path.size() != 4) return std::nullopt;
  const auto& l = shape.path[0];
  const auto& r = shape.path[1];
  const Vec3 d(r.x - l.x, r.y - l.y, 0.0);
  // On the floor: equal z (this also refuses what is not finite).
  if (!(std::abs(r.z - l.z) <= 1e-9) || !(glm::length(d) <= kMaxSeparation)) return std::nullopt;
  return d;
}

std::optional<FootTurns> foot_turns(const messages::ShapeDescription& shape) {
  if (shape.path.size() == 2) return FootTurns{};  // parallel
  if (shape.path.size() != 4) return std::nullopt;
  double turn[2] = {0, 0};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& d = shape.path[2 + k];
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !(std::abs(d.z) <= 1e-9) ||
        !(std::hypot(d.x, d.y) > 1e-9))
      return std::nullopt;
    turn[k] = std::atan2(d.y, d.x);
    if (!(std::abs(turn[k]) <= kMaxFootTurn + 1e-12)) return std::nullopt;
  }
  return FootTurns{turn[0], turn[1]};
}

PositionPhases phases_of(const Rational& start, const Rational& duration) {
  return {start, start + duration / Rational(4), start + duration * Rational(3, 4),
          start + duration};
}

double phase_weight(const Rational& from, const Rational& to, const Rational& t) {
  if (!(from < to)) return 1.0;
  const double u = std::clamp(to_double((t - from) / (to - from)), 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

Rational standing_until(const messages::ProgressionStream& stream) {
  std::optional<Rational> first;  // the first direction sign of an ankle
  for (const auto& sg : sign_intervals(stream)) {
    if (sg.joint != JointName::left_ankle && sg.joint != JointName::right_ankle) continue;
    if (!first || sg.start < *first) first = sg.start;
  }
  Rational until(0);
  for (const auto& pi : stream.instructions) {
    if (!std::holds_alternative<messages::WholeBody>(pi.agent) || pi.action.substreams.empty())
      continue;
    std::optional<Rational> t = pi.start;
    for (const auto& i : pi.action.substreams.front().instructions) {
      const auto end = messages::checked_add(*t, messages::duration_of(i));
      if (!end) break;
      const auto* shape = std::get_if<messages::ShapeDescription>(&i);
      if (shape && shape->kind == messages::DescriptionKind::position &&
          (!first || *end <= *first) && until < *end)
        until = *end;
      t = end;
    }
  }
  return until;
}

Vec3 standing_point(actors::BodyPort& port, body::SegmentName foot, const Vec3& ankle,
                    const Vec3& c) {
  const Vec3 a = flat(ankle), b = flat(contact_centre(port, foot));
  const Vec3 ab = b - a;
  const double l2 = glm::dot(ab, ab);
  const double u = l2 > 1e-12 ? std::clamp(glm::dot(flat(c) - a, ab) / l2, 0.0, 1.0) : 0.0;
  return a + u * ab;
}

Vec3 heel_point(actors::BodyPort& port, body::SegmentName foot, const Vec3& toe, const Vec3& spot,
                const Mat3& frame) {
  Vec3 best = spot;
  double back = 1e300;
  for (const auto& sp : port.segment(foot).surface) {
    if (glm::dot(sp.origin, toe) < back) {
      back = glm::dot(sp.origin, toe);
      best = spot + frame * sp.origin;
    }
  }
  return flat(best);
}

double footprint_gap(actors::BodyPort& port, body::SegmentName a, const Vec3& spot_a,
                     const Mat3& frame_a, body::SegmentName b, const Vec3& spot_b,
                     const Mat3& frame_b) {
  double gap = 1e300;
  for (const auto& sa : port.segment(a).surface) {
    for (const auto& sb : port.segment(b).surface) {
      const Vec3 pa = flat(spot_a + frame_a * sa.origin), pb = flat(spot_b + frame_b * sb.origin);
      gap = std::min(gap, glm::length(pa - pb) - sa.radius - sb.radius);
    }
  }
  return gap;
}

std::string refusal_of(const PositionShape& ps, const messages::ShapeDescription& shape,
                       const Plan& plan, const std::vector<HipTwist>& hip_twists,
                       std::size_t supports) {
  std::string why;
  if (!ps.relative || !foot_turns(shape))
    why = "its path is not two places on the floor (and two horizontal directions)";
  for (const auto& s : plan.swings) {
    const Rational until = s.land ? *s.land : s.swing_end;
    if (s.lift < ps.times.end && until > ps.times.start)
      why = "the plan lifts a foot during it (support signs around it)";
  }
  // A crossed place (fifth position) is refused: the moving foot's swing is a straight path
  // past the other foot (measured: a fifth from turned-out first, the right ankle's place
  // (0.19, 0.06) m from the left, met the left heel 9.1 mm deep at 68/25 and landed short).
  if (ps.relative && !(ps.relative->y < 0))
    why =
        "its places are crossed (the right ankle's place on or left of the left ankle's); "
        "the swing around the other foot is not searched";
  // A twist of the hips before or during the shape turns the whole body's cross off the feet,
  // in which the places would be read (measured by hand: the feet landed 4 to 7 cm off their
  // places, the left foot 5 degrees short of its turn).
  for (const auto& h : hip_twists) {
    if (h.start < ps.times.end)
      why = "a twist of the hips before it (the places are read in the whole body's cross)";
  }
  if (supports != 2) why = "the support joints are not the two ankles";
  return why;
}

JointName moving_foot(const Foot& left, const Foot& right, actors::BodyPort& port) {
  if (!left.planted && right.planted) return JointName::left_ankle;
  if (left.planted && !right.planted) return JointName::right_ankle;
  const Vec3 c = flat(port.position(JointName::center_of_gravity));
  const double dl = glm::length(flat(contact_centre(port, left.leg.foot)) - c);
  const double dr = glm::length(flat(contact_centre(port, right.leg.foot)) - c);
  return dl > dr + kEvenWeight ? JointName::left_ankle : JointName::right_ankle;
}

void place_position(PositionShape& ps, const messages::ShapeDescription& shape, const Mat3& stance,
                    const Foot& staying, const Foot& moving, actors::BodyPort& port) {
  const FootTurns turns = foot_turns(shape).value_or(FootTurns{});
  const auto turned = [&](const Foot& f, JointName a) {
    const double turn = a == JointName::left_ankle ? turns.left : turns.right;
    return body::rotation_about(Vec3(0, 0, 1), turn) * stance * f.flat_local;
  };
  ps.stay_spot = staying.spot;
  ps.stay_frame = staying.frame;
  const Mat3 stay_final = turned(staying, ps.staying);
  ps.stay_turn = wrapped(heading(stay_final, staying.toe) - heading(staying.frame, staying.toe));
  ps.heel = heel_point(port, staying.leg.foot, staying.toe, staying.spot, staying.frame);
  const Mat3 q = body::rotation_about(Vec3(0, 0, 1), ps.stay_turn);
  ps.stay_end = ps.heel + q * (staying.spot - ps.heel);
  ps.stay_end.z = staying.spot.z;
  const Vec3 rel = flat(stance * *ps.relative);
  ps.target = ps.stay_end + (ps.moving == JointName::right_ankle ? rel : -rel);
  ps.target.z = moving.spot.z;  // its own flat ankle height
  ps.frame = turned(moving, ps.moving);
}

}  // namespace labansim::progression
