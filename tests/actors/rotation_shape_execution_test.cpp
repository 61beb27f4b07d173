// §4.2 in numbers for revolutions, facings and shapes, and §4.3's order within a processor.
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

constexpr JointName kElbow = JointName::right_elbow;
constexpr JointName kWrist = JointName::right_wrist;
constexpr JointName kShoulder = JointName::right_shoulder;
const messages::Surface kPalm{
    {kWrist, JointName::right_end_of_hand}, Rational{1, 2}, Rational{1, 4}};

messages::RevolutionSign revolution(
    messages::RevolutionAxis axis, messages::RevolutionSense sense, Rational magnitude,
    messages::RevolutionKind kind,
    messages::RevolutionOrigin origin = messages::RevolutionOrigin::current) {
  messages::RevolutionSign r;
  r.duration = Rational{1};
  r.proximal_joint = kElbow;
  r.axis = std::move(axis);
  r.amount = {sense, magnitude, origin};
  r.kind = kind;
  return r;
}

TEST(RevolutionExecution, ForearmRotatesAQuarterAboutRightLeft) {
  Body b;
  const double forearm = b.length(kElbow, kWrist);
  // Clockwise about the left axis (+Y) = -90° by the right-hand rule: the forearm swings
  // from hanging to forward (elbow flexion).
  auto i =
      interpret_ok(revolution(messages::DirectionDescription{triple(H::left, L::middle, S::place)},
                              messages::RevolutionSense::clockwise, Rational{1, 4},
                              messages::RevolutionKind::rotate),
                   kWrist, b.port);
  const double r = std::sqrt(0.5);
  run(i.registers[0], 10, Rational{1, 10}, b.port, [&](int k, const StepReport& rep) {
    EXPECT_TRUE(rep.completed) << k;
    if (k == 5)
      expect_near(b.at(kWrist) - b.at(kElbow), forearm * Vec3(r, 0, -r), kMillimetre, "half");
  });
  expect_near(b.at(kWrist) - b.at(kElbow), Vec3(forearm, 0, 0), kMillimetre, "end");
  EXPECT_NEAR(std::get<RevolutionRegisters>(i.registers[0]).change_remaining, 0, 1e-12);
}

TEST(RevolutionExecution, HyperextensionPassesThroughTheElbowToTheShoulder) {
  Body b;
  const Vec3 shoulder0 = b.at(kShoulder);
  // Counterclockwise about the left axis: the forearm would bend backward past the elbow's
  // stop. §4.2.1: the hinge transmits the rotation to the upper arm, the shoulder absorbs it
  // up to its own stop, and what is left is reported.
  auto i =
      interpret_ok(revolution(messages::DirectionDescription{triple(H::left, L::middle, S::place)},
                              messages::RevolutionSense::counterclockwise, Rational{1, 4},
                              messages::RevolutionKind::rotate),
                   kWrist, b.port);
  const auto reports = run(i.registers[0], 4, Rational{1, 4}, b.port);
  for (const auto& rep : reports) {
    ASSERT_FALSE(rep.transmitted_to.empty());
    EXPECT_EQ(rep.transmitted_to.front(), kShoulder);
  }
  // The elbow stayed straight; the whole arm swung backward (-X) about the shoulder.
  const Vec3 upper = b.at(kElbow) - b.at(kShoulder);
  const Vec3 fore = b.at(kWrist) - b.at(kElbow);
  EXPECT_LT(body::angle_between(upper, fore), 1e-6);
  expect_near(b.at(kShoulder), shoulder0, 1e-9, "the shoulder stays");
  // The shoulder's backward stop is 60° (AAOS extension, body/anthropometry.cpp): the last 30°
  // of the quarter turn are refused and reported.
  const double swing = std::atan2(-upper.x, -upper.z);
  EXPECT_NEAR(swing * 180 / M_PI, 60, 0.1);
  bool limited = false;
  for (const auto& rep : reports)
    for (const auto& l : rep.limits)
      if (l.segment == body::SegmentName::right_upper_arm && l.kind == body::LimitKind::stop) {
        limited = true;
        EXPECT_FALSE(describe(l).empty());
      }
  EXPECT_TRUE(limited);
  EXPECT_FALSE(reports.back().completed);
  // A transmitted rotation forces an inclusion (§4.1.1): the scope now starts at the shoulder.
  EXPECT_EQ(std::get<RevolutionRegisters>(i.registers[0]).env.augmented_scope_joint, kShoulder);
}

TEST(RevolutionExecution, ForearmTwistsAnEighthTurnsThePalm) {
  Body b;
  const Vec3 palm0 = surface_point(b.port, kPalm).normal;
  expect_near(palm0, Vec3(0, 1, 0), 1e-6, "the right palm faces the thigh (medial, +Y)");
  auto i = interpret_ok(
      revolution(messages::Segment{kElbow, kWrist}, messages::RevolutionSense::counterclockwise,
                 Rational{1, 8}, messages::RevolutionKind::twist),
      kWrist, b.port);
  run(i.registers[0], 8, Rational{1, 8}, b.port,
      [&](int, const StepReport& rep) { EXPECT_TRUE(rep.completed); });
  // +45° about the forearm's axis, elbow -> wrist = down: +Y turns toward +X.
  const double r = std::sqrt(0.5);
  expect_near(surface_point(b.port, kPalm).normal, Vec3(r, r, 0), 1e-3, "palm");
  expect_near(b.at(kWrist) - b.at(kElbow), Vec3(0, 0, -b.length(kElbow, kWrist)), 1e-6);
}

TEST(FacingExecution, PalmFacesForwardThroughTheUniversalJoints) {
  Body b;
  messages::FacingSign f{Rational{1}, kPalm, triple(H::place, L::middle, S::forward), std::nullopt};
  auto i = interpret_ok(f, kWrist, b.port);
  const auto& regs = std::get<FacingRegisters>(i.registers[0]);
  EXPECT_EQ(regs.segment, body::SegmentName::right_hand);
  EXPECT_EQ(regs.env.fixed_end, kWrist);  // §4.1.3: the processor itself
  // Palm +Y to +X: the acute-angle axis is -Z in the room, the hand's own +Z.
  expect_near(regs.action.axis, Vec3(0, 0, 1), 1e-6, "axis (hand cross)");
  std::vector<JointName> transmitted;
  run(i.registers[0], 10, Rational{1, 10}, b.port, [&](int, const StepReport& rep) {
    EXPECT_TRUE(rep.completed) << (rep.limits.empty() ? "" : describe(rep.limits.back()));
    transmitted.insert(transmitted.end(), rep.transmitted_to.begin(), rep.transmitted_to.end());
  });
  expect_near(surface_point(b.port, kPalm).normal, Vec3(1, 0, 0), 1e-3, "palm forward");
  // The wrist has no twist: the rotation went on to the forearm (elbow as fixed end) and,
  // past the forearm's 80° supination, to the upper arm (shoulder).
  ASSERT_FALSE(transmitted.empty());
  EXPECT_EQ(transmitted.front(), kElbow);
  EXPECT_NE(std::find(transmitted.begin(), transmitted.end(), kShoulder), transmitted.end());
}

TEST(FacingExecution, AFacingOfKindTwistTurnsOnlyAboutTheSegment) {
  Body b;
  // The forearm forward and horizontal (elbow flexed 90°): its twist axis is the room's +X.
  b.port.rotate(kWrist, Vec3(0, 1, 0), -body::kPi / 2, kElbow);
  const messages::Surface front{{kElbow, kWrist}, Rational{1, 2}, Rational{0}};
  const Vec3 front0 = surface_point(b.port, front).normal;
  // A goal 30° about +X from the front but tilted 40° toward the forearm's line: a twist can
  // only achieve the part of it seen along the forearm, 30°.
  const Vec3 along(1, 0, 0);
  const Vec3 across = body::rotation_about(along, body::kPi / 6) * front0;
  const Vec3 goal =
      std::cos(body::kPi * 40 / 180) * across + std::sin(body::kPi * 40 / 180) * along;
  // §4.1.2: an absolute twist revolution becomes a facing of kind twist of the forearm's front;
  // its goal is then replaced by the tilted one.
  auto i = interpret_ok(
      revolution(messages::DirectionDescription{triple(H::place, L::high, S::place)},
                 messages::RevolutionSense::clockwise, Rational{0}, messages::RevolutionKind::twist,
                 messages::RevolutionOrigin::absolute),
      kWrist, b.port);
  auto& regs = std::get<FacingRegisters>(i.registers[0]);
  ASSERT_EQ(regs.segment, body::SegmentName::right_forearm);
  ASSERT_EQ(regs.facing_modifier, messages::RevolutionKind::twist);
  ASSERT_EQ(regs.env.fixed_end, kElbow);
  const auto frame = b.port.resolve(regs.env.cross);
  ASSERT_TRUE(frame);
  regs.action.goal = body::from_room_direction(*frame, goal);
  const Vec3 wrist0 = b.at(kWrist);
  run(i.registers[0], 4, Rational{1, 4}, b.port, [&](int k, const StepReport& rep) {
    EXPECT_TRUE(rep.completed) << k;
    if (k == 2)
      expect_near(surface_point(b.port, front).normal,
                  body::rotation_about(along, body::kPi / 12) * front0, 1e-6, "half way, 15°");
  });
  expect_near(surface_point(b.port, front).normal, across, 1e-6, "30° about the forearm");
  expect_near(b.at(kWrist), wrist0, 1e-9, "a twist does not move the wrist");
}

TEST(FacingAxis, RulesOf413) {
  expect_near(*facing_axis({0, 1, 0}, {1, 0, 0}), Vec3(0, 0, -1), 1e-12, "acute");
  expect_near(*facing_axis({1, 0, 0}, {-1, 0, 0}), Vec3(0, 0, 1), 1e-12, "opposed: Z");
  expect_near(*facing_axis({0, 0, 1}, {0, 0, -1}), Vec3(1, 0, 0), 1e-12, "along Z: X");
  EXPECT_FALSE(facing_axis({0, 1, 0}, {0, 2, 0}));  // achieved
}

TEST(RevolutionExecution, FromAbsoluteBecomesAFacing) {
  Body b;
  auto i = interpret_ok(
      revolution(messages::DirectionDescription{triple(H::place, L::high, S::place)},
                 messages::RevolutionSense::clockwise, Rational{0},
                 messages::RevolutionKind::rotate, messages::RevolutionOrigin::absolute),
      kWrist, b.port);
  ASSERT_TRUE(std::holds_alternative<FacingRegisters>(i.registers[0]));
  EXPECT_EQ(local_order(i.registers[0]), 5);
}

class ShapeExecution : public ::testing::Test {
 protected:
  Body b;
  double upper() { return b.db.segment(body::SegmentName::right_upper_arm).distance; }
  double fore() { return b.db.segment(body::SegmentName::right_forearm).distance; }
};

TEST_F(ShapeExecution, PositionFitsTheSegmentsFromTheFixedEnd) {
  // Forward, then up, in proportion 1 : fore/upper; scaled to the arm's length.
  messages::ShapeDescription s;
  s.duration = Rational{1};
  s.proximal_joint = kShoulder;
  s.kind = messages::DescriptionKind::position;
  s.path = {{0, 0, 0}, {1, 0, 0}, {1, 0, fore() / upper()}};
  auto i = interpret_ok(s, kWrist, b.port);
  run(i.registers[0], 10, Rational{1, 10}, b.port, [&](int k, const StepReport& rep) {
    EXPECT_TRUE(rep.completed) << k << (rep.limits.empty() ? "" : describe(rep.limits.back()));
  });
  expect_near(b.at(kElbow) - b.at(kShoulder), Vec3(upper(), 0, 0), kMillimetre, "elbow");
  expect_near(b.at(kWrist) - b.at(kElbow), Vec3(0, 0, fore()), kMillimetre, "wrist");
}

// A 10 cm square in the sagittal plane, a shape movement of the wrist in 4 time units.
messages::ShapeDescription square_movement() {
  messages::ShapeDescription s;
  s.duration = Rational{4};
  s.proximal_joint = kShoulder;
  s.kind = messages::DescriptionKind::movement;
  s.path = {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0, 0.1}, {0, 0, 0.1}, {0, 0, 0}};
  return s;
}

TEST_F(ShapeExecution, MovementAlongASquareIsEvenInLength) {
  // The forearm forward (elbow flexed 90°), then a 10 cm square in the sagittal plane.
  ASSERT_TRUE(b.port.rotate(kWrist, {0, 1, 0}, -body::kPi / 2, kElbow).completed);
  const messages::ShapeDescription s = square_movement();
  const Vec3 start = b.at(kWrist);
  auto i = interpret_ok(s, kWrist, b.port);
  const std::vector<Vec3> corners{{0.1, 0, 0}, {0.1, 0, 0.1}, {0, 0, 0.1}, {0, 0, 0}};
  run(i.registers[0], 40, Rational{1, 10}, b.port, [&](int k, const StepReport& rep) {
    EXPECT_TRUE(rep.completed) << k;
    if (k % 10 == 0) expect_near(b.at(kWrist) - start, corners[k / 10 - 1], kMillimetre, "corner");
    if (k == 5) expect_near(b.at(kWrist) - start, Vec3(0.05, 0, 0), kMillimetre, "mid side");
    if (k == 25) expect_near(b.at(kWrist) - start, Vec3(0.05, 0, 0.1), kMillimetre, "mid top");
  });
}

// The wrist's track along the 10 cm square of the test above in `cycles` cycles: its largest
// turn between successive cycles' displacements, the spread of their lengths, its nearest
// approach to each corner, and where it ends.
struct Track {
  double largest_turn = 0, shortest = 1e9, longest = 0;
  std::vector<double> nearest_corner;
  Vec3 end;
};

Track square_track(ShapePaths paths, int cycles) {
  Body b;
  EXPECT_TRUE(b.port.rotate(kWrist, {0, 1, 0}, -body::kPi / 2, kElbow).completed);
  const messages::ShapeDescription s = square_movement();
  const Vec3 start = b.at(kWrist);
  InterpretOptions o;
  o.shape_paths = paths;
  auto i = interpret_ok(s, kWrist, b.port, o);
  const std::vector<Vec3> corners{{0.1, 0, 0}, {0.1, 0, 0.1}, {0, 0, 0.1}};
  Track t;
  t.nearest_corner.assign(corners.size(), 1e9);
  Vec3 last = start, last_step(0);
  run(i.registers[0], cycles, Rational{4, cycles}, b.port, [&](int k, const StepReport& rep) {
    EXPECT_TRUE(rep.completed) << k;
    const Vec3 now = b.at(kWrist);
    const Vec3 step = now - last;
    t.shortest = std::min(t.shortest, glm::length(step));
    t.longest = std::max(t.longest, glm::length(step));
    if (k > 1) t.largest_turn = std::max(t.largest_turn, body::angle_between(last_step, step));
    for (std::size_t c = 0; c < corners.size(); ++c)
      t.nearest_corner[c] = std::min(t.nearest_corner[c], glm::length(now - start - corners[c]));
    last = now;
    last_step = step;
  });
  t.end = last - start;
  return t;
}

TEST_F(ShapeExecution, CubicPathsSmoothTheCornersAndStayEvenInLength) {
  const Track linear = square_track(ShapePaths::linear, 400);
  const Track cubic = square_track(ShapePaths::cubic, 400);
  // The paper's straight lines turn 90° at the corners; the cubic curve through the same points
  // turns a few degrees a cycle (32 samples a span, its curvature highest at the points).
  EXPECT_GT(linear.largest_turn, body::kPi * 80 / 180);
  EXPECT_LT(cubic.largest_turn, body::kPi * 10 / 180);
  // §4.2.2 "distribute the movement evenly over the total length of the path": of the curve.
  EXPECT_LT(cubic.longest / cubic.shortest, 1.02);
  // It still passes through every point of the shape and ends at the last one.
  for (double d : cubic.nearest_corner) EXPECT_LT(d, kMillimetre);
  expect_near(cubic.end, Vec3(0), 1e-6, "end");
}

TEST(LocalOrder, DefaultOrderOf43) {
  messages::ShapeDescription sm, sp;
  sm.kind = messages::DescriptionKind::movement;
  sp.kind = messages::DescriptionKind::position;
  messages::RevolutionSign rot, tw;
  rot.kind = messages::RevolutionKind::rotate;
  tw.kind = messages::RevolutionKind::twist;
  messages::DirectionSign dm, dp;
  dm.kind = messages::DescriptionKind::movement;
  dp.kind = messages::DescriptionKind::position;
  EXPECT_EQ(local_order(messages::Instruction{sm}), 1);
  EXPECT_EQ(local_order(messages::Instruction{sp}), 2);
  EXPECT_EQ(local_order(messages::Instruction{rot}), 3);
  EXPECT_EQ(local_order(messages::Instruction{tw}), 4);
  EXPECT_EQ(local_order(messages::Instruction{messages::FacingSign{}}), 5);
  EXPECT_EQ(local_order(messages::Instruction{dm}), 6);
  EXPECT_EQ(local_order(messages::Instruction{dp}), 7);
  EXPECT_EQ(local_order(messages::Instruction{messages::NullInstruction{}}), 8);
}

}  // namespace
}  // namespace labansim::actors
