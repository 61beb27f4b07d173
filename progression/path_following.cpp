#include "progression/path_following.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"
#include "progression/support_sign.hpp"

namespace labansim::progression {

using body::JointName;
using messages::to_double;

PathFollowing::PathFollowing(const ProgressionContext& context, const Stance& stance,
                             const SupportLevels& levels)
    : context_(context), stance_(stance), levels_(levels) {}

void PathFollowing::lay(const Rational& t, actors::BodyPort& port) {
  if (laid_.size() != context_.whole_body.size()) laid_.assign(context_.whole_body.size(), false);
  for (std::size_t i = 0; i < context_.whole_body.size(); ++i) {
    const auto* shape = std::get_if<messages::ShapeDescription>(context_.whole_body[i].first);
    const Rational start = context_.whole_body[i].second;
    if (laid_[i] || !shape || start > t) continue;
    laid_[i] = true;
    // §6.1: "A shape description of the position kind must describe the relative positions of
    // support joints" (position_shapes.hpp); "when the shape description is a movement, it
    // defines the (approximate) path of the center of gravity".
    if (shape->kind != messages::DescriptionKind::movement) continue;
    const Mat3 stance = port.cross(body::SegmentName::whole_body);
    LaidPath path = lay_path(*shape, start, port.position(JointName::center_of_gravity), stance);
    if (path.samples.empty()) continue;
    const std::size_t index = paths_.size();
    paths_.push_back(std::move(path));
    face_steps(lay_steps(index, stance, port), stance);
  }
}

std::vector<std::size_t> PathFollowing::lay_steps(std::size_t index, const Mat3& stance,
                                                  actors::BodyPort& port) {
  const LaidPath& p = paths_[index];
  // The steps under the path, one after the other: each from where the last one ended, its
  // midpoint on the path (Figure 6.1), its length the sign's step length.
  Vec3 c = flat(port.position(JointName::center_of_gravity));
  double after = 0;
  double yaw = yaw_of(flat(stance[0]));
  std::vector<std::size_t> chain;
  std::optional<Rational> previous_start;
  for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
    const SignInterval& sg = context_.plan.signs[k];
    if (sg.start < p.start || sg.start >= p.end || !context_.sign_at(k) ||
        !stance_.feet().count(sg.joint))
      continue;
    if (steps_.count(k) || (previous_start && *previous_start == sg.start)) continue;
    previous_start = sg.start;
    const Vec3 delta = context_.displacement_of(*context_.sign_at(k), port);
    const double length = glm::length(delta);
    PathStep ps;
    ps.path = index;
    ps.c0 = c;
    ps.mid = c;
    ps.c1 = c;
    ps.mid_arc = after;
    ps.yaw = yaw;
    if (length > 1e-9) {
      const auto m = midpoint_arc(p, c, length / 2, after);
      if (!m) continue;
      // The sign's direction in the stance (forward, side, diagonal) stays that direction
      // relative to the path: the stance turns so that it points along the step's chord.
      const double bearing = yaw_of(delta) - yaw_of(flat(stance[0]));
      ps.mid_arc = *m;
      ps.mid = p.point(*m);
      ps.c1 = 2.0 * ps.mid - c;
      ps.yaw = yaw + std::remainder(yaw_of(ps.c1 - c) - bearing - yaw, 2 * body::kPi);
    }
    steps_[k] = ps;
    chain.push_back(k);
    c = ps.c1;
    after = ps.mid_arc;
    yaw = ps.yaw;
  }
  return chain;
}

void PathFollowing::face_steps(const std::vector<std::size_t>& chain, const Mat3& stance) {
  // The facing is the step's at its midpoint and turns steadily between midpoints (chosen).
  double begin = yaw_of(flat(stance[0]));
  for (std::size_t j = 0; j < chain.size(); ++j) {
    PathStep& ps = steps_.at(chain[j]);
    ps.yaw_begin = begin;
    ps.yaw_end = j + 1 < chain.size() ? (ps.yaw + steps_.at(chain[j + 1]).yaw) / 2 : ps.yaw;
    begin = ps.yaw_end;
  }
}

double PathFollowing::rise_at(const PathStep& ps, double w) const {
  // The centre of gravity at `w` of its step (0 at c0, 1 at c1): its station along the path is
  // from half a step before the midpoint to half a step after.
  const double station = ps.mid_arc + (w - 0.5) * glm::length(ps.c1 - ps.c0);
  return std::clamp(
      paths_.at(ps.path).height(station),
      -(context_.options.support_reach - context_.options.low_reach) * context_.figure.reach,
      levels_.high_lift());
}

const PathStep* PathFollowing::step(std::size_t sign) const {
  const auto ps = steps_.find(sign);
  return ps != steps_.end() ? &ps->second : nullptr;
}

void PathFollowing::follow(const Rational& t, const Rational& t1, actors::BodyPort& port,
                           const std::optional<Active>& active) {
  // The sign under a path that is active now (the latest begun).
  const PathStep* ps = nullptr;
  const SignInterval* sg = nullptr;
  for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
    const SignInterval& s = context_.plan.signs[k];
    if (s.start <= t && t < s.end && step(k)) {
      ps = step(k);
      sg = &s;
    }
  }
  if (!ps) return;
  // The whole body turns about the vertical through the centre of gravity; planted feet keep
  // their spot and frame (the legs turn at the hips), the landing foot comes down turned.
  const double f = std::clamp(to_double((t1 - sg->start) / (sg->end - sg->start)), 0.0, 1.0);
  // §6.1 "the path is defined in three dimensions": the centre of gravity rises or sinks with
  // the path's z where it is along the step (its station: from half a step before the midpoint
  // to half a step after, as the pendulum carries it), within what the legs can do (chosen: down to
  // the low level's bend, up to the high level's rise; docs/progression.md, "Paths that rise").
  double w = f;  // where the centre of gravity is along its step: the pendulum's parameter
  if (active && &context_.plan.signs[active->sign] == sg &&
      std::abs(active->s1 - active->s0) > 1e-12)
    w = (std::sin(active->theta0 + (active->theta1 - active->theta0) * f) - active->s0) /
        (active->s1 - active->s0);
  rise_ = rise_at(*ps, w);
  // A turn taken by a step under the path adds to its facing (turns.hpp).
  const double target = ps->yaw_begin + (ps->yaw_end - ps->yaw_begin) * f + turn_;
  const double now = yaw_of(flat(port.cross(body::SegmentName::whole_body)[0]));
  const double delta = std::remainder(target - now, 2 * body::kPi);
  if (std::abs(delta) > 1e-12)
    port.rotate(JointName::center_of_gravity, Vec3(0, 0, 1), delta, JointName::center_of_gravity);
}

Vec3 PathFollowing::landing(const PathStep& ps, const Vec3& offset) const {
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

}  // namespace labansim::progression
