// §4.2.1 90° < Δ < 180°: "include a slight deviation (depending on joints and position)". Our
// reading (docs/execution.md): the slight bump (0.1 of the chain length), or more when the
// chord passes nearer the fixed end than the chain can fold (its minimum reach): the path's
// middle is then lifted onto the minimum reach.
#include <gtest/gtest.h>

#include <cmath>

#include "actors/body_geometry.hpp"
#include "execution_support.hpp"

namespace labansim::actors {
namespace {

using namespace labansim::actors::testing;
using H = messages::Horizontal;
using L = messages::Level;
using S = messages::Sagittal;

constexpr JointName kWrist = JointName::right_wrist;
constexpr JointName kElbow = JointName::right_elbow;
constexpr JointName kShoulder = JointName::right_shoulder;

TEST(DeviationSize, OneSegmentGoesRoundItsSphere) {
  // The forearm from the elbow (one segment: it cannot come nearer than its length), hanging,
  // to (place; high; forward) in the cube convention: Δ = 135°. The chord's middle is at
  // L cos 67.5° from the elbow; the deviation lifts it onto the sphere.
  Body b;
  const double l = b.db.segment(body::SegmentName::right_forearm).distance;
  auto i = interpret_ok(direction(Rational{1}, triple(H::place, L::high, S::forward), kElbow),
                        kWrist, b.port);
  const auto& regs = std::get<DirectionRegisters>(i.registers[0]);
  const auto& p = std::get<PositionDestination>(regs.goal);
  ASSERT_EQ(p.path, PathKind::straight);
  EXPECT_NEAR(p.arc, 3 * body::kPi / 4, 1e-12);
  EXPECT_NEAR(glm::length(p.deviation_peak), l * (1 - std::cos(3 * body::kPi / 8)), 1e-12);
  const Vec3 elbow = b.at(kElbow);
  double worst = 0;
  run(i.registers[0], 10, Rational{1, 10}, b.port,
      [&](int, const StepReport& rep) { worst = std::max(worst, rep.residual); });
  // The one-segment MOVE stays within 0.1 L of the deviated path every cycle (measured: 1.6
  // cm, 0.065 L, at the first cycle; 1.4 mm at the middle); the chord with the 0.1 L bump
  // would leave its middle 0.52 L inside the sphere.
  EXPECT_LT(worst, 0.1 * l);
  expect_near(b.at(kWrist) - elbow, l * glm::normalize(Vec3(1, 0, 1)), 1e-9, "end");
}

TEST(DeviationSize, TheArmKeepsTheSlightBumpUntilItWouldFoldTooFar) {
  Body b;
  const double arm = b.db.segment(body::SegmentName::right_upper_arm).distance +
                     b.db.segment(body::SegmentName::right_forearm).distance;
  const double minimum = min_reach(b.port, body_path(b.port.rooting(), kShoulder, kWrist));
  ASSERT_GT(minimum, 0.1 * arm);
  ASSERT_LT(minimum, 0.5 * arm);
  // Δ = 135° from forward: the chord's middle (0.38 L) is beyond the minimum reach: 0.1 L.
  // Δ ≈ 170.5° (nearly straight down to straight up): the chord passes 0.08 L from the
  // shoulder, nearer than the arm folds: the middle is lifted onto the minimum reach.
  struct Case {
    Vec3 start;
    messages::CoordinateTriple goal;
    bool lifted;
  };
  for (const Case& c : {Case{{1, 0, 0}, triple(H::right, L::middle, S::backward), false},
                        Case{{1, 0, -6}, triple(H::place, L::high, S::place), true}}) {
    Body fresh;
    ASSERT_TRUE(
        fresh.port.move(kWrist, fresh.at(kShoulder) + arm * glm::normalize(c.start), kShoulder)
            .completed);
    auto i = interpret_ok(direction(Rational{1}, c.goal, kShoulder), kWrist, fresh.port);
    const auto& regs = std::get<DirectionRegisters>(i.registers[0]);
    const auto& p = std::get<PositionDestination>(regs.goal);
    ASSERT_EQ(p.path, PathKind::straight);
    const Vec3 mid = (regs.env.current_position + p.to) / 2.0;
    if (c.lifted) {
      EXPECT_GT(glm::length(p.deviation_peak), 0.1 * arm + 0.01);
      EXPECT_NEAR(glm::length(mid + p.deviation_peak), minimum, 1e-12);
    } else {
      EXPECT_NEAR(glm::length(p.deviation_peak), 0.1 * arm, 1e-12);
      EXPECT_GT(glm::length(mid), minimum);
    }
  }
}

}  // namespace
}  // namespace labansim::actors
