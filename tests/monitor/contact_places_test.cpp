// §5.2 virtual contact `location` for body places: a palm sliding along the other forearm
// (examples/contact_slide.score) stays on the forearm's surface every cycle while its point
// moves along the segment, and without "slide" it stays on its spot; and §5.2.1 a facing the
// limits cut short is reported with its time, angle and limit.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "actors/contact_achievement.hpp"
#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using messages::PoseRecord;
using body::JointName;
using body::SegmentName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;
using namespace contact_test;

TEST(ContactSpheres, NearestPointOfASegmentsSurface) {
  // Two equal spheres 0.2 m apart along Z of a cross turned a quarter about X (a capsule).
  const body::Mat3 turn = body::rotation_about(Vec3(1, 0, 0), body::kPi / 2);
  const Vec3 o(1, 2, 3);
  std::vector<body::Sphere> capsule{{Vec3(0, 0, 0.1), 0.03, {}}, {Vec3(0, 0, 0.3), 0.03, {}}};
  const Vec3 c0 = o + turn * capsule[0].origin, c1 = o + turn * capsule[1].origin;
  EXPECT_NEAR(glm::length(c1 - c0), 0.2, 1e-12);
  // Beside the middle, 9 cm across (room X is across the turned Z): on the tube, 3 cm out.
  const Vec3 q = 0.5 * (c0 + c1) + Vec3(0.09, 0, 0);
  const auto mid = closest_point_on_spheres(capsule, o, turn, q);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(glm::length(mid->point - (0.5 * (c0 + c1) + Vec3(0.03, 0, 0))), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(mid->normal - Vec3(1, 0, 0)), 0.0, 1e-9);
  // Beyond an end: the end sphere's point.
  const auto end = closest_point_on_spheres(capsule, o, turn, c1 + 0.5 * (c1 - c0));
  ASSERT_TRUE(end);
  EXPECT_NEAR(glm::length(end->point - (c1 + 0.15 * (c1 - c0))), 0.0, 1e-9);
  // A tapering chain of three against a dense sampling of the interpolated spheres.
  std::vector<body::Sphere> taper{
      {Vec3(0, 0, 0.0), 0.05, {}}, {Vec3(0, 0.01, 0.1), 0.03, {}}, {Vec3(0, 0, 0.25), 0.02, {}}};
  for (const Vec3 p : {o + Vec3(0.07, -0.05, 0.02), o + Vec3(-0.04, -0.2, 0.06),
                       o + Vec3(0.01, 0.05, 0.0), o + Vec3(0.0, -0.12, 0.011)}) {
    double best = 1e9;
    Vec3 expected(0.0);
    for (std::size_t k = 0; k + 1 < taper.size(); ++k) {
      for (int i = 0; i <= 100000; ++i) {
        const double t = i / 100000.0;
        const Vec3 c = o + turn * (taper[k].origin + t * (taper[k + 1].origin - taper[k].origin));
        const double r = taper[k].radius + t * (taper[k + 1].radius - taper[k].radius);
        if (glm::length(p - c) - r < best) {
          best = glm::length(p - c) - r;
          expected = c + r * glm::normalize(p - c);
        }
      }
    }
    const auto hit = closest_point_on_spheres(taper, o, turn, p);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(glm::length(hit->point - expected), 0.0, 1e-5) << p.x << " " << p.y << " " << p.z;
  }
  EXPECT_FALSE(closest_point_on_spheres({}, o, turn, q));
}

// The palm of examples/contact_slide.score and where it touches the left forearm.
struct Touch {
  double gap = 0;    // the palm's point to the forearm's surface (metres)
  double along = 0;  // the forearm's nearest surface point along the bone from the elbow
  Vec3 local{0.0};   // the palm's point in the forearm's cross
};
Touch touch(const Outcome& o, const PoseRecord& p) {
  const CompiledBlock& b = o.blocks[0];
  const Vec3 palm = place_point(p, b.block.place_1);
  const Vec3 elbow = origin(p, SegmentName::left_forearm);
  const auto hit =
      closest_point_on_spheres(b.surface_2, elbow, cross(p, SegmentName::left_forearm), palm);
  EXPECT_TRUE(hit);
  if (!hit) return {};
  const Vec3 axis = glm::normalize(joint(p, JointName::left_wrist) - elbow);
  return {glm::length(palm - hit->point), glm::dot(hit->point - elbow, axis),
          glm::transpose(cross(p, SegmentName::left_forearm)) * (palm - elbow)};
}

TEST(ContactPlaces, APalmSlidesAlongTheOtherForearmAndAFixedOneStaysOnItsSpot) {
  const std::string text = read(LABANSIM_SOURCE_DIR "/examples/contact_slide.score");
  std::string fixed_text = text;
  fixed_text.replace(fixed_text.find("maintain slide"), 14, "maintain");
  const Outcome slide = run(text);
  const Outcome fixed = run(fixed_text);
  for (const Outcome* o : {&slide, &fixed}) {
    ASSERT_EQ(o->blocks.size(), 1u);
    ASSERT_FALSE(o->blocks[0].surface_2.empty());
    ASSERT_FALSE(o->result.figures.empty());
  }
  EXPECT_EQ(slide.blocks[0].block.place_2.location, messages::VirtualContact::Location::sliding);
  EXPECT_EQ(fixed.blocks[0].block.place_2.location, messages::VirtualContact::Location::fixed);
  EXPECT_EQ(slide.blocks[0].block.role, messages::ContactBlock::Role::passive);

  // Sliding: within the tolerance of the forearm's surface every cycle from 1 to 2, the point
  // of contact moving along the forearm toward the wrist.
  const auto& fs = slide.result.figures.front();
  double worst = 0, first = 0, last = 0;
  int frames = 0;
  for (const auto& p : fs.poses) {
    if (p.time < Rational(1)) continue;
    const Touch t = touch(slide, p);
    worst = std::max(worst, t.gap);
    if (frames == 0) first = t.along;
    last = t.along;
    ++frames;
  }
  // Fixed: the palm stays on the spot of the forearm where the contact was made.
  const auto& ff = fixed.result.figures.front();
  double drift = 0, worst_fixed = 0;
  Vec3 start(0.0);
  int fixed_frames = 0;
  for (const auto& p : ff.poses) {
    if (p.time < Rational(1)) continue;
    const Touch t = touch(fixed, p);
    if (fixed_frames++ == 0) start = t.local;
    drift = std::max(drift, glm::length(t.local - start));
    const Vec3 spot = place_point(p, fixed.blocks[0].block.place_2);
    worst_fixed =
        std::max(worst_fixed, glm::length(place_point(p, fixed.blocks[0].block.place_1) - spot));
  }
  const double length = fs.standard.segment(SegmentName::left_forearm).distance;
  std::cout << "slide: " << frames << " frames, worst " << worst * 1000 << " mm off the forearm, "
            << "moved " << (last - first) * 1000 << " mm along it (" << first * 1000 << " -> "
            << last * 1000 << " of " << length * 1000 << " mm); fixed: " << worst_fixed * 1000
            << " mm from its spot, drift in the forearm's cross " << drift * 1000 << " mm\n";
  EXPECT_EQ(frames, 26);  // every frame from 1 to 2
  EXPECT_LT(worst, 1.1e-3);
  EXPECT_GT(last - first, 0.05);  // toward the wrist by more than 5 cm
  EXPECT_EQ(fixed_frames, 26);
  EXPECT_LT(worst_fixed, 1.1e-3);
  EXPECT_LT(drift, 1.1e-3);
  for (const Outcome* o : {&slide, &fixed}) {
    const auto& records = o->result.figures.front().contacts;
    ASSERT_FALSE(records.empty());
    EXPECT_EQ(records[0].status, Status::made);
    EXPECT_EQ(records[0].time, Rational(1));
    for (const auto& c : records) {
      EXPECT_NE(c.status, Status::broken) << c.time;
      EXPECT_NE(c.status, Status::failed) << c.time;
    }
  }
}

// A rail too high above the shoulder for the palm to face it (x = 0.25 m, z = 1.8 m; the low
// rail of examples/contact_facing_limit.score the facing and the MOVE found together now face
// within the tolerance, tests ContactFacingTouch): the hand's limits leave the palm turned away
// from the rail's normal at the contact time, and the monitor reports it (time, angle, limit)
// rather than dropping it.
std::string low_rail(double x, double z) {
  return "object \"rail\" bar from (" + std::to_string(x) + ", -1.2, " + std::to_string(z) +
         ") to (" + std::to_string(x) + ", 1.2, " + std::to_string(z) + R"() radius 0.02
figure dancer {
  stream right wrist {
    direction 1 place middle forward proximal right shoulder position
  }
  contacts {
    contact at 1 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/4 touch
      object "rail" passive
    }
  }
}
)";
}

TEST(ContactFacingShort, AFacingTheLimitsCutShortIsReported) {
  const Outcome low = run(low_rail(0.25, 1.8));
  ASSERT_EQ(low.blocks.size(), 1u);
  const auto& f = low.result.figures.front();
  const ContactRecord* facing = nullptr;
  for (const auto& c : f.contacts)
    if (c.status == Status::facing_short) facing = &c;
  ASSERT_NE(facing, nullptr);
  EXPECT_EQ(facing->time, Rational(1));
  // The angle reported is the one the pose shows at 1: the palm's normal against the rail's.
  const PoseRecord* p = nullptr;
  for (const auto& q : f.poses)
    if (q.time == Rational(1)) p = &q;
  ASSERT_NE(p, nullptr);
  const Vec3 palm = place_point(*p, low.blocks[0].block.place_1);
  const Vec3 normal = glm::normalize(Vec3(palm.x - 0.25, 0.0, palm.z - 1.8));
  const double shown =
      body::angle_between(place_direction(*p, low.blocks[0].block.place_1), -normal);
  ASSERT_TRUE(facing->limit);
  std::cout << "facing short: " << facing->angle / body::kDegree
            << " deg left (pose: " << shown / body::kDegree << " deg), limit at "
            << body::name(facing->limit->joint) << " (" << body::name(facing->limit->segment)
            << ")\n";
  EXPECT_GT(facing->angle, actors::kFacingTolerance);
  EXPECT_NEAR(facing->angle, shown, 0.01 * body::kDegree);
  EXPECT_EQ(facing->place_1, "dancer right_hand");
  EXPECT_EQ(facing->place_2, "rail");
  // The rail within reach and facing (ContactFacing.PalmOnARailFacesIt): nothing to report.
  const Outcome reachable = run(low_rail(0.5, 1.25));
  for (const auto& c : reachable.result.figures.front().contacts)
    EXPECT_NE(c.status, Status::facing_short) << c.time;
}

}  // namespace
}  // namespace labansim::monitor
