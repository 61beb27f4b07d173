// Side steps without a path (examples/side_steps.score: four steps to the right, the right foot
// opening, the left closing) and diagonal steps (examples/diagonal_steps.score: a forward step,
// the right foot right-forward, the left foot left-forward, a forward step), in numbers: the
// centre of gravity's displacement per sign, where the feet land, no crossing, no sliding.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using testing::pelvis_yaw;

using body::JointName;
using body::SegmentName;
using messages::Rational;

using testing::at;

using testing::pose_at;

// The standard body's measures the processor reads (docs/progression.md): leg length (hip joint
// height), the step length 0.45 of it, the side step's 0.15 of it, and each ankle's lateral
// offset w from the centre of gravity.
struct Measures {
  double step = 0, side = 0, w = 0;
};
Measures measures(const network::FigureResult& f) {
  const double leg = f.standard.position(JointName::left_hip).z;
  const double w = (f.standard.position(JointName::left_ankle).y -
                    f.standard.position(JointName::right_ankle).y) /
                   2;
  return {0.45 * leg, 0.15 * leg, w};
}

TEST(SideSteps, FourStepsToTheRightOpenAndCloseTheFeet) {
  const auto r = testing::run_program(testing::read_example("side_steps.score"));
  const auto& f = r.figures[0];
  const Measures m = measures(f);
  ASSERT_GT(f.poses.size(), 90u);
  const double x0 = at(f.poses.front(), JointName::center_of_gravity).x;
  for (const auto& p : f.poses) {
    const double t = testing::to_double(p.time);
    EXPECT_NEAR(pelvis_yaw(p), 0.0, 0.5) << t;  // facing front throughout
    // No travel forward (up to the last sign, which ends over the left foot's contact area).
    if (p.time <= Rational(3)) {
      EXPECT_NEAR(at(p, JointName::center_of_gravity).x, x0, 0.01) << t;
    }
    // The feet never cross: the right ankle right of the left by 10 cm or more.
    EXPECT_GT(at(p, JointName::left_ankle).y - at(p, JointName::right_ankle).y, 0.1) << t;
  }
  // Each sign but the last (§2.4: it ends over the supporting foot) carries the centre of
  // gravity a side step's length to the right.
  for (int k = 0; k < 3; ++k) {
    const double y0 = at(pose_at(f, Rational(k)), JointName::center_of_gravity).y;
    const double y1 = at(pose_at(f, Rational(k + 1)), JointName::center_of_gravity).y;
    EXPECT_NEAR(y1 - y0, -m.side, 5e-3) << k;
  }
  // The landings: the left foot closes to the standing width 2w (at 1 and 3), the right opens
  // to 2w + 2 side (at 2).
  const auto width = [&](int t) {
    const auto& p = pose_at(f, Rational(t));
    return at(p, JointName::left_ankle).y - at(p, JointName::right_ankle).y;
  };
  EXPECT_NEAR(width(1), 2 * m.w, 0.01);
  EXPECT_NEAR(width(2), 2 * m.w + 2 * m.side, 0.01);
  EXPECT_NEAR(width(3), 2 * m.w, 0.01);
  EXPECT_GT(testing::expect_no_slide(f), 200u);
  testing::expect_bone_lengths(f);
  std::printf("side steps: widths %.4f %.4f %.4f (2w = %.4f, side %.4f)\n", width(1), width(2),
              width(3), 2 * m.w, m.side);
}

TEST(DiagonalSteps, TheCentreOfGravityTravelsEachDiagonal) {
  const auto r = testing::run_program(testing::read_example("diagonal_steps.score"));
  const auto& f = r.figures[0];
  const Measures m = measures(f);
  ASSERT_GT(f.poses.size(), 90u);
  const auto cog = [&](int t) { return at(pose_at(f, Rational(t)), JointName::center_of_gravity); };
  // §2.4 per sign: the direction normalised, its forward part a step length, its side part a
  // side step's (docs/progression.md, "Support movements").
  const double s2 = std::sqrt(2.0);
  const body::Vec3 d1 = cog(2) - cog(1), d2 = cog(3) - cog(2), d0 = cog(1) - cog(0);
  EXPECT_NEAR(d0.x, m.step, 0.01);
  EXPECT_NEAR(d0.y, 0.0, 0.01);
  EXPECT_NEAR(d1.x, m.step / s2, 0.01);
  EXPECT_NEAR(d1.y, -m.side / s2, 0.01);
  EXPECT_NEAR(d2.x, m.step / s2, 0.01);
  EXPECT_NEAR(d2.y, m.side / s2, 0.01);
  // The right foot lands at 1 half the step's forward part ahead of the centre of gravity, 5/4
  // of its side part beyond it on its own side, plus its lateral offset (side_steps.cpp); the
  // left at 2 likewise to the left. Forward, within 3 cm: the hips sink for the legs to reach
  // across (side_steps.cpp, reach_across), and a swing lands shorter rather than beyond the
  // leg's reach (measured 2.0 and 2.7 cm short).
  const auto landing = [&](int t, JointName ankle) {
    return at(pose_at(f, Rational(t)), ankle) - cog(t);
  };
  const body::Vec3 rl = landing(1, JointName::right_ankle), ll = landing(2, JointName::left_ankle);
  EXPECT_NEAR(rl.x, 0.5 * m.step / s2, 0.03);
  EXPECT_NEAR(rl.y, -(m.w + 1.25 * m.side / s2), 0.015);
  EXPECT_NEAR(ll.x, 0.5 * m.step / s2, 0.03);
  EXPECT_NEAR(ll.y, m.w + 1.25 * m.side / s2, 0.015);
  for (const auto& p : f.poses) {
    EXPECT_NEAR(pelvis_yaw(p), 0.0, 0.5) << testing::to_double(p.time);
    EXPECT_GT(at(p, JointName::left_ankle).y - at(p, JointName::right_ankle).y, 0.1)
        << testing::to_double(p.time);
  }
  EXPECT_GT(testing::expect_no_slide(f), 200u);
  testing::expect_bone_lengths(f);
  std::printf("diagonal: per sign (%.4f, %.4f) (%.4f, %.4f); landings (%.4f, %.4f) (%.4f, %.4f)\n",
              d1.x, d1.y, d2.x, d2.y, rl.x, rl.y, ll.x, ll.y);
}

}  // namespace
}  // namespace labansim
