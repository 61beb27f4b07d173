// Where a stepping foot lands (§2.4 "moved forward from its present location by a fixed amount
// depending on the step length"; §6.1 Figure 6.1 under a shape path), for forward, backward,
// side and diagonal steps: the sagittal part of the step lands the foot half a step ahead of
// the centre of gravity, the side part keeps each foot on its own side of the other (a side
// step opens the feet, the next one closes them: docs/progression.md, "Side steps").
#include <algorithm>
#include <cmath>

#include "progression/progression_processor.hpp"

namespace labansim::progression {

namespace {

Vec3 flat(const Vec3& v) { return {v.x, v.y, 0.0}; }
Vec3 horizontal_unit(const Vec3& v, const Vec3& fallback) {
  const Vec3 f = flat(v);
  return glm::length(f) > 1e-12 ? glm::normalize(f) : fallback;
}

}  // namespace

Vec3 ProgressionProcessor::landing_offset(const Foot& f, const Vec3& delta, const Mat3& stance,
                                          bool cross) const {
  const Vec3 forward = horizontal_unit(stance[0], Vec3(1, 0, 0));
  const Vec3 left = glm::cross(Vec3(0, 0, 1), forward);
  const Vec3 sagittal = glm::dot(delta, forward) * forward;
  const Vec3 side = glm::dot(delta, left) * left;
  // Chosen (the paper is silent; Labanotation: a side step opens the legs, the next closes
  // them, the feet never pass each other unless a cross is written): toward the foot's own
  // side the foot lands 5/4 of the displacement beyond the centre of gravity's place at the
  // onset, toward the other foot 1/4; the two differ by one displacement, so the closing foot
  // comes down at the standing width from the other and the centre of gravity stays between
  // the feet, w − Δ/4 from each (w the foot's lateral offset, Δ the side displacement).
  const bool own_side = glm::dot(side, left) * f.lateral > 0;
  // A cross step (toward the other foot with a forward or backward part: crosses() below) lands
  // at the other foot's side of the line of travel, mirrored: beyond the other foot by half the
  // side displacement, half the sagittal part ahead (chosen; docs/progression.md, "Cross steps").
  if (cross) return 0.5 * sagittal + 0.5 * side - f.lateral * left;
  return 0.5 * sagittal + (own_side ? 1.25 : 0.25) * side + f.lateral * left;
}

bool ProgressionProcessor::crosses(const Foot& f, const Vec3& delta, const Mat3& stance) const {
  // Labanotation: a foot passes the other only in a cross step, written with a pin for in front
  // or behind; the score has no pins: a step toward the other foot's side that also goes
  // forward (backward) crosses in front (behind); a plain side step toward it closes (chosen).
  const Vec3 forward = horizontal_unit(stance[0], Vec3(1, 0, 0));
  const Vec3 left = glm::cross(Vec3(0, 0, 1), forward);
  const double side = glm::dot(delta, left), sagittal = glm::dot(delta, forward);
  return side * f.lateral < -1e-9 && std::abs(sagittal) > 1e-9;
}

Vec3 ProgressionProcessor::swing_path(const SwingState& sw, const Vec3& p1, double u) const {
  // The ankle's way from its lift-off to p1 (without the clearance): a smoothstep; a cross step
  // goes forward (backward) first and across later, so that the foot passes the supporting
  // leg in front of (behind) it (chosen: the sagittal part over the first 60% of the swing, the
  // lateral over the last 60%).
  auto smooth = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
  };
  const Vec3 d = p1 - sw.p0;
  if (!sw.cross && !sw.uncross) return sw.p0 + smooth(u) * d;
  const Vec3 along = glm::dot(d, sw.forward) * sw.forward;
  const Vec3 across = d - along;
  // Uncrossing (from the other foot's side back to its own), the reverse: across first, so
  // that the foot passes behind (in front of) the crossed one, which stands ahead (behind).
  // Back from behind, the foot ends its way backward by 90% of the swing, so that it comes down
  // rather than dragging its toes backward over the floor in the last frames (chosen).
  const double back = glm::dot(d, sw.forward) < 0 ? 0.5 : 0.6;
  if (sw.uncross) return sw.p0 + smooth(u / 0.6) * across + smooth((u - 0.4) / back) * along;
  // Behind, the foot comes down on its ball near the floor: across by 90% of the swing, so that
  // in the last frames it comes down rather than brushing the floor sideways (chosen).
  const double end = glm::dot(d, sw.forward) < 0 ? 0.5 : 0.6;
  return sw.p0 + smooth(u / 0.6) * along + smooth((u - 0.4) / end) * across;
}

Vec3 ProgressionProcessor::path_landing(const PathStep& ps, const Vec3& offset) const {
  // The offset of the foot from its step's midpoint, in the step's facing: its part along the
  // chord is laid along the path (the foot's station), the rest across the path's tangent there
  // (so that side steps put both feet on the path, forward steps either side of it).
  const LaidPath& p = paths_.at(ps.path);
  const Vec3 u = horizontal_unit(ps.c1 - ps.c0, p.tangent(ps.mid_arc));
  const double along = glm::dot(offset, u);
  const Vec3 across = flat(offset) - along * u;
  const double station = ps.mid_arc + along;
  const Vec3 t = p.tangent(station);
  const double turn = std::atan2(glm::cross(u, t).z, glm::dot(u, t));
  return p.point(station) + body::rotation_about(Vec3(0, 0, 1), turn) * across;
}

bool ProgressionProcessor::steps_aside(const Vec3& delta, const Mat3& stance) const {
  const Vec3 forward = horizontal_unit(stance[0], Vec3(1, 0, 0));
  return std::abs(glm::dot(delta, glm::cross(Vec3(0, 0, 1), forward))) > 1e-9;
}

double ProgressionProcessor::reach_across(const Rational& t, body::JointName hip_joint,
                                          const Vec3& d, actors::BodyPort& port) const {
  // Chosen: while a side step is active or a foot swings to a side step's landing, the hips
  // sink so that each leg reaches its foot across, the part of hip to ankle along the stance's
  // left taken at the support level's reach (the legs open as in a second position; the
  // sagittal part is a rear foot's, whose heel lifts as in the walk: support_movements.cpp).
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  bool aside =
      active_ && context_.sign_at(active_->sign) &&
      steps_aside(context_.displacement_of(*context_.sign_at(active_->sign), port), stance);
  for (const auto& [ankle, sw] : swinging_) aside = aside || (sw.side && !sw.dispatched);
  double top = 1e300;
  if (!aside) return top;
  const Vec3 left = glm::cross(Vec3(0, 0, 1), horizontal_unit(stance[0], Vec3(1, 0, 0)));
  const double r = levels_.support_radius();
  const double z = port.position(hip_joint).z;
  for (const auto& [ankle, f] : stance_.feet()) {
    Vec3 at = f.rise > 0 ? raised_ankle(f, f.rise) : f.spot;
    if (!f.planted) {
      const auto sw = swinging_.find(ankle);
      if (sw == swinging_.end() || sw->second.dispatched) continue;
      // Where its swing puts it at t, without the clearance (support_movements.cpp).
      const SwingState& s = sw->second;
      const double u = std::clamp(messages::to_double((t - s.lift) / (s.end - s.lift)), 0.0, 1.0);
      Foot landing = f;
      landing.spot = s.p1;
      landing.frame = s.f1;
      const Vec3 p1 = s.rise > 0 ? raised_ankle(landing, s.rise) : s.p1;
      at = swing_path(s, p1, u);
    }
    const Vec3 hip = port.position(f.leg.hip) + d;
    double across = glm::dot(flat(hip - at), left);
    // A foot crossing in the air reaches forward (backward) and across at once: all of its
    // horizontal distance from the hip counts (chosen: the knees bend for a cross step).
    const auto sw = swinging_.find(ankle);
    if (!f.planted && sw != swinging_.end() && (sw->second.cross || sw->second.uncross))
      across = glm::length(flat(hip - at));
    top = std::min(top, z + at.z + std::sqrt(std::max(0.0, r * r - across * across)) - hip.z);
  }
  return top;
}

}  // namespace labansim::progression
