// §4.2.1 and §4.2.2 in numbers: direction signs of the right wrist from the right shoulder in
// the default gravity-aligned cross (the §2.2.1 example), with end poses known analytically.
#include <gtest/gtest.h>

#include <cmath>

#include "actors/direction_vector.hpp"
#include "execution_support.hpp"

namespace labansim::actors {
namespace {

using namespace labansim::actors::testing;
using H = messages::Horizontal;
using L = messages::Level;
using S = messages::Sagittal;
using messages::CoordinateConvention;

constexpr JointName kWrist = JointName::right_wrist;
constexpr JointName kShoulder = JointName::right_shoulder;
const Rational kTenth{1, 10};

class DirectionExecution : public ::testing::Test {
 protected:
  /// The arm straight along `u` from the shoulder (set up directly, not by an instruction).
  void point_arm(const Vec3& u) {
    const auto r = b.port.move(kWrist, b.at(kShoulder) + arm() * glm::normalize(u), kShoulder);
    ASSERT_TRUE(r.completed);
  }
  double arm() {
    return b.db.segment(body::SegmentName::right_upper_arm).distance +
           b.db.segment(body::SegmentName::right_forearm).distance;
  }
  Vec3 wrist_from_shoulder() { return b.at(kWrist) - b.at(kShoulder); }

  Body b;
};

TEST_F(DirectionExecution, PlaceHighForwardRadialFromLowForward) {
  const double r = std::sqrt(0.5);
  point_arm({r, 0, -r});  // (place; low; forward): Δ = 90° to (place; high; forward)
  auto i = interpret_ok(direction(Rational{1}, triple(H::place, L::high, S::forward), kShoulder),
                        kWrist, b.port);
  auto& regs = std::get<DirectionRegisters>(i.registers[0]);
  ASSERT_EQ(std::get<PositionDestination>(regs.goal).path, PathKind::radial);
  const Vec3 shoulder = b.at(kShoulder);
  run(i.registers[0], 10, kTenth, b.port, [&](int k, const StepReport& rep) {
    EXPECT_TRUE(rep.completed) << k;
    if (k == 5) expect_near(wrist_from_shoulder(), Vec3(arm(), 0, 0), kMillimetre, "half");
    EXPECT_EQ(rep.finished, k == 10);
  });
  expect_near(b.at(kShoulder), shoulder, 1e-9, "the fixed end stays");
  expect_near(wrist_from_shoulder(), arm() * Vec3(r, 0, r), kMillimetre, "end");
}

TEST_F(DirectionExecution, CornerTripleInBothConventions) {
  for (auto convention : {CoordinateConvention::cube, CoordinateConvention::sphere}) {
    Body fresh;
    b.db = fresh.db;
    point_arm({1, 0, 0});
    InterpretOptions o;
    o.convention = convention;
    const auto t = triple(H::right, L::high, S::forward);
    auto i = interpret_ok(direction(Rational{1}, t, kShoulder), kWrist, b.port, o);
    const Vec3 u = *unit_direction(t, convention);
    const Vec3 mid = glm::normalize(Vec3(1, 0, 0) + u);  // the great-circle midpoint
    run(i.registers[0], 10, kTenth, b.port, [&](int k, const StepReport&) {
      if (k == 5) expect_near(wrist_from_shoulder(), arm() * mid, kMillimetre, "half");
    });
    expect_near(wrist_from_shoulder(), arm() * u, kMillimetre, "end");
  }
}

TEST_F(DirectionExecution, PlaceLowPlaceFromForward) {
  point_arm({1, 0, 0});
  auto i = interpret_ok(direction(Rational{2}, triple(H::place, L::low, S::place), kShoulder),
                        kWrist, b.port);
  const double r = std::sqrt(0.5);
  run(i.registers[0], 8, Rational{1, 4}, b.port, [&](int k, const StepReport&) {
    if (k == 4) expect_near(wrist_from_shoulder(), arm() * Vec3(r, 0, -r), kMillimetre, "half");
  });
  expect_near(wrist_from_shoulder(), Vec3(0, 0, -arm()), kMillimetre, "end");
}

TEST_F(DirectionExecution, AngularModifierHalfway) {
  point_arm({1, 0, 0});
  messages::ModifiedCoordinateTriple m;
  m.head = triple(H::place, L::middle, S::forward);
  m.tail.push_back(
      messages::AngularModifier{Rational{1, 2}, triple(H::place, L::high, S::forward)});
  auto i = interpret_ok(direction(Rational{1}, m, kShoulder), kWrist, b.port);
  run(i.registers[0], 4, Rational{1, 4}, b.port);
  const double a = 22.5 * body::kDegree;
  expect_near(wrist_from_shoulder(), arm() * Vec3(std::cos(a), 0, std::sin(a)), kMillimetre);
}

TEST_F(DirectionExecution, ObtuseArcTakesTheStraightPathWithDeviation) {
  // Hanging (standard position) to (right; high; place): Δ = 135°.
  const auto t = triple(H::right, L::high, S::place);
  auto i = interpret_ok(direction(Rational{1}, t, kShoulder), kWrist, b.port);
  const auto& regs = std::get<DirectionRegisters>(i.registers[0]);
  const auto& p = std::get<PositionDestination>(regs.goal);
  ASSERT_EQ(p.path, PathKind::straight);
  EXPECT_NEAR(p.arc, 135 * body::kDegree, 1e-2);  // the arm hangs nearly straight down
  ASSERT_EQ(regs.modifiers.bends.size(), 1u);     // the elbow: nil, "whatever is necessary"
  EXPECT_EQ(regs.modifiers.bends[0].location, JointName::right_elbow);
  EXPECT_FALSE(regs.modifiers.bends[0].achieve);
  const Vec3 start = regs.env.current_position, goal = p.to;
  run(i.registers[0], 10, kTenth, b.port, [&](int k, const StepReport& rep) {
    if (k != 5) return;
    EXPECT_TRUE(rep.completed) << (rep.limits.empty() ? "" : describe(rep.limits[0]));
    // Chord midpoint plus the full deviation peak (sin(pi/2) = 1).
    expect_near(wrist_from_shoulder(), (start + goal) / 2.0 + p.deviation_peak, kMillimetre,
                "half");
    EXPECT_LT(glm::length(wrist_from_shoulder()), 0.8 * arm());  // the elbow bends
  });
  expect_near(wrist_from_shoulder(), arm() * *unit_direction(t, CoordinateConvention::cube),
              kMillimetre, "end");
}

TEST_F(DirectionExecution, OppositeArcGoesThroughForward) {
  point_arm({0, 0, -1});
  auto i = interpret_ok(direction(Rational{1}, triple(H::place, L::high, S::place), kShoulder),
                        kWrist, b.port);
  ASSERT_EQ(std::get<PositionDestination>(std::get<DirectionRegisters>(i.registers[0]).goal).path,
            PathKind::radial);
  run(i.registers[0], 10, kTenth, b.port, [&](int k, const StepReport&) {
    if (k == 5) expect_near(wrist_from_shoulder(), Vec3(arm(), 0, 0), kMillimetre, "half");
  });
  expect_near(wrist_from_shoulder(), Vec3(0, 0, arm()), kMillimetre, "end");
}

TEST_F(DirectionExecution, RadialModifierBendsToTheChosenDistance) {
  point_arm({1, 0, 0});
  messages::ModifiedCoordinateTriple m;
  m.head = triple(H::place, L::middle, S::forward);
  messages::Surface inside{{kShoulder, kWrist}, Rational{1, 2}, Rational{1, 2}};
  m.tail.push_back(
      messages::BendStretch{{messages::BendStretchKind::bend, Rational{1, 2}}, inside});
  auto i = interpret_ok(direction(Rational{1}, m, kShoulder), kWrist, b.port);
  run(i.registers[0], 5, Rational{1, 5}, b.port);
  const double u = b.db.segment(body::SegmentName::right_upper_arm).distance;
  const double f = b.db.segment(body::SegmentName::right_forearm).distance;
  const double flex = b.db.segment(body::SegmentName::right_forearm).stop.flexion_max;
  const double minimum = std::sqrt(u * u + f * f + 2 * u * f * std::cos(flex));
  const double expected = arm() - 0.5 * (arm() - minimum);
  expect_near(wrist_from_shoulder(), Vec3(expected, 0, 0), kMillimetre);
}

TEST_F(DirectionExecution, MovementUpByTheDefaultRate) {
  const Vec3 start = wrist_from_shoulder();
  auto i = interpret_ok(direction(Rational{1}, triple(H::place, L::high, S::place), kShoulder,
                                  messages::DescriptionKind::movement),
                        kWrist, b.port);
  const double magnitude = InterpretOptions{}.movement_rate;  // 0.25 m in one time unit
  run(i.registers[0], 10, kTenth, b.port, [&](int k, const StepReport& rep) {
    EXPECT_TRUE(rep.completed) << k;
    if (k == 5) expect_near(wrist_from_shoulder(), start + Vec3(0, 0, magnitude / 2), kMillimetre);
  });
  expect_near(wrist_from_shoulder(), start + Vec3(0, 0, magnitude), kMillimetre);
}

TEST_F(DirectionExecution, HoldIsReestablishedEveryCycle) {
  // A hold in a cross fixed in the room: whatever else moves the wrist, it comes back.
  messages::PlacementModifier room;
  room.origin = messages::ExternalOrigin{messages::WholeRoom{}};
  room.orientation.low_high = messages::SpaceOrientation{triple(H::place, L::low, S::place),
                                                         triple(H::place, L::high, S::place)};
  room.orientation.backward_forward = messages::SpaceOrientation{
      triple(H::place, L::middle, S::backward), triple(H::place, L::middle, S::forward)};
  auto sign = direction(Rational{1}, triple(H::place, L::middle, S::place), kShoulder,
                        messages::DescriptionKind::movement);
  sign.modifiers.placement = room;
  point_arm({1, 0, -1});
  const Vec3 held = b.at(kWrist);
  auto i = interpret_ok(sign, kWrist, b.port);
  ASSERT_TRUE(
      std::get<MovementDestination>(std::get<DirectionRegisters>(i.registers[0]).goal).hold);
  for (int k = 0; k < 10; ++k) {
    // Another processor moves the wrist (earlier in the cycle).
    b.port.move(kWrist, b.at(kShoulder) + Vec3(0.3, -0.1 * k, -0.3), kShoulder);
    step(i.registers[0], kTenth, b.port);
    expect_near(b.at(kWrist), held, kMillimetre, "held");
  }
}

TEST_F(DirectionExecution, ProcessorKeepsItsCrossWithoutPlacementModifier) {
  messages::PlacementModifier p;
  p.origin = messages::InternalOrigin{JointName::center_shoulder};
  p.orientation.low_high =
      messages::BodyOrientation{JointName::center_hip, JointName::center_shoulder};
  p.orientation.right_left = messages::BodyOrientation{kShoulder, JointName::left_shoulder};
  auto first = direction(Rational{1}, triple(H::place, L::low, S::place), kShoulder);
  first.modifiers.placement = p;
  ProcessorCross cross = initial_cross(kShoulder);
  const auto a = interpret(first, kWrist, cross, b.port);
  const auto c = interpret(direction(Rational{1}, triple(H::place, L::low, S::forward), kShoulder),
                           kWrist, cross, b.port);
  EXPECT_FALSE(cross.is_default);
  EXPECT_EQ(std::get<DirectionRegisters>(a.registers[0]).env.cross,
            std::get<DirectionRegisters>(c.registers[0]).env.cross);
  EXPECT_EQ(std::get<DirectionRegisters>(c.registers[0]).env.cross.origin,
            (std::variant<JointName, body::AbsoluteVector, body::LocalVector>(
                JointName::center_shoulder)));
}

TEST_F(DirectionExecution, InclusionAugmentsTheScopeAndBendsTheTorso) {
  auto sign = direction(Rational{1}, triple(H::place, L::high, S::forward), kShoulder);
  sign.modifiers.inclusions.push_back(
      messages::Inclusion{Rational{0},
                          {JointName::center_shoulder, JointName::lower_rim_of_rib_cage},
                          messages::Degree::greater});
  auto i = interpret_ok(sign, kWrist, b.port);
  const auto& regs = std::get<DirectionRegisters>(i.registers[0]);
  EXPECT_EQ(regs.env.fixed_end, kShoulder);
  EXPECT_EQ(regs.env.augmented_scope_joint, JointName::upper_rim_of_pelvis);
  int inclusions = 0;  // (Δ = 135° adds the elbow's nil bend too)
  for (const auto& bend : regs.modifiers.bends) {
    if (bend.role != BendRole::inclusion) continue;
    ++inclusions;
    EXPECT_EQ(bend.achieve, Rational(1, 2));
  }
  EXPECT_EQ(inclusions, 2);
  const Vec3 chest = b.at(JointName::center_shoulder);
  run(i.registers[0], 10, kTenth, b.port);
  EXPECT_GT(glm::length(b.at(JointName::center_shoulder) - chest), 0.01);  // the torso moved
  // The position is still achieved relative to the (moved) shoulder.
  expect_near(wrist_from_shoulder(), arm() * glm::normalize(Vec3(1, 0, 1)), kMillimetre);
}

TEST_F(DirectionExecution, LeadingGuidanceAndSuccessionRegisters) {
  auto sign = direction(Rational{2}, triple(H::place, L::middle, S::forward), kShoulder);
  messages::Surface back_of_hand{
      {kWrist, JointName::right_end_of_hand}, Rational{1, 2}, Rational{3, 4}};
  sign.modifiers.intermediate_joints.push_back(
      {Rational{0}, messages::Leading{{JointName::right_elbow}}});
  sign.modifiers.intermediate_joints.push_back({Rational{0}, messages::Outward{}});
  sign.modifiers.intermediate_joints.push_back({Rational{0}, messages::Guidance{back_of_hand}});
  auto i = interpret_ok(sign, kWrist, b.port);
  ASSERT_EQ(i.registers.size(), 2u);  // the direction sign and its generated facing
  const auto& regs = std::get<DirectionRegisters>(i.registers[0]);
  // Leading: bend and cancel (2); outward over shoulder and elbow: 2 x 2.
  ASSERT_EQ(regs.modifiers.bends.size(), 6u);
  EXPECT_EQ(regs.modifiers.bends[0].achieve, Rational(1, 4));
  EXPECT_EQ(regs.modifiers.bends[1].achieve, Rational(0));
  EXPECT_EQ(regs.modifiers.bends[2].location, kShoulder);  // outward: proximal first
  EXPECT_EQ(regs.modifiers.bends[4].location, JointName::right_elbow);
  const auto& facing = std::get<FacingRegisters>(i.registers[1]);
  EXPECT_EQ(facing.duration, Rational(1));  // half the direction sign
  EXPECT_EQ(facing.segment, body::SegmentName::right_hand);
  // Running them reports what happened and ends at the position.
  std::vector<StepReport> reports = run(i.registers[0], 20, kTenth, b.port);
  expect_near(wrist_from_shoulder(), Vec3(arm(), 0, 0), 5 * kMillimetre, "end");
}

// §4.1.1 leading/following of a surface: the point's place along the hand decides which end of
// the hand goes first (docs/execution.md). The arm rises from forward middle to place high over
// 2; the bend peaks at 1 and is cancelled at 2. Measured: how far the hand tips toward the
// travel, (hand direction - forearm direction) . travel, at the peak.
TEST_F(DirectionExecution, ASurfaceLeadsByItsPlaceAlongTheSegment) {
  const Vec3 travel = glm::normalize(Vec3(-1, 0, 1));
  auto tip_at_peak = [&](std::optional<decltype(messages::IntermediateJoints::kind)> kind,
                         Vec3* end) {
    Body fresh;
    b.db = fresh.db;
    point_arm({1, 0, 0});
    auto sign = direction(Rational{2}, triple(H::place, L::high, S::place), kShoulder);
    if (kind) sign.modifiers.intermediate_joints.push_back({Rational{0}, *kind});
    auto i = interpret_ok(sign, kWrist, b.port);
    double tip = 0;
    run(i.registers[0], 20, kTenth, b.port, [&](int k, const StepReport&) {
      if (k != 10) return;
      const Vec3 hand = glm::normalize(b.at(JointName::right_end_of_hand) - b.at(kWrist));
      const Vec3 forearm = glm::normalize(b.at(kWrist) - b.at(JointName::right_elbow));
      tip = glm::dot(hand - forearm, travel);
    });
    *end = b.at(JointName::right_end_of_hand);
    return tip;
  };
  auto surface = [](int eighths) {
    return messages::Surface{
        {kWrist, JointName::right_end_of_hand}, Rational{eighths, 8}, Rational{0}};
  };
  using messages::Following;
  using messages::Leading;
  Vec3 plain_end, joint_end, far_end, near_end, follow_end, middle_end;
  const double plain = tip_at_peak(std::nullopt, &plain_end);
  const double joint = tip_at_peak(Leading{{JointName::right_end_of_hand}}, &joint_end) - plain;
  const double far = tip_at_peak(Leading{{surface(7)}}, &far_end) - plain;    // u = 7/8
  const double near = tip_at_peak(Leading{{surface(1)}}, &near_end) - plain;  // u = 1/8
  const double follow = tip_at_peak(Following{{surface(7)}}, &follow_end) - plain;
  Vec3 joint_follow_end;
  const double joint_follow =
      tip_at_peak(Following{{JointName::right_end_of_hand}}, &joint_follow_end) - plain;
  const double middle = tip_at_peak(Leading{{surface(4)}}, &middle_end) - plain;  // u = 1/2
  EXPECT_GT(joint, 0.05);  // the end of the hand leads: the hand tips toward the travel
  EXPECT_GT(far, 0.0);     // a point near the end leads the same way, 3/4 as far
  EXPECT_NEAR(far / joint, 0.75, 0.08);
  // A point near the wrist: the wrist goes first, the hand trails, 3/4 of the joint's
  // following (the bend is a fraction of the wrist's limit on that side, not the same angle).
  EXPECT_LT(joint_follow, -0.05);
  EXPECT_NEAR(near / joint_follow, 0.75, 0.08);
  EXPECT_NEAR(follow, near, 1e-9);  // following the far point is leading the near one
  EXPECT_NEAR(middle, 0.0, 1e-9);   // the middle: no bend
  // Every bend is cancelled: the same end as without the modifier.
  for (const Vec3& e : {joint_end, far_end, near_end, follow_end, middle_end, joint_follow_end})
    expect_near(e, plain_end, kMillimetre, "cancelled");
}

TEST_F(DirectionExecution, RefusesAFixedEndThatIsNotProximal) {
  ProcessorCross cross = initial_cross(kShoulder);
  const auto i = interpret(
      direction(Rational{1}, triple(H::place, L::high, S::place), JointName::left_shoulder), kWrist,
      cross, b.port);
  EXPECT_TRUE(i.refused);
  EXPECT_TRUE(i.registers.empty());
}

}  // namespace
}  // namespace labansim::actors
