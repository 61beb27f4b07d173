// §5.2.1 facing instructions that align the contact directions, the hand clap's symmetry
// (§5.2.2, both contacts moved from the same state), sliding and fixed points (§5.2 virtual
// contact location), the weight register of support blocks, and the tie rule for several
// direction signs of one processor around a contact time.
#include <gtest/gtest.h>

#include <cmath>

#include "actors/contact_achievement.hpp"
#include "body/surface_geometry.hpp"
#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using messages::PoseRecord;
using body::JointName;
using body::SegmentName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;

using contact_test::Outcome;
using contact_test::read;
using contact_test::run;

using contact_test::pose_at;

using contact_test::joint;
using contact_test::place_direction;
using contact_test::place_point;

double degrees(double radians) { return radians / body::kDegree; }

TEST(ContactFacing, HandClapPalmsFaceEachOtherAndMeetInTheSagittalPlane) {
  const Outcome r = run(read(LABANSIM_SOURCE_DIR "/examples/hand_clap.score"));
  const auto& f = r.result.figures.front();
  ASSERT_EQ(r.blocks.size(), 1u);
  ASSERT_EQ(f.contacts.size(), 1u);
  EXPECT_EQ(f.contacts[0].status, Status::made);
  const auto& b = r.blocks[0].block;
  const PoseRecord& p = pose_at(f, Rational(2));
  const Vec3 n1 = place_direction(p, b.place_1), n2 = place_direction(p, b.place_2);
  const double angle = degrees(body::angle_between(n1, -n2));
  // Before: the palms at forward middle, not yet facing (their normals apart from opposed).
  const PoseRecord& p1 = pose_at(f, Rational(1));
  const double before =
      degrees(body::angle_between(place_direction(p1, b.place_1), -place_direction(p1, b.place_2)));
  const Vec3 q1 = place_point(p, b.place_1), q2 = place_point(p, b.place_2);
  const Vec3 rw = joint(p, JointName::right_wrist), lw = joint(p, JointName::left_wrist);
  std::cout << "angle at 2: " << angle << " deg, at 1: " << before << " deg; palms "
            << glm::length(q1 - q2) * 1000 << " mm apart; y_r + y_l " << (rw.y + lw.y) * 1000
            << " mm; palm y " << q1.y * 1000 << " " << q2.y * 1000 << "\n";
  EXPECT_LT(angle, 5.0);
  EXPECT_LT(glm::length(q1 - q2), 1e-3);
  EXPECT_NEAR(rw.y + lw.y, 0.0, 0.003);
  EXPECT_NEAR(q1.y + q2.y, 0.0, 0.003);
  EXPECT_NEAR(rw.x, lw.x, 0.003);
  EXPECT_NEAR(rw.z, lw.z, 0.003);
}

// A rail along Y in front of the right shoulder, inside the arm's reach all along the movement.
std::string rail_score(const std::string& modifiers, bool contact, const std::string& later = "") {
  std::string s = R"(
object "rail" bar from (0.5, -1.2, 1.25) to (0.5, 1.2, 1.25) radius 0.02
figure dancer {
  stream right wrist {
    direction 1 place middle forward proximal right shoulder position
    direction 2 right middle forward proximal right shoulder position
  }
)";
  if (contact) {
    s += R"(  contacts {
    contact at 1 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/4 touch )" +
         modifiers + R"(
      object "rail" passive
    }
)" + later +
         R"(  }
)";
  }
  return s + "}\n";
}

// The distance from a point to the rail's surface, and the rail's outward normal there.
double to_rail(const Vec3& p) { return std::hypot(p.x - 0.5, p.z - 1.25) - 0.02; }
Vec3 rail_normal(const Vec3& p) { return glm::normalize(Vec3(p.x - 0.5, 0.0, p.z - 1.25)); }

TEST(ContactFacing, PalmOnARailFacesIt) {
  const Outcome r = run(rail_score("", true));
  const auto& f = r.result.figures.front();
  ASSERT_FALSE(f.contacts.empty());
  EXPECT_EQ(f.contacts[0].status, Status::made);
  const auto& place = r.blocks[0].block.place_1;
  const PoseRecord& p = pose_at(f, Rational(1));
  const Vec3 q = place_point(p, place), n = place_direction(p, place);
  std::cout << "rail: palm " << to_rail(q) * 1000 << " mm off, facing "
            << degrees(body::angle_between(n, -rail_normal(q))) << " deg, palm normal z " << n.z
            << "\n";
  EXPECT_LT(std::abs(to_rail(q)), 1e-3);
  EXPECT_LT(degrees(body::angle_between(n, -rail_normal(q))), 5.0);
  EXPECT_LT(n.z, -0.6);  // the palm faces down onto the rail (its top front)
}

TEST(ContactFacing, SlidingPalmFollowsTheRailAndAFixedOneStaysPut) {
  // Maintained from 1 until 12/5, where a sign without "maintain" ends it (the palm is still
  // within reach of the rail then).
  const std::string later = R"(    contact at 12/5 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/4 touch
      object "rail" passive
    }
)";
  const Outcome free = run(rail_score("", false));
  const Outcome slide = run(rail_score("maintain slide", true, later));
  const Outcome fixed = run(rail_score("maintain", true, later));
  const auto& place = slide.blocks[0].block.place_1;
  auto palm = [&](const Outcome& o, const Rational& t) {
    return place_point(pose_at(o.result.figures.front(), t), place);
  };
  const Rational end(12, 5);
  double worst_slide = 0, worst_fixed = 0, drift_fixed = 0;
  const Vec3 held = palm(fixed, Rational(1));
  int cycles = 0;
  // The sliding palm's point after 1 is the hand's surface point nearest the rail
  // (docs/contacts.md, "Sliding active places").
  const auto which = std::get<messages::VirtualContact::BodySource>(place.source).which;
  const auto& spheres = slide.result.figures.front().standard.segment(which).surface;
  auto rail_point = [](const Vec3& p) {
    const Vec3 axis(0.5, p.y, 1.25);
    return axis + 0.02 * glm::normalize(p - axis);
  };
  auto slid = [&](const PoseRecord& p) {
    if (p.time <= Rational(1)) return place_point(p, place);
    return body::slide_on_spheres(spheres, contact_test::origin(p, which),
                                  contact_test::cross(p, which), place_point(p, place), rail_point);
  };
  for (const auto& p : slide.result.figures.front().poses) {
    if (p.time < Rational(1) || p.time > end) continue;
    ++cycles;
    worst_slide = std::max(worst_slide, std::abs(to_rail(slid(p))));
  }
  for (const auto& p : fixed.result.figures.front().poses) {
    if (p.time < Rational(1) || p.time > end) continue;
    worst_fixed = std::max(worst_fixed, std::abs(to_rail(place_point(p, place))));
    drift_fixed = std::max(drift_fixed, glm::length(place_point(p, place) - held));
  }
  // Along the rail (Y) the sliding palm goes as far as the free arm's palm goes in the same time.
  const double moved =
      slid(pose_at(slide.result.figures.front(), end)).y - palm(slide, Rational(1)).y;
  const double expected = palm(free, end).y - palm(free, Rational(1)).y;
  std::cout << "slide: " << cycles << " frames, worst " << worst_slide * 1000 << " mm, moved "
            << moved * 1000 << " mm along the rail, free " << expected * 1000
            << " mm; fixed: worst " << worst_fixed * 1000 << " mm, drift " << drift_fixed * 1000
            << " mm\n";
  EXPECT_EQ(cycles, 36);  // every frame from 1 to 12/5
  EXPECT_LT(worst_slide, 1.1e-3);
  EXPECT_LT(worst_fixed, 1.1e-3);
  EXPECT_LT(drift_fixed, 1.1e-3);
  EXPECT_LT(moved, -0.15);
  EXPECT_NEAR(moved, expected, 0.1 * std::abs(expected));
  for (const auto* o : {&slide, &fixed}) {
    for (const auto& c : o->result.figures.front().contacts) {
      if (c.block != o->blocks[0].block.id) continue;  // the sign at 12/5 is left to drift
      EXPECT_NE(c.status, Status::broken) << c.time;
      EXPECT_NE(c.status, Status::failed) << c.time;
    }
  }
}

// §5.2.3 a facing cut short during a maintenance: the palm made on the rail at 1 (faced within
// tolerance), held on its spot to the end of the score (3) while the arm is told to swing out
// to the right side (right middle place; right middle forward the facing and the MOVE found
// together now follow within the tolerance): the hand's twist limit leaves the palm turned
// from the rail's normal before 3, and the report says so at the first cycle cut short, once,
// with the angle the pose shows.
TEST(ContactFacingShort, AFacingCutShortDuringMaintenanceIsReported) {
  std::string text = rail_score("maintain", true);
  const std::string swing = "direction 2 right middle forward";
  ASSERT_NE(text.find(swing), std::string::npos);
  text.replace(text.find(swing), swing.size(), "direction 2 right middle place");
  const Outcome r = run(text);
  ASSERT_EQ(r.blocks.size(), 1u);
  const auto& f = r.result.figures.front();
  const auto& place = r.blocks[0].block.place_1;
  std::vector<const ContactRecord*> shorts;
  for (const auto& c : f.contacts) {
    if (c.status == Status::facing_short) shorts.push_back(&c);
    EXPECT_NE(c.status, Status::failed) << c.time;
  }
  ASSERT_EQ(shorts.size(), 1u);  // once for the run of cycles cut short
  const ContactRecord& c = *shorts[0];
  EXPECT_GT(c.time, Rational(1));
  EXPECT_LE(c.time, Rational(3));
  // The rail's normal at the fixed point where the contact was made (its spot at 1).
  const Vec3 held = rail_normal(place_point(pose_at(f, Rational(1)), place));
  auto angle_at = [&](const Rational& t) {
    return body::angle_between(place_direction(pose_at(f, t), place), -held);
  };
  const double shown = angle_at(c.time);
  std::cout << "maintenance: facing short at " << c.time << ", " << degrees(c.angle)
            << " deg left (pose: " << degrees(shown)
            << " deg; the frame before: " << degrees(angle_at(c.time - Rational(1, 25)))
            << " deg), limit " << (c.limit ? std::string(body::name(c.limit->joint)) : "none")
            << "\n";
  EXPECT_GT(c.angle, actors::kFacingTolerance);
  EXPECT_NEAR(c.angle, shown, 0.01 * body::kDegree);
  // The first cycle cut short: the frame before was within the tolerance.
  EXPECT_LE(angle_at(c.time - Rational(1, 25)), actors::kFacingTolerance);
  ASSERT_TRUE(c.limit);
  EXPECT_EQ(c.limit->joint, JointName::right_end_of_hand);
  EXPECT_EQ(c.place_1, "dancer right_hand");
  EXPECT_EQ(c.place_2, "rail");
  // Faced within tolerance at the contact time: nothing reported then.
  EXPECT_LE(angle_at(Rational(1)), actors::kFacingTolerance);
}

// The palm supports the figure on the rail from 1, maintained to the end of the score: the
// support block shares the body's weight with the feet (the progression processor's) every
// frame from 1; before, and at 3 when it is released, the feet bear it all.
TEST(ContactWeight, ASupportBlockBearsTheBodysWeight) {
  const Outcome r = run(rail_score("", true).replace(rail_score("", true).find("point 1/4 touch"),
                                                     15, "point 1/4 support maintain"));
  const auto& f = r.result.figures.front();
  ASSERT_EQ(r.blocks.size(), 1u);
  EXPECT_EQ(r.blocks[0].block.kind, messages::BlockKind::support);
  ASSERT_FALSE(f.contacts.empty());
  EXPECT_EQ(f.contacts[0].status, Status::made);
  const double total = f.standard.total_mass() * kGravity;
  const std::vector<std::string> feet{"dancer left_foot - the floor",
                                      "dancer right_foot - the floor"};
  int frames = 0;
  for (const auto& p : f.poses) {
    double sum = 0;
    std::vector<std::string> names;
    for (const auto& [n, w] : p.weights) {
      names.push_back(n);
      sum += w;
      EXPECT_GT(w, 0.0) << n << " " << p.time;
    }
    EXPECT_NEAR(sum, total, 1e-9 * total) << p.time;
    if (p.time < Rational(1) || p.time == Rational(3)) {
      EXPECT_EQ(names, feet) << p.time;  // before, and released at the end (until = 3)
      continue;
    }
    ASSERT_EQ(names.size(), 3u) << p.time;
    EXPECT_EQ(names[2], "dancer right_hand - rail");
    ++frames;
  }
  EXPECT_EQ(frames, 50);  // every frame from 1 to 74/25
}

TEST(ContactWeight, SharesByTheLeverRule) {
  const Vec3 a(0, 0.1, 0), b(0, -0.1, 0);
  // Two supports: the projection of the centre of gravity along the line between them.
  auto two = weight_shares({a, b}, Vec3(0.3, 0.05, 1.0));
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[0], 0.75, 1e-12);
  EXPECT_NEAR(two[1], 0.25, 1e-12);
  two = weight_shares({a, b}, Vec3(0, -0.3, 1.0));  // beyond b: b bears everything
  EXPECT_NEAR(two[1], 1.0, 1e-12);
  EXPECT_NEAR(weight_shares({a}, Vec3(5, 5, 5))[0], 1.0, 1e-12);
  // Three: inversely as the horizontal distances (1 : 1/2 : 1/2 here), summing to 1.
  const auto three =
      weight_shares({Vec3(0.1, 0, 0), Vec3(-0.2, 0, 0), Vec3(0, 0.2, 0)}, Vec3(0, 0, 0.9));
  EXPECT_NEAR(three[0], 0.5, 1e-12);
  EXPECT_NEAR(three[1], 0.25, 1e-12);
  EXPECT_NEAR(three[2], 0.25, 1e-12);
}

// Two direction signs of the right wrist start together (a concurrency) before the contact:
// §5.2.1's tie rule gives the block to the one whose augmented scope joint (the shoulder) lies
// furthest from the hand, not to the last written (the elbow's, which the rule "latest
// starting" alone would pick).
TEST(ContactDelegate, TieRuleAmongOneProcessorsSigns) {
  const Outcome r = run(R"(
object "rail" bar from (0.5, -1.2, 1.25) to (0.5, 1.2, 1.25) radius 0.02
figure dancer {
  stream right wrist {
    concurrency {
      substream { direction 1 place middle forward proximal right shoulder position }
      substream { direction 1 place middle forward proximal right elbow position }
    }
  }
  contacts {
    contact at 1 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/4 touch
      object "rail" passive
    }
  }
}
)");
  ASSERT_EQ(r.blocks.size(), 1u);
  ASSERT_TRUE(r.blocks[0].sign_1);
  EXPECT_EQ(r.blocks[0].sign_1->fixed_end, JointName::right_shoulder);
  EXPECT_EQ(r.blocks[0].sign_1->ordinal, 0u);
  const auto& f = r.result.figures.front();
  ASSERT_EQ(f.contacts.size(), 1u);
  EXPECT_EQ(f.contacts[0].status, Status::made);
  EXPECT_LT(f.contacts[0].distance, 1e-3);
}

}  // namespace
}  // namespace labansim::monitor
