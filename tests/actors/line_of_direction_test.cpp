// §4.1.1 `tangent: (real; real)`, "the tangent to the current path (given as a vector in the
// plane of the floor)": a placement modifier's `line of direction tangent` is the horizontal
// direction in which the processor's joint travels at the end of its current path (the last
// direction sign it interpreted), not the stance's forward (docs/execution.md).
#include <gtest/gtest.h>

#include <cmath>

#include "actors/cross_of_axes.hpp"
#include "execution_support.hpp"

namespace labansim::actors {
namespace {

using namespace labansim::actors::testing;
using H = messages::Horizontal;
using L = messages::Level;
using S = messages::Sagittal;

constexpr JointName kWrist = JointName::right_wrist;
constexpr JointName kShoulder = JointName::right_shoulder;
const Rational kTenth{1, 10};

class LineOfDirection : public ::testing::Test {
 protected:
  void point_arm(const Vec3& u) {
    ASSERT_TRUE(
        b.port.move(kWrist, b.at(kShoulder) + arm() * glm::normalize(u), kShoulder).completed);
  }
  double arm() {
    return b.db.segment(body::SegmentName::right_upper_arm).distance +
           b.db.segment(body::SegmentName::right_forearm).distance;
  }
  Vec3 wrist_from_shoulder() { return b.at(kWrist) - b.at(kShoulder); }
  // Interprets with the processor's own cross and runs the sign to its end (cycles of 1/10).
  Interpretation execute(messages::DirectionSign s) {
    Interpretation i = interpret(s, kWrist, cross, b.port, {});
    EXPECT_FALSE(i.refused) << i.refused.value_or("");
    const int cycles = boost::rational_cast<int>(s.duration / kTenth);
    run(i.registers[0], cycles, kTenth, b.port);
    return i;
  }
  // A sign in a cross at the shoulder whose forward is the line of direction.
  static messages::DirectionSign along_line(messages::CoordinateTriple t, bool tangent) {
    auto s = direction(Rational{1}, t, kShoulder);
    messages::PlacementModifier p;
    p.origin = messages::InternalOrigin{kShoulder};
    p.orientation.backward_forward = messages::LineOfDirection{tangent};
    s.modifiers.placement = p;
    return s;
  }

  Body b;
  ProcessorCross cross = initial_cross(kShoulder);
};

TEST_F(LineOfDirection, RadialPathTangentAtItsEnd) {
  point_arm({0, -1, 0});  // out to the right side
  // From the side to the front, a horizontal quarter circle: at its end the wrist travels left.
  execute(direction(Rational{1}, triple(H::place, L::middle, S::forward), kShoulder));
  expect_near(wrist_from_shoulder(), Vec3(arm(), 0, 0), 1e-9, "forward");
  ASSERT_TRUE(cross.path_tangent);
  expect_near(*cross.path_tangent, Vec3(0, 1, 0), 1e-12, "the tangent");
  // (right; middle; backward) in the tangent's cross: forward = room left, right = room
  // forward, backward = room right: the wrist goes forward-right.
  auto i = execute(along_line(triple(H::right, L::middle, S::backward), true));
  const auto frame = b.port.resolve(std::get<DirectionRegisters>(i.registers[0]).env.cross);
  ASSERT_TRUE(frame);
  expect_near(Vec3(frame->axes[0]), Vec3(0, 1, 0), 1e-12, "forward axis");
  expect_near(Vec3(frame->axes[1]), Vec3(-1, 0, 0), 1e-12, "left axis");
  expect_near(Vec3(frame->axes[2]), Vec3(0, 0, 1), 1e-12, "up axis");
  expect_near(wrist_from_shoulder(), arm() * glm::normalize(Vec3(1, -1, 0)), 1e-9, "end");
  // That sign's own path (a radial eighth of a circle from forward toward the right) is now
  // the current one: the wrist travels right-backward at its end.
  expect_near(*cross.path_tangent, glm::normalize(Vec3(-1, -1, 0)), 1e-12, "next tangent");
}

TEST_F(LineOfDirection, WithoutTheFlagTheStanceForward) {
  point_arm({0, -1, 0});
  execute(direction(Rational{1}, triple(H::place, L::middle, S::forward), kShoulder));
  ProcessorCross kept = cross;
  auto i = interpret(along_line(triple(H::right, L::middle, S::backward), false), kWrist, kept,
                     b.port, {});
  ASSERT_FALSE(i.refused);
  const auto& r = std::get<DirectionRegisters>(i.registers[0]);
  const auto frame = b.port.resolve(r.env.cross);
  ASSERT_TRUE(frame);
  expect_near(Vec3(frame->axes[0]), Vec3(1, 0, 0), 1e-12, "the stance's forward");
  const Vec3 to = body::to_room_direction(*frame, std::get<PositionDestination>(r.goal).to);
  expect_near(to, arm() * glm::normalize(Vec3(-1, -1, 0)), 1e-12, "right backward in the room");
}

TEST_F(LineOfDirection, StraightPathAndMovementTangents) {
  // Δ = 135° (forward to right-backward): a straight path, its chord is the tangent.
  point_arm({1, 0, 0});
  execute(direction(Rational{1}, triple(H::right, L::middle, S::backward), kShoulder));
  const Vec3 chord = glm::normalize(Vec3(-1, -1, 0) / std::sqrt(2.0) - Vec3(1, 0, 0));
  expect_near(*cross.path_tangent, chord, 1e-12, "chord");
  // A movement: its direction of travel.
  point_arm({1, 0, 0});
  execute(direction(Rational{1}, triple(H::right, L::middle, S::place), kShoulder,
                    messages::DescriptionKind::movement));
  expect_near(*cross.path_tangent, Vec3(0, -1, 0), 1e-12, "movement");
}

TEST_F(LineOfDirection, NoHorizontalPathKeepsTheStance) {
  // Hanging to forward: the path ends travelling up, no tangent in the floor.
  execute(direction(Rational{1}, triple(H::place, L::middle, S::forward), kShoulder));
  EXPECT_FALSE(cross.path_tangent);
  auto i = interpret(along_line(triple(H::place, L::middle, S::forward), true), kWrist, cross,
                     b.port, {});
  ASSERT_FALSE(i.refused);
  const auto frame = b.port.resolve(std::get<DirectionRegisters>(i.registers[0]).env.cross);
  ASSERT_TRUE(frame);
  expect_near(Vec3(frame->axes[0]), Vec3(1, 0, 0), 1e-12, "the stance's forward");
}

}  // namespace
}  // namespace labansim::actors
