// §5.2.1 / §4.1.3 a touch or support whose facing the limits cut short (docs/contacts.md,
// "Facing beyond the limits"): the turn of the hand and the MOVE of the point are tried together,
// and the palm ends nearer its goal with the point still on the bar. The best the limits admit
// with the arm where the run leaves its shoulder and wrist is found here on its own, by
// sampling the swivel of the arm about the line from the shoulder to the wrist, the forearm's
// twist and the hand's relation to the forearm, the palm's point on the bar's surface.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using messages::PoseRecord;
using network::FigureResult;
using body::JointName;
using body::Mat3;
using body::SegmentName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;

using contact_test::cross;
using contact_test::joint;
using contact_test::Outcome;
using contact_test::place_direction;
using contact_test::place_point;
using contact_test::pose_at;
using contact_test::read;
using contact_test::run;

double degrees(double radians) { return radians / body::kDegree; }

// A bar along Y through (x, z) of radius r.
struct Bar {
  double x, z, r;
  double surface_distance(const Vec3& p) const { return std::hypot(p.x - x, p.z - z) - r; }
  Vec3 normal(const Vec3& p) const { return glm::normalize(Vec3(p.x - x, 0.0, p.z - z)); }
};

bool within(const body::Segment& s, const Mat3& reference, const Mat3& frame) {
  const Mat3 rel = glm::transpose(reference) * frame;
  const double tw = body::twist_from_base(s.twist_base, rel, s.twist_reference);
  if (!s.stop(rel[2], 1e-6)) return false;
  return s.stop.kind == body::StopKind::free ||
         (tw <= s.twist.positive_limit + 1e-6 && tw >= s.twist.negative_limit - 1e-6);
}

// The palm's angle from opposing the bar's normal in a pose.
double off_bar(const PoseRecord& p, const messages::VirtualContact& place, const Bar& bar) {
  return degrees(
      body::angle_between(place_direction(p, place), -bar.normal(place_point(p, place))));
}

// The smallest angle (degrees) between the palm and the opposite of the bar's normal that the
// limits admit with the shoulder and the wrist where the pose has them and the palm's point
// within 2 mm of the bar's surface: the arm swivelled about the shoulder-wrist line every 5
// degrees (the upper arm within its limits), the forearm's twist every 5 degrees, 3000
// directions of the hand and its twist every 3 degrees, all filtered by the limits.
double best_admitted(const body::BodyDataBase& standard, const PoseRecord& p,
                     const messages::VirtualContact& place, const Bar& bar, bool right) {
  const SegmentName upper_s = right ? SegmentName::right_upper_arm : SegmentName::left_upper_arm;
  const SegmentName fore_s = right ? SegmentName::right_forearm : SegmentName::left_forearm;
  const SegmentName hand_s = right ? SegmentName::right_hand : SegmentName::left_hand;
  const body::Segment& upper = standard.segment(upper_s);
  const body::Segment& fore = standard.segment(fore_s);
  const body::Segment& hand = standard.segment(hand_s);
  const Vec3 shoulder = joint(p, right ? JointName::right_shoulder : JointName::left_shoulder);
  const Vec3 elbow = joint(p, right ? JointName::right_elbow : JointName::left_elbow);
  const Vec3 wrist = joint(p, right ? JointName::right_wrist : JointName::left_wrist);
  const Vec3 local_point = place.point, local_dir = glm::normalize(*place.direction);
  // The hand's relations admitted, as the point and the palm's direction in the forearm's cross.
  std::vector<std::pair<Vec3, Vec3>> hands;
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (2.0 * i + 1) / n, r = std::sqrt(1 - z * z);
    const double a = i * body::kPi * (3 - std::sqrt(5.0));
    const Vec3 v(r * std::cos(a), r * std::sin(a), z);
    if (!hand.stop(v, 1e-9)) continue;
    for (int k = -180; k < 180; k += 3) {
      const double t = k * body::kDegree;
      if (t > hand.twist.positive_limit || t < hand.twist.negative_limit) continue;
      const Mat3 m = body::frame_from_twisted(hand, Mat3(1.0), v, body::twisted_base(hand, t));
      hands.emplace_back(m * local_point, m * local_dir);
    }
  }
  double best = 180.0;
  const Mat3 ref_upper = cross(p, upper.reference);
  for (int s = -180; s < 180; s += 5) {
    const Mat3 rs = body::rotation_about(glm::normalize(wrist - shoulder), s * body::kDegree);
    const Mat3 fu = rs * cross(p, upper_s);
    if (!within(upper, ref_upper, fu)) continue;
    const Vec3 forearm_axis = glm::normalize(rs * (wrist - elbow));
    for (int b = -180; b < 180; b += 5) {
      const Mat3 ff = body::rotation_about(forearm_axis, b * body::kDegree) * rs * cross(p, fore_s);
      if (!within(fore, fu, ff)) continue;
      for (const auto& [q, d] : hands) {
        const Vec3 point = wrist + ff * q;
        if (std::abs(bar.surface_distance(point)) > 2e-3) continue;
        best = std::min(best, degrees(body::angle_between(ff * d, -bar.normal(point))));
      }
    }
  }
  return best;
}

// The bones of the arm keep their lengths in every frame.
void check_bones(const FigureResult& f) {
  for (const auto& pose : f.poses) {
    for (const SegmentName s :
         {SegmentName::right_upper_arm, SegmentName::right_forearm, SegmentName::right_hand,
          SegmentName::left_upper_arm, SegmentName::left_forearm, SegmentName::left_hand}) {
      const auto ends = body::anatomical_ends(s);
      const double length = glm::length(joint(pose, ends.distal) - joint(pose, ends.proximal));
      const double expected = f.standard.segment(s).distance;
      ASSERT_NEAR(length, expected, 1e-9 * expected) << body::name(s);
    }
  }
}

TEST(ContactFacingTouch, APalmOnALowRailEndsNearTheBestTheLimitsAdmitWithItsPointOnTheRail) {
  const Outcome r = run(read(LABANSIM_SOURCE_DIR "/examples/contact_facing_limit.score"));
  ASSERT_EQ(r.blocks.size(), 1u);
  const auto& f = r.result.figures.front();
  const auto& b = r.blocks[0].block;
  ASSERT_EQ(b.kind, messages::BlockKind::touch);
  const Bar rail{0.35, 1.0, 0.02};
  const PoseRecord& p = pose_at(f, Rational(1));
  const double off = off_bar(p, b.place_1, rail);
  const double gap = rail.surface_distance(place_point(p, b.place_1));
  const double best = best_admitted(f.standard, p, b.place_1, rail, true);
  std::cout << "palm on the low rail at 1: " << off << " deg from facing it (24.4 deg before the "
            << "search; the best the limits admit, sampled: " << best << " deg), the point "
            << gap * 1e3 << " mm from the rail's surface\n";
  EXPECT_LT(off, 24.4 - 10.0);
  EXPECT_LE(off, best + 1.0);
  EXPECT_LT(std::abs(gap), 1e-3);
  bool made = false;
  for (const auto& c : f.contacts) {
    EXPECT_NE(c.status, Status::failed) << c.time;
    if (c.status == Status::made && c.time == Rational(1)) made = true;
    // Short of facing: said at 1 with the angle the pose shows.
    if (c.status == Status::facing_short) {
      EXPECT_NEAR(degrees(c.angle), off, 0.01);
    }
  }
  EXPECT_TRUE(made);
  const auto& hand = f.standard.segment(SegmentName::right_hand);
  EXPECT_TRUE(
      within(hand, cross(p, SegmentName::right_forearm), cross(p, SegmentName::right_hand)));
  check_bones(f);
}

TEST(ContactFacingTouch, PalmsSupportedOnTheBarreFaceItBetterWithTheirPointsOnIt) {
  const Outcome r = run(read(LABANSIM_SOURCE_DIR "/examples/contact_weights.score"));
  ASSERT_EQ(r.blocks.size(), 2u);
  const auto& f = r.result.figures.front();
  const Bar barre{0.4, 1.2, 0.02};
  const PoseRecord& p = pose_at(f, Rational(1));
  // Before the facing and the point were searched together: 13.04 and 11.46 deg at 1.
  const double before[] = {13.04, 11.46};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& b = r.blocks[i].block;
    ASSERT_EQ(b.kind, messages::BlockKind::support);
    const bool right = std::get<messages::VirtualContact::BodySource>(b.place_1.source).which ==
                       SegmentName::right_hand;
    const double off = off_bar(p, b.place_1, barre);
    const double gap = barre.surface_distance(place_point(p, b.place_1));
    const double best = best_admitted(f.standard, p, b.place_1, barre, right);
    std::cout << r.blocks[i].name_1 << ": palm " << off << " deg from facing the barre at 1 ("
              << before[i] << " before; the best the limits admit, sampled: " << best
              << " deg), the point " << gap * 1e3 << " mm from its surface\n";
    EXPECT_LT(off, before[i] - 1.0);
    EXPECT_LE(off, best + 1.0);
    EXPECT_LT(std::abs(gap), 1e-3);
  }
  for (const auto& c : f.contacts) {
    EXPECT_NE(c.status, Status::failed) << c.time;
    EXPECT_NE(c.status, Status::broken) << c.time;
  }
  check_bones(f);
}

}  // namespace
}  // namespace labansim::monitor
