// §5.2.2 a contact displacement carried by the delegate's whole augmented-scope chain, as its
// direction sign's MOVE and bends are (docs/contacts.md, "Moving the point"): a palm touching a
// rail beyond the arm's reach bends the thorax that the sign includes; a rail the arm reaches
// leaves the torso exactly where the sign alone puts it.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using messages::PoseRecord;
using body::JointName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;
using contact_test::joint;
using contact_test::Outcome;
using contact_test::place_point;
using contact_test::run;

using contact_test::pose_at;

// A rail along Y at x, z m high; the right arm to forward middle from the shoulder (straight,
// or bent 1/3), the upper body included (the thorax bends toward the travel: the augmented scope
// reaches the lower rim of the rib cage); with `contact`, the palm touches the rail at 1.
constexpr double kRailRadius = 0.02;
std::string rail_score(double x, double z, bool bent, bool contact) {
  const std::string rail = "(" + std::to_string(x) + ", -1.2, " + std::to_string(z) + ") to (" +
                           std::to_string(x) + ", 1.2, " + std::to_string(z) + ")";
  const std::string direction =
      bent ? "modified place middle forward (bend 1/3 surface from right shoulder to right wrist "
             "displacement 1/2 point 1/2)"
           : "place middle forward";
  std::string s = "object \"rail\" bar from " + rail + " radius 0.02\nfigure dancer {\n" +
                  "  stream right wrist {\n    direction 1 " + direction +
                  " proximal right shoulder position\n" +
                  "      inclusion delay 0 (center shoulder) lesser\n    null 1\n  }\n";
  if (contact) {
    s += R"(  contacts {
    contact at 1 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/4 touch
      object "rail" passive
    }
  }
)";
  }
  return s + "}\n";
}

double to_rail(const Vec3& p, double x, double z) {
  return std::hypot(p.x - x, p.z - z) - kRailRadius;
}

// The angle (degrees) between the thorax's axis (lower rim of the rib cage to centre shoulder)
// in two poses.
double thorax_turn(const PoseRecord& a, const PoseRecord& b) {
  auto axis = [](const PoseRecord& p) {
    return glm::normalize(joint(p, JointName::center_shoulder) -
                          joint(p, JointName::lower_rim_of_rib_cage));
  };
  return body::angle_between(axis(a), axis(b)) / body::kDegree;
}

// The longest reach of the three segments from the right clavicle to the palm's point: the
// collarbone, upper arm and forearm in line and the wrist-to-palm chord with them (an upper
// bound, by the triangle inequality, of where MOVE from the clavicle can put the point).
double three_segment_reach(const PoseRecord& p, const messages::VirtualContact& palm) {
  const Vec3 c = joint(p, JointName::right_clavicle), s = joint(p, JointName::right_shoulder),
             e = joint(p, JointName::right_elbow), w = joint(p, JointName::right_wrist);
  return glm::length(s - c) + glm::length(e - s) + glm::length(w - e) +
         glm::length(place_point(p, palm) - w);
}

TEST(ContactChain, APalmBeyondTheArmsReachBendsTheIncludedThorax) {
  const double x = 0.9, z = 1.1;
  const Outcome free = run(rail_score(x, z, false, false));
  const Outcome touch = run(rail_score(x, z, false, true));
  ASSERT_EQ(touch.blocks.size(), 1u);
  const auto& palm = touch.blocks[0].block.place_1;
  const auto& f = touch.result.figures.front();
  ASSERT_FALSE(f.contacts.empty());
  const PoseRecord& p = pose_at(f, Rational(1));
  const PoseRecord& q = pose_at(free.result.figures.front(), Rational(1));
  // The rail from where the sign alone leaves the right clavicle lies beyond the three
  // segments' reach: MOVE from the clavicle (the former contact step) could not make it.
  const Vec3 clavicle = joint(q, JointName::right_clavicle);
  const double needed = to_rail(clavicle, x, z);
  const double reach = three_segment_reach(q, palm);
  const double gap = to_rail(place_point(p, palm), x, z);
  const double turn = thorax_turn(p, q);
  std::cout << "rail at " << x << ": needed " << needed * 1000 << " mm, three segments reach "
            << reach * 1000 << " mm; palm " << gap * 1000 << " mm off the rail; thorax turned "
            << turn << " deg beyond the sign's own bend; judged " << f.contacts[0].distance * 1000
            << " mm\n";
  EXPECT_GT(needed, reach + 0.02);
  EXPECT_EQ(f.contacts[0].status, Status::made);
  EXPECT_LT(std::abs(gap), 1e-3);
  EXPECT_LT(f.contacts[0].distance, 1e-3);
  EXPECT_GT(turn, 5.0);
  // Every bone keeps its length (rigid turns only).
  for (int s = 0; s < body::kBodySegmentCount; ++s) {
    const auto ends = body::anatomical_ends(body::segment_at(s));
    const double l0 = glm::length(joint(q, ends.distal) - joint(q, ends.proximal));
    const double l1 = glm::length(joint(p, ends.distal) - joint(p, ends.proximal));
    EXPECT_NEAR(l1, l0, 1e-9 * std::max(l0, 1e-3)) << s;
  }
}

TEST(ContactChain, AContactTheArmReachesLeavesTheTorsoAsTheSignPutsIt) {
  const double x = 0.35, z = 1.25;
  const Outcome free = run(rail_score(x, z, true, false));
  const Outcome touch = run(rail_score(x, z, true, true));
  ASSERT_EQ(touch.blocks.size(), 1u);
  const auto& palm = touch.blocks[0].block.place_1;
  const auto& f = touch.result.figures.front();
  ASSERT_FALSE(f.contacts.empty());
  EXPECT_EQ(f.contacts[0].status, Status::made);
  EXPECT_LT(std::abs(to_rail(place_point(pose_at(f, Rational(1)), palm), x, z)), 1e-3);
  // In every frame the torso, the collarbone and the left arm are exactly where the sign alone
  // puts them: the displacement is carried by the arm alone.
  const auto& g = free.result.figures.front();
  ASSERT_EQ(f.poses.size(), g.poses.size());
  double worst = 0, arm = 0;
  for (std::size_t k = 0; k < f.poses.size(); ++k) {
    for (JointName j : {JointName::lower_rim_of_rib_cage, JointName::center_shoulder,
                        JointName::neck, JointName::head, JointName::right_clavicle,
                        JointName::right_shoulder, JointName::left_shoulder, JointName::left_wrist})
      worst = std::max(worst, glm::length(joint(f.poses[k], j) - joint(g.poses[k], j)));
    arm = std::max(arm, glm::length(joint(f.poses[k], JointName::right_wrist) -
                                    joint(g.poses[k], JointName::right_wrist)));
  }
  std::cout << "rail at " << x << ": torso moved " << worst * 1000 << " mm, the wrist up to "
            << arm * 1000 << " mm by the contact\n";
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(arm, 0.02);  // the contact did move the arm
}

}  // namespace
}  // namespace labansim::monitor
