// §5.2 a sliding *active* body place (docs/contacts.md, "Sliding active places"): a palm
// maintained on a rail with `slide` while its arm swings toward the right keeps touching the
// rail every cycle, its contact point moving over the hand, the hand kept facing the rail by
// the sign's own direction.
#include <gtest/gtest.h>

#include <cmath>

#include "body/surface_geometry.hpp"
#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using body::JointName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;
using contact_test::Outcome;
using contact_test::place_direction;
using contact_test::place_point;
using contact_test::run;

// The rail of ContactFacing's scores: along Y at x = 0.5, z = 1.25, radius 0.02.
const char* kScore = R"(
object "rail" bar from (0.5, -1.2, 1.25) to (0.5, 1.2, 1.25) radius 0.02
figure dancer {
  stream right wrist {
    direction 1 place middle forward proximal right shoulder position
    direction 2 right middle forward proximal right shoulder position
  }
  contacts {
    contact at 1 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/4 touch maintain slide
      object "rail" passive
    }
    contact at 12/5 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/4 touch
      object "rail" passive
    }
  }
}
)";

double to_rail(const Vec3& p) { return std::hypot(p.x - 0.5, p.z - 1.25) - 0.02; }
Vec3 rail_point(const Vec3& p) {
  const Vec3 axis(0.5, std::clamp(p.y, -1.2, 1.2), 1.25);
  return axis + 0.02 * glm::normalize(Vec3(p.x, axis.y, p.z) - axis);
}

struct Slide {
  int frames = 0;
  double worst = 0, inside = 0, facing = 0, over = 0, along = 0;
};

// Every frame after 1 and before 12/5 (at 12/5 the sign that ends the maintenance faces too).
Slide measure(const Outcome& r) {
  Slide m;
  const auto& f = r.result.figures.front();
  const auto& palm = r.blocks[0].block.place_1;
  const auto which = std::get<messages::VirtualContact::BodySource>(palm.source).which;
  const auto& spheres = f.standard.segment(which).surface;
  Vec3 first(0.0), first_room(0.0);
  for (const auto& p : f.poses) {
    if (p.time <= Rational(1) || p.time >= Rational(12, 5)) continue;
    ++m.frames;
    const Vec3 origin = contact_test::origin(p, which);
    const auto& cross = contact_test::cross(p, which);
    // The hand's point nearest the rail, found here with the rail's own closest point.
    const Vec3 q = body::slide_on_spheres(spheres, origin, cross, place_point(p, palm), rail_point);
    m.worst = std::max(m.worst, std::abs(to_rail(q)));
    // How far a sphere of the hand dips into the rail (sampled between consecutive spheres,
    // as the surface joins them).
    for (std::size_t k = 0; k + 1 < spheres.size(); ++k) {
      for (int i = 0; i <= 20; ++i) {
        const double t = i / 20.0;
        const Vec3 c = origin + cross * glm::mix(spheres[k].origin, spheres[k + 1].origin, t);
        const double radius = spheres[k].radius + t * (spheres[k + 1].radius - spheres[k].radius);
        m.inside = std::max(m.inside, -(to_rail(c) - radius));
      }
    }
    // The hand keeps its orientation: the sign's palm normal faces the rail's normal there.
    const Vec3 n = place_direction(p, palm);
    const Vec3 rail_normal = glm::normalize(Vec3(q.x - 0.5, 0.0, q.z - 1.25));
    m.facing = std::max(m.facing, body::angle_between(n, -rail_normal) / body::kDegree);
    const Vec3 local = glm::transpose(cross) * (q - origin);
    if (m.frames == 1) first = local, first_room = q;
    m.over = std::max(m.over, glm::length(local - first));
    m.along = q.y - first_room.y;
  }
  return m;
}

void print(const char* what, const Slide& m) {
  std::cout << what << ": " << m.frames << " frames, the hand's nearest point at most "
            << m.worst * 1000 << " mm off the rail, a sphere inside by up to " << m.inside * 1000
            << " mm, facing within " << m.facing << " deg; the point moved " << m.over * 1000
            << " mm over the hand and " << m.along * 1000 << " mm along the rail\n";
}

TEST(ContactSlideActive, APalmSlidesAlongTheRailKeepingContactWhileItsPointMovesOverTheHand) {
  const Outcome r = run(kScore);
  ASSERT_EQ(r.blocks.size(), 2u);
  const auto& f = r.result.figures.front();
  const Slide m = measure(r);
  std::string fixed_score = kScore;
  fixed_score.replace(fixed_score.find("maintain slide"), 14, "maintain");
  print("active slide", m);
  print("fixed (for comparison)", measure(run(fixed_score)));
  EXPECT_EQ(m.frames, 34);
  EXPECT_LT(m.worst, 1e-3);
  // No part of the hand more than 0.5 mm inside the rail in any frame (measured 0.12 mm; 2.1 mm
  // when the slid point was the local pair of nearest points alone), and the sign's normal
  // within 10 deg of facing the rail (measured 8.5 deg; 31.8 deg before, the hand's twist limit
  // stopping its facing; docs/contacts.md, "Sliding active places").
  EXPECT_LT(m.inside, 0.5e-3);
  EXPECT_LT(m.facing, 10.0);
  EXPECT_GT(m.over, 0.003);   // the point slides over the hand
  EXPECT_LT(m.along, -0.15);  // and along the rail, toward the right
  for (const auto& c : f.contacts) {
    if (c.block != r.blocks[0].block.id) continue;  // the sign at 12/5 is left to drift
    EXPECT_NE(c.status, Status::broken) << c.time;
    EXPECT_NE(c.status, Status::failed) << c.time;
    if (c.status == Status::maintained) {
      EXPECT_LT(c.distance, 1e-3);
    }
  }
}

}  // namespace
}  // namespace labansim::monitor
