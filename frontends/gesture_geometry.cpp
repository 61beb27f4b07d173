#include "frontends/gesture_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdio>

namespace labansim::frontends {
namespace {

using body::SegmentName;

constexpr double kDegree = body::kPi / 180;
/// The plan stays this far (radians) inside every limit: a pose on a limit may be judged just
/// outside by the body's primitives (tolerance 1e-9), whose search for the nearest admissible
/// pose does not keep the segments' twists.
constexpr double kInside = 1e-4;
/// A goal this little (radians) beyond a limit is not reported as limited.
constexpr double kSlack = 1e-3;

double degrees(double radians) { return radians / kDegree; }

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

/// Rotation about the figure's up axis (Z) and about its left axis (Y).
Mat3 about_up(double a) { return body::rotation_about(Vec3(0, 0, 1), a); }
Mat3 about_left(double a) { return body::rotation_about(Vec3(0, 1, 0), a); }

/// `v` (a ball joint's direction) brought kInside within the stop function; `beyond`: how far
/// it was moved.
Vec3 within_stop(const body::StopFunction& stop, const Vec3& v, double& beyond) {
  beyond = 0;
  if (stop(v, -kInside)) return v;
  const Vec3 edge = stop.nearest_admissible(v);
  const double a = body::angle_between(stop.rest, edge);
  const Vec3 axis = glm::cross(stop.rest, edge);
  const Vec3 in = a <= kInside || glm::length(axis) < 1e-12
                      ? stop.rest
                      : body::rotation_about(glm::normalize(axis), a - kInside) * stop.rest;
  beyond = body::angle_between(v, in);
  return in;
}

/// The twist limits kInside narrower.
std::pair<double, double> twist_range(const body::Twist& t) {
  return {t.negative_limit + kInside, t.positive_limit - kInside};
}

/// The twist within the range nearest to `wanted` modulo a turn, and whether one of its values
/// lies inside (then the one nearest `previous`).
std::pair<double, bool> twist_within(double wanted, const body::Twist& t, double previous) {
  const auto [lo, hi] = twist_range(t);
  double best = 0;
  bool found = false;
  for (int m = -2; m <= 2; ++m) {
    const double c = wanted + 2 * body::kPi * m;
    if (c < lo - kSlack || c > hi + kSlack) continue;
    if (!found || std::abs(c - previous) < std::abs(best - previous)) best = std::clamp(c, lo, hi);
    found = true;
  }
  return {best, found};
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
  for (int d = 0; d < 9; ++d) {
    for (int l = 0; l < 3; ++l) {
      const SuiteSign sign{static_cast<SuiteDirection>(d), static_cast<SuiteLevel>(l), 0};
      heads_.push_back(head(suite_vector(suite_angles(sign))));
    }
  }
}

const HeadPose& GestureBody::head(const SuiteSign& sign) const {
  return heads_[static_cast<std::size_t>(sign.direction) * 3 + static_cast<std::size_t>(sign.level)];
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
  double beyond = 0;
  Vec3 v = within_stop(a.upper.stop, glm::normalize(glm::transpose(a.reference) * upper), beyond);
  if (beyond > kSlack) {
    p.limits.push_back("upper arm: the shoulder's stop function (" + fixed(degrees(beyond)) +
                       " deg beyond)");
  }
  p.upper = glm::normalize(a.reference * v);
  const body::Twist& limits = a.upper.twist;
  // The twist that turns the elbow's flexion direction (the hinge's `flexion_toward`, in the
  // upper arm's cross) toward the forearm's direction across the upper arm.
  const Vec3 f = glm::normalize(forearm);
  const Vec3 across = f - glm::dot(f, p.upper) * p.upper;
  const auto [lo, hi] = twist_range(limits);
  double twist = std::clamp(previous_twist, lo, hi);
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
      for (double limit : {lo, hi}) {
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
  flexion = std::clamp(flexion, 0.0, a.forearm_stop.flexion_max - kInside);
  if (std::abs(flexion - wanted_flexion) > kSlack) {
    p.limits.push_back("forearm: the elbow's stop function (flexion " +
                       fixed(degrees(wanted_flexion)) + " deg, admitted " +
                       fixed(degrees(flexion)) + ")");
  } else if (out_of_plane > kSlack && p.limits.empty()) {
    p.limits.push_back("forearm: outside the elbow's hinge plane");
  }
  p.forearm = glm::normalize(std::cos(flexion) * rest + std::sin(flexion) * toward);
  p.flexion = flexion;
  return p;
}

namespace {

using Relations = std::array<double, 6>;  // neck swing x, y, twist; head swing x, y, twist

/// A swing from rest, as a vector (angle times its unit azimuth) in the stop function's (x, y)
/// axes, as a direction in the reference cross; and back.
Vec3 swung(const body::StopFunction& stop, double sx, double sy) {
  const double angle = std::hypot(sx, sy);
  if (angle < 1e-15) return stop.rest;
  return std::cos(angle) * stop.rest + std::sin(angle) * ((sx * stop.x + sy * stop.y) / angle);
}

std::array<double, 3> unswung(const body::StopFunction& stop, const Vec3& v, double twist) {
  const double px = glm::dot(v, stop.x), py = glm::dot(v, stop.y);
  const double side = std::hypot(px, py);
  const double angle = std::atan2(side, glm::dot(v, stop.rest));
  if (side < 1e-15) return {0, 0, twist};
  return {angle * px / side, angle * py / side, twist};
}

/// Levenberg-Marquardt: the relations from `q` whose `look` comes nearest `v`.
template <class Look>
Relations nearest_look(Relations q, const Vec3& v, const Look& look) {
  Vec3 e = look(q) - v;
  double lambda = 1e-3;
  for (int iteration = 0; iteration < 200 && glm::dot(e, e) > 1e-24; ++iteration) {
    std::array<Vec3, 6> jac{};
    for (std::size_t i = 0; i < 6; ++i) {
      auto h = q;
      h[i] += 1e-7;
      jac[i] = (look(h) - v - e) / 1e-7;
    }
    // (J^T J + lambda diag) d = -J^T e, by Gauss-Jordan elimination with partial pivoting.
    double a[6][7];
    for (std::size_t i = 0; i < 6; ++i) {
      for (std::size_t j = 0; j < 6; ++j) a[i][j] = glm::dot(jac[i], jac[j]);
      a[i][i] += lambda * (1 + a[i][i]);
      a[i][6] = -glm::dot(jac[i], e);
    }
    for (std::size_t c = 0; c < 6; ++c) {
      std::size_t pivot = c;
      for (std::size_t i = c + 1; i < 6; ++i) {
        if (std::abs(a[i][c]) > std::abs(a[pivot][c])) pivot = i;
      }
      for (std::size_t j = 0; j < 7; ++j) std::swap(a[c][j], a[pivot][j]);
      if (std::abs(a[c][c]) < 1e-300) continue;
      for (std::size_t i = 0; i < 6; ++i) {
        if (i == c) continue;
        const double m = a[i][c] / a[c][c];
        for (std::size_t j = c; j < 7; ++j) a[i][j] -= m * a[c][j];
      }
    }
    auto next = q;
    for (std::size_t i = 0; i < 6; ++i) {
      if (std::abs(a[i][i]) > 1e-300) next[i] += a[i][6] / a[i][i];
    }
    const Vec3 f = look(next) - v;
    if (glm::dot(f, f) < glm::dot(e, e)) {
      q = next;
      e = f;
      lambda = std::max(lambda / 4, 1e-9);
    } else {
      lambda *= 8;
      if (lambda > 1e9) break;
    }
  }
  return q;
}

}  // namespace

GestureBody::HeadFrames GestureBody::head_frames(const std::array<double, 6>& q,
                                                 bool name_limits) const {
  HeadFrames f;
  const auto within = [&](const body::Segment& s, double sx, double sy, double twist,
                          std::string_view part, Vec3& dir, double& tw) {
    double beyond = 0;
    dir = within_stop(s.stop, swung(s.stop, sx, sy), beyond);
    if (name_limits && beyond > kSlack) f.limits.push_back(std::string(part) + ": stop function");
    const auto [lo, hi] = twist_range(s.twist);
    tw = std::clamp(twist, lo, hi);
    if (name_limits && std::abs(tw - twist) > kSlack) {
      f.limits.push_back(std::string(part) + ": twist limit");
    }
  };
  within(cervical_, q[0], q[1], q[2], "neck", f.neck_dir, f.neck_twist);
  f.neck = db_.frame_for(cervical_.name, thorax_, f.neck_dir, f.neck_twist);
  within(skull_, q[3], q[4], q[5], "head", f.head_dir, f.head_twist);
  f.head = db_.frame_for(skull_.name, f.neck, f.head_dir, f.head_twist);
  return f;
}

HeadPose GestureBody::head(const Vec3& face) const {
  const Vec3 v = glm::normalize(face);
  // A first guess (our choice, docs/frontends.md): the neck bends by two thirds of the nod
  // and turns by a third of the turn, the head by the rest, as their ranges share them
  // (flexion and extension 30 and 15 degrees, rotation 20 and 40).
  const double horizontal = std::hypot(v.x, v.y);
  const double yaw = horizontal > 1e-9 ? std::atan2(v.y, v.x) : 0.0;
  const double pitch = std::atan2(-v.z, horizontal);  // down positive
  const Mat3 neck_guess = about_up(yaw / 3) * about_left(2 * pitch / 3) * cervical_rest_;
  const Mat3 head_guess = about_up(yaw) * about_left(pitch) * skull_rest_;
  const Mat3 neck_relation = glm::transpose(thorax_) * neck_guess;
  const double neck_twist =
      body::twist_of(cervical_.rest_relation, neck_relation, cervical_.twist_reference);
  const Mat3 neck_frame =
      db_.frame_for(cervical_.name, thorax_, glm::normalize(neck_relation[2]), neck_twist);
  const Mat3 head_relation = glm::transpose(neck_frame) * head_guess;
  const double head_twist =
      body::twist_of(skull_.rest_relation, head_relation, skull_.twist_reference);
  const auto n0 = unswung(cervical_.stop, glm::normalize(neck_relation[2]), neck_twist);
  const auto h0 = unswung(skull_.stop, glm::normalize(head_relation[2]), head_twist);
  // Over the six relations, each evaluation brought within the limits: the exact pose where
  // one is admitted, else the nearest.
  const Relations q = nearest_look({n0[0], n0[1], n0[2], h0[0], h0[1], h0[2]}, v,
                                   [&](const Relations& r) {
                                     return glm::normalize(head_frames(r, false).head *
                                                           skull_.local_directions.forward);
                                   });
  const HeadFrames f = head_frames(q, true);
  HeadPose p;
  p.face = glm::normalize(f.head * skull_.local_directions.forward);
  const double short_by = degrees(body::angle_between(p.face, v));
  if (short_by > degrees(kSlack)) {
    p.limits.push_back("the neck's and the head's ranges turn the face to within " +
                       fixed(short_by) + " deg");
    for (const auto& l : f.limits) p.limits.push_back(l);
  }
  p.neck = glm::normalize(f.neck[2]);
  p.neck_twist = f.neck_twist;
  p.head = glm::normalize(f.head[2]);
  p.head_in_neck = glm::normalize(f.head_dir);
  p.head_twist = f.head_twist;
  return p;
}

}  // namespace labansim::frontends
