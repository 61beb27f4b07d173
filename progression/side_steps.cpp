#include "progression/side_steps.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"

namespace labansim::progression {

Vec3 landing_offset(const Foot& f, const Vec3& delta, const Mat3& stance, bool cross) {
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

bool crosses(const Foot& f, const Vec3& delta, const Mat3& stance) {
  // Labanotation: a foot passes the other only in a cross step, written with a pin for in front
  // or behind; the score has no pins: a step toward the other foot's side that also goes
  // forward (backward) crosses in front (behind); a plain side step toward it closes (chosen).
  const Vec3 forward = horizontal_unit(stance[0], Vec3(1, 0, 0));
  const Vec3 left = glm::cross(Vec3(0, 0, 1), forward);
  const double side = glm::dot(delta, left), sagittal = glm::dot(delta, forward);
  return side * f.lateral < -1e-9 && std::abs(sagittal) > 1e-9;
}

bool steps_aside(const Vec3& delta, const Mat3& stance) {
  const Vec3 forward = horizontal_unit(stance[0], Vec3(1, 0, 0));
  return std::abs(glm::dot(delta, glm::cross(Vec3(0, 0, 1), forward))) > 1e-9;
}

}  // namespace labansim::progression
