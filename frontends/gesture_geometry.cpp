#include "frontends/gesture_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace labansim::frontends {
namespace {

using body::SegmentName;

constexpr double kDegree = body::kPi / 180;

double degrees(double radians) { return radians / kDegree; }

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

/// Rotation about the figure's up axis (Z) and about its left axis (Y).
Mat3 about_up(double a) { return body::rotation_about(Vec3(0, 0, 1), a); }
Mat3 about_left(double a) { return body::rotation_about(Vec3(0, 1, 0), a); }

/// The twist within [negative, positive] nearest to `wanted` modulo a turn, and whether one
/// of its values lies inside.
std::pair<double, bool> twist_within(double wanted, const body::Twist& t, double previous) {
  double best = 0;
  bool found = false;
  for (int m = -2; m <= 2; ++m) {
    const double c = wanted + 2 * body::kPi * m;
    if (c < t.negative_limit - 1e-12 || c > t.positive_limit + 1e-12) continue;
    if (!found || std::abs(c - previous) < std::abs(best - previous)) best = c;
    found = true;
  }
  return {best, found};
}

/// The segment's relation (direction and twist) clamped to its stop function and twist limits;
/// `limits` names what was not admitted.
struct Clamped {
  Vec3 direction;
  double twist;
};
Clamped clamp_relation(const body::Segment& s, const Mat3& relation, std::string_view part,
                       std::vector<std::string>& limits) {
  Clamped c;
  c.direction = glm::normalize(relation[2]);
  c.twist = body::twist_of(s.rest_relation, relation, s.twist_reference);
  if (!s.stop(c.direction)) {
    const Vec3 near = s.stop.nearest_admissible(c.direction);
    limits.push_back(std::string(part) + ": stop function (" +
                     fixed(degrees(body::angle_between(c.direction, near))) + " deg beyond)");
    c.direction = near;
  }
  const double lo = s.twist.negative_limit, hi = s.twist.positive_limit;
  if (c.twist < lo - 1e-12 || c.twist > hi + 1e-12) {
    const double clamped = std::clamp(c.twist, lo, hi);
    limits.push_back(std::string(part) + ": twist limit (" +
                     fixed(degrees(std::abs(c.twist - clamped))) + " deg beyond)");
    c.twist = clamped;
  }
  return c;
}

}  // namespace

Vec3 suite_vector(const SuiteAngles& a) {
  const double t = a.theta * kDegree, p = a.phi * kDegree;
  return Vec3(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
}

const GestureBody& GestureBody::standard() {
  static const GestureBody body(body::BodyDataBase::standard());
  return body;
}

GestureBody::GestureBody(const body::BodyDataBase& db) : db_(db) {
  const SegmentName uppers[2] = {SegmentName::right_upper_arm, SegmentName::left_upper_arm};
  const SegmentName forearms[2] = {SegmentName::right_forearm, SegmentName::left_forearm};
  for (int i = 0; i < 2; ++i) {
    arms_[i].upper = db.segment(uppers[i]);
    arms_[i].reference = db.segment(arms_[i].upper.reference).frame;
    arms_[i].forearm_stop = db.segment(forearms[i]).stop;
  }
  cervical_ = db.segment(SegmentName::cervical);
  skull_ = db.segment(SegmentName::skull);
  thorax_ = db.segment(cervical_.reference).frame;
  cervical_rest_ = cervical_.frame;
  skull_rest_ = skull_.frame;
}

Mat3 GestureBody::upper_arm_frame(bool left, const Vec3& upper, double twist) const {
  const Arm& a = arms_[left ? 1 : 0];
  return db_.frame_for(a.upper.name, a.reference, glm::transpose(a.reference) * upper, twist);
}

ArmPose GestureBody::arm(bool left, const Vec3& upper, const Vec3& forearm,
                         double previous_twist) const {
  const Arm& a = arms_[left ? 1 : 0];
  ArmPose p;
  // The upper arm's direction, in its reference (the collarbone's) cross.
  Vec3 v = glm::normalize(glm::transpose(a.reference) * upper);
  if (!a.upper.stop(v)) {
    const Vec3 near = a.upper.stop.nearest_admissible(v);
    p.limits.push_back("upper arm: the shoulder's stop function (" +
                       fixed(degrees(body::angle_between(v, near))) + " deg beyond)");
    v = near;
  }
  p.upper = glm::normalize(a.reference * v);
  const body::Twist& limits = a.upper.twist;
  // The twist that turns the elbow's flexion direction (the hinge's `flexion_toward`, in the
  // upper arm's cross) toward the forearm's direction across the upper arm.
  const Vec3 f = glm::normalize(forearm);
  const Vec3 across = f - glm::dot(f, p.upper) * p.upper;
  double twist = std::clamp(previous_twist, limits.negative_limit, limits.positive_limit);
  if (glm::length(across) > 1e-9) {
    const Mat3 untwisted = upper_arm_frame(left, p.upper, 0.0);
    const Vec3 n0 = untwisted * a.forearm_stop.flexion_toward;
    const Vec3 g = glm::normalize(across);
    const double wanted = std::atan2(glm::dot(glm::cross(n0, g), p.upper), glm::dot(n0, g));
    const auto [inside, found] = twist_within(wanted, limits, previous_twist);
    if (found) {
      twist = inside;
    } else {
      // Neither limit reaches: the one whose hinge plane comes nearer the forearm.
      double best_error = 10;
      for (double limit : {limits.negative_limit, limits.positive_limit}) {
        const Vec3 n = body::rotation_about(p.upper, limit) * n0;
        const double error = std::abs(std::atan2(glm::dot(glm::cross(n, g), p.upper),
                                                  glm::dot(n, g)));
        if (error < best_error) {
          best_error = error;
          twist = limit;
        }
      }
      p.limits.push_back("upper arm: the shoulder's twist limit (" + fixed(degrees(best_error)) +
                         " deg short of the forearm's plane)");
    }
  }
  p.twist = twist;
  // The forearm in the hinge plane, its flexion within [0, flexion_max].
  const Mat3 frame = upper_arm_frame(left, p.upper, twist);
  const Vec3 rest = glm::normalize(frame * a.forearm_stop.rest);
  const Vec3 toward = glm::normalize(frame * a.forearm_stop.flexion_toward);
  double flexion = std::atan2(glm::dot(f, toward), glm::dot(f, rest));
  const double out_of_plane = std::abs(glm::dot(f, glm::cross(rest, toward)));
  const double wanted_flexion = flexion;
  if (flexion < 0) flexion = flexion < -body::kPi / 2 - a.forearm_stop.flexion_max / 2
                                 ? a.forearm_stop.flexion_max
                                 : 0.0;
  flexion = std::clamp(flexion, 0.0, a.forearm_stop.flexion_max);
  if (std::abs(flexion - wanted_flexion) > 1e-9) {
    p.limits.push_back("forearm: the elbow's stop function (flexion " +
                       fixed(degrees(wanted_flexion)) + " deg, admitted " +
                       fixed(degrees(flexion)) + ")");
  } else if (out_of_plane > 1e-6 && p.limits.empty()) {
    p.limits.push_back("forearm: outside the elbow's hinge plane");
  }
  p.forearm = glm::normalize(std::cos(flexion) * rest + std::sin(flexion) * toward);
  return p;
}

HeadPose GestureBody::head(const Vec3& face) const {
  HeadPose p;
  const Vec3 v = glm::normalize(face);
  const double horizontal = std::hypot(v.x, v.y);
  const double yaw = horizontal > 1e-9 ? std::atan2(v.y, v.x) : 0.0;
  const double pitch = std::atan2(-v.z, horizontal);  // down positive
  // Our choice (docs/frontends.md): the neck takes a third of the turn and two thirds of the
  // nod, the head the rest, as their ranges (rotation 20 and 40 deg, flexion and extension 30
  // and 15 deg) are shared.
  const Mat3 neck_goal = about_up(yaw / 3) * about_left(2 * pitch / 3) * cervical_rest_;
  const Mat3 head_goal = about_up(yaw) * about_left(pitch) * skull_rest_;
  const Clamped neck = clamp_relation(cervical_, glm::transpose(thorax_) * neck_goal, "neck",
                                      p.limits);
  const Mat3 neck_frame = db_.frame_for(cervical_.name, thorax_, neck.direction, neck.twist);
  const Clamped head = clamp_relation(skull_, glm::transpose(neck_frame) * head_goal, "head",
                                      p.limits);
  const Mat3 head_frame = db_.frame_for(skull_.name, neck_frame, head.direction, head.twist);
  p.neck = glm::normalize(neck_frame[2]);
  p.neck_twist = neck.twist;
  p.head = glm::normalize(head_frame[2]);
  p.head_twist = head.twist;
  p.face = glm::normalize(head_frame * skull_.local_directions.forward);
  return p;
}

}  // namespace labansim::frontends
