// §6.1 side steps under a shape path (examples/side_circle.score: eight steps to the right, the
// right foot opening and the left closing, on a counterclockwise circle of radius 1.5 m whose
// centre is in front of the figure), in numbers: the feet never cross (each ankle stays on its
// own side of the body's sagittal plane, the ankles never closer than 5 cm), each landing is
// a side-step width from the other foot along the path, each step's centre of gravity
// midpoint lies on the circle (Figure 6.1's rule), no supporting foot slides.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;

constexpr double kRadius = 1.5;
constexpr int kSigns = 8;

using testing::at;
body::Vec3 flat(const body::Vec3& v) { return {v.x, v.y, 0.0}; }

const network::FigureResult& stepper() {
  static const auto r = testing::run_program(testing::read_example("side_circle.score"));
  return r.figures[0];
}

const messages::PoseRecord& pose_at(const Rational& t) {
  for (const auto& p : stepper().poses) {
    if (p.time == t) return p;
  }
  throw std::runtime_error("no frame at that time");
}

// The circle's centre: 1.5 m in front of the centre of gravity at the start.
body::Vec3 centre() {
  const auto& p0 = stepper().poses.front();
  const body::Mat3& pelvis = p0.crosses[static_cast<std::size_t>(body::index(SegmentName::pelvis))];
  return flat(at(p0, JointName::center_of_gravity)) + kRadius * glm::normalize(flat(pelvis[0]));
}

// The midpoint (by arc length) of the centre of gravity's path over [t0, t1].
body::Vec3 midpoint(const Rational& t0, const Rational& t1) {
  std::vector<body::Vec3> trace;
  for (const auto& p : stepper().poses) {
    if (p.time >= t0 && p.time <= t1) trace.push_back(flat(at(p, JointName::center_of_gravity)));
  }
  double total = 0;
  for (std::size_t i = 1; i < trace.size(); ++i) total += glm::length(trace[i] - trace[i - 1]);
  double run = 0;
  for (std::size_t i = 1; i < trace.size(); ++i) {
    const double l = glm::length(trace[i] - trace[i - 1]);
    if (run + l >= total / 2)
      return trace[i - 1] + (total / 2 - run) / l * (trace[i] - trace[i - 1]);
    run += l;
  }
  return trace.back();
}

// The signed distance of an ankle from the body's sagittal plane (through the pelvis, spanned
// by its forward and up): positive on the body's left.
double leftward(const messages::PoseRecord& p, JointName ankle) {
  const body::Mat3& pelvis = p.crosses[static_cast<std::size_t>(body::index(SegmentName::pelvis))];
  return glm::dot(at(p, ankle) - at(p, JointName::center_hip), pelvis[1]);
}

TEST(SideSteps, TheFeetNeverCross) {
  // Up to the last sign each ankle stays on its own side of the sagittal plane by 3 cm or more
  // and the ankles stay 5 cm or more apart; in the last sign (§2.4: no support sign after it,
  // the centre of gravity comes over the supporting left foot's contact area) the left ankle
  // comes under the body and the freed right foot stays on the right.
  double nearest = 1e9, left_min = 1e9, right_min = 1e9;
  for (const auto& p : stepper().poses) {
    const double l = leftward(p, JointName::left_ankle), r = -leftward(p, JointName::right_ankle);
    nearest = std::min(nearest,
                       glm::length(at(p, JointName::left_ankle) - at(p, JointName::right_ankle)));
    if (p.time < Rational(kSigns - 1)) {
      left_min = std::min(left_min, l);
      right_min = std::min(right_min, r);
    } else {
      EXPECT_GT(r, 0.05) << testing::to_double(p.time);
      EXPECT_GT(l, -0.03) << testing::to_double(p.time);
    }
  }
  EXPECT_GT(left_min, 0.03);
  EXPECT_GT(right_min, 0.03);
  EXPECT_GT(nearest, 0.05);
  std::printf("side steps: nearest ankles %.4f m, left side >= %.4f m, right side >= %.4f m\n",
              nearest, left_min, right_min);
}

TEST(SideSteps, EachLandingIsASideStepWidthFromTheOtherFootAlongThePath) {
  // At each sign's start (the landing of its foot) the feet are on the circle, the opening
  // right foot 2 w + 2 Δ from the left one, the closing left foot 2 w from the right one (w the
  // ankle's lateral offset at the start, Δ = 0.15 leg length the side step's displacement) within
  // 1 cm, each along the path: their chord within 3 degrees of the circle's tangent at their
  // middle (each foot lands at the pelvis's offset from the centre of gravity as it was when
  // its swing was planned, which changes by millimetres as the legs open and close: 3 degrees
  // over the closed feet's 17 cm is 9 mm), both ankles within 1 cm of the same distance from the
  // centre.
  const auto& p0 = stepper().poses.front();
  const double leg = stepper().standard.position(JointName::left_hip).z;
  const double delta = 0.15 * leg;
  const body::Mat3& pelvis0 =
      p0.crosses[static_cast<std::size_t>(body::index(SegmentName::pelvis))];
  const double w = std::abs(glm::dot(stepper().standard.position(JointName::left_ankle) -
                                         stepper().standard.position(JointName::right_ankle),
                                     glm::normalize(flat(pelvis0[1])))) /
                   2;
  const body::Vec3 o = centre();
  for (int k = 1; k < kSigns; ++k) {
    const auto& p = pose_at(Rational(k));
    const body::Vec3 l = flat(at(p, JointName::left_ankle)),
                     r = flat(at(p, JointName::right_ankle));
    const double width = glm::length(l - r);
    EXPECT_NEAR(width, k % 2 == 0 ? 2 * w + 2 * delta : 2 * w, 0.01) << k;
    const body::Vec3 m = (l + r) / 2.0 - o;
    const body::Vec3 tangent = glm::normalize(body::Vec3(-m.y, m.x, 0));
    const double angle =
        std::acos(std::min(1.0, std::abs(glm::dot(glm::normalize(r - l), tangent))));
    EXPECT_LT(angle / body::kDegree, 3.0) << k;
    const double radial = glm::length(l - o) - glm::length(r - o);
    EXPECT_LT(std::abs(radial), 0.01) << k;
    std::printf("landing %d: feet %.4f m apart, %.3f deg off the tangent, radii differ %.4f m\n", k,
                width, angle / body::kDegree, radial);
  }
}

TEST(SideSteps, EachStepsCentreOfGravityMidpointLiesOnTheCircle) {
  const body::Vec3 o = centre();
  double worst = 0;
  for (int k = 0; k < kSigns - 1; ++k) {
    const double off = glm::length(midpoint(Rational(k), Rational(k + 1)) - o) - kRadius;
    worst = std::max(worst, std::abs(off));
    EXPECT_LT(std::abs(off), 1e-3) << k;
  }
  std::printf("side steps: midpoints within %.5f m of the circle\n", worst);
  // It goes round, counterclockwise.
  const body::Vec3 s0 = flat(at(stepper().poses.front(), JointName::center_of_gravity)) - o;
  const body::Vec3 m = midpoint(Rational(kSigns - 2), Rational(kSigns - 1)) - o;
  EXPECT_GT(std::atan2(glm::cross(s0, m).z, glm::dot(s0, m)) / body::kDegree, 20.0);
}

TEST(SideSteps, NoSupportingFootSlidesAndEveryBoneKeepsItsLength) {
  double worst = 0;
  const std::size_t compared = testing::expect_no_slide(stepper(), &worst);
  EXPECT_GT(compared, 500u);
  std::printf("side steps: %zu comparisons, worst slide %.6f m\n", compared, worst);
  testing::expect_bone_lengths(stepper());
}

}  // namespace
}  // namespace labansim
