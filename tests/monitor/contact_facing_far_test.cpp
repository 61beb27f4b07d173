// §5.2.1 / §4.1.3 a facing beyond the limits (docs/contacts.md, "Facing beyond the limits"):
// the right palm relates to a box at its right front that the hand's limits do not let it face;
// the facing ends at the orientation the limits admit nearest the line to the box, never
// further from it than without the sign. The best the limits admit is found here on its own,
// by sampling the upper arm's and forearm's twists and the hand's directions and twists.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using messages::PoseRecord;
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

// The box of a score: centre `c`, size (0.4, 0.4, 0.5); its point nearest `p`.
Vec3 nearest_on_box(const Vec3& p, const Vec3& c = Vec3(0.7, -0.9, 0.25)) {
  const Vec3 half(0.2, 0.2, 0.25);
  return glm::clamp(p, c - half, c + half);
}

bool within(const body::Segment& s, const Mat3& reference, const Mat3& frame) {
  const Mat3 rel = glm::transpose(reference) * frame;
  const double tw = body::twist_from_base(s.twist_base, rel, s.twist_reference);
  if (!s.stop(rel[2], 1e-6)) return false;
  return s.stop.kind == body::StopKind::free ||
         (tw <= s.twist.positive_limit + 1e-6 && tw >= s.twist.negative_limit - 1e-6);
}

// The smallest angle (radians) between the palm's direction `local` and `goal` that the upper
// arm's and forearm's twists about their own axes and the hand's relation to the forearm admit,
// the arm's joints where the pose has them: a plain grid (5 degrees of twist, 2 degrees of the
// hand's twist, 4000 directions over the sphere) filtered by the limits.
double best_admitted(const body::BodyDataBase& standard, const PoseRecord& p, const Vec3& local,
                     const Vec3& goal) {
  const body::Segment& upper = standard.segment(SegmentName::right_upper_arm);
  const body::Segment& fore = standard.segment(SegmentName::right_forearm);
  const body::Segment& hand = standard.segment(SegmentName::right_hand);
  const Mat3 ref_upper = cross(p, upper.reference);
  const Vec3 shoulder = joint(p, JointName::right_shoulder);
  const Vec3 elbow = joint(p, JointName::right_elbow);
  const Vec3 wrist = joint(p, JointName::right_wrist);
  std::vector<double> taus;
  for (int k = -180; k < 180; k += 2) {
    const double t = k * body::kDegree;
    if (t <= hand.twist.positive_limit && t >= hand.twist.negative_limit) taus.push_back(t);
  }
  std::vector<Vec3> directions;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (2.0 * i + 1) / n, r = std::sqrt(1 - z * z);
    const double a = i * body::kPi * (3 - std::sqrt(5.0));
    const Vec3 v(r * std::cos(a), r * std::sin(a), z);
    if (hand.stop(v, 1e-9)) directions.push_back(v);
  }
  double best = body::kPi;
  for (int a = -180; a < 180; a += 5) {
    const Mat3 ru = body::rotation_about(glm::normalize(elbow - shoulder), a * body::kDegree);
    const Mat3 fu = ru * cross(p, SegmentName::right_upper_arm);
    if (!within(upper, ref_upper, fu)) continue;
    for (int b = -180; b < 180; b += 5) {
      const Mat3 rf = body::rotation_about(glm::normalize(ru * (wrist - elbow)), b * body::kDegree);
      const Mat3 ff = rf * ru * cross(p, SegmentName::right_forearm);
      if (!within(fore, fu, ff)) continue;
      for (const Vec3& v : directions) {
        for (const double t : taus) {
          const Mat3 fh = body::frame_from_twisted(hand, ff, v, body::twisted_base(hand, t));
          best = std::min(best, body::angle_between(fh * local, goal));
        }
      }
    }
  }
  return best;
}

// The palm relating to the box centred at `centre`: its angle from the line to the box at 1,
// without the sign, and the best the limits admit (sampled); the checks every placement shares.
void check_facing(const std::string& text, const Vec3& centre, double* angle, double* best_out) {
  const Outcome r = run(text);
  const Outcome free = run(text.substr(0, text.find("  contacts {")) + "}\n");
  ASSERT_EQ(r.blocks.size(), 1u);
  const auto& f = r.result.figures.front();
  const auto& b = r.blocks[0].block;
  ASSERT_EQ(b.kind, messages::BlockKind::relate);
  const PoseRecord& p = pose_at(f, Rational(1));
  const PoseRecord& q = pose_at(free.result.figures.front(), Rational(1));
  const Vec3 point = place_point(p, b.place_1);
  const Vec3 toward = glm::normalize(nearest_on_box(point, centre) - point);
  const double off = degrees(body::angle_between(place_direction(p, b.place_1), toward));
  const Vec3 point_q = place_point(q, b.place_1);
  const double unfaced = degrees(body::angle_between(place_direction(q, b.place_1),
                                                     nearest_on_box(point_q, centre) - point_q));
  const double best = degrees(best_admitted(f.standard, p, *b.place_1.direction, toward));
  std::cout << "box at " << centre.x << ", " << centre.y
            << ": palm off the line to the box: " << off << " deg (without the relate " << unfaced
            << " deg; the best the limits admit, sampled: " << best << " deg)\n";
  EXPECT_LE(off, unfaced);
  EXPECT_LE(off, best + 1.0);
  EXPECT_GT(unfaced, 20.0);  // the test means something: the palm had to turn
  // The pose is within the limits and the bones keep their lengths.
  const auto& hand = f.standard.segment(SegmentName::right_hand);
  EXPECT_TRUE(
      within(hand, cross(p, SegmentName::right_forearm), cross(p, SegmentName::right_hand)));
  for (const auto& pose : f.poses) {
    for (const SegmentName s :
         {SegmentName::right_upper_arm, SegmentName::right_forearm, SegmentName::right_hand}) {
      const auto ends = body::anatomical_ends(s);
      const double length = glm::length(joint(pose, ends.distal) - joint(pose, ends.proximal));
      const double expected = f.standard.segment(s).distance;
      EXPECT_NEAR(length, expected, 1e-9 * expected) << body::name(s);
    }
  }
  // Short of the line: said in the report at 1, with the angle the pose shows.
  bool said = false;
  for (const auto& c : f.contacts) {
    if (c.status != Status::facing_short || c.time != Rational(1)) continue;
    said = true;
    EXPECT_NEAR(degrees(c.angle), off, 0.01);
  }
  EXPECT_EQ(said, off > 2.0);
  *angle = off, *best_out = best;
}

TEST(ContactFacingFar, APalmBeyondItsLimitsEndsNearestTheLineTheLimitsAdmit) {
  double off = 0, best = 0;
  check_facing(read(LABANSIM_SOURCE_DIR "/examples/contact_facing_far.score"),
               Vec3(0.7, -0.9, 0.25), &off, &best);
}

TEST(ContactFacingFar, APalmTurnedFurtherRoundEndsNearTheBestTheLimitsAdmit) {
  // The box behind the figure at its right: the palm turns much further (58 deg without the
  // sign) than for the box at the right front.
  std::string text = read(LABANSIM_SOURCE_DIR "/examples/contact_facing_far.score");
  const std::string at = "centre (0.7, -0.9, 0.25)";
  text.replace(text.find(at), at.size(), "centre (-0.9, -0.9, 0.25)");
  double off = 0, best = 0;
  check_facing(text, Vec3(-0.9, -0.9, 0.25), &off, &best);
}

}  // namespace
}  // namespace labansim::monitor
