// §5.2.1 facing instructions that align the contact directions, the hand clap's symmetry
// (§5.2.2, both contacts moved from the same state), sliding and fixed points (§5.2 virtual
// contact location), the weight register of support blocks, and the tie rule for several
// direction signs of one processor around a contact time.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "actors/register_engine.hpp"
#include "monitor/contact_compile.hpp"
#include "monitor/contact_processor.hpp"
#include "monitor/simulation.hpp"
#include "notation/score.hpp"

namespace labansim::monitor {
namespace {

using body::JointName;
using body::SegmentName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Outcome {
  messages::Program program;
  SimulationResult result;
  std::vector<CompiledBlock> blocks;
};

Outcome run(const std::string& text) {
  auto p = notation::read_score(text, "test.score");
  EXPECT_TRUE(p) << (p ? "" : p.error().render(text));
  Outcome out{p.value(), {}, {}};
  auto r = simulate(
      out.program, "", SimulationOptions{},
      [] {
        return std::make_shared<actors::RegisterEngine>(actors::InterpretOptions{},
                                                        actors::ExecutionOptions{});
      },
      make_policy("paper"));
  EXPECT_TRUE(r);
  out.result = r.value();
  std::vector<body::BodyDataBase> bodies;
  for (const auto& f : out.result.figures) bodies.push_back(f.standard);
  out.blocks = compile_contacts(out.program, bodies, objects_of(out.program), Rational(100));
  return out;
}

const PoseRecord& pose_at(const FigureResult& f, const Rational& t) {
  for (const auto& p : f.poses)
    if (p.time == t) return p;
  ADD_FAILURE() << "no pose at " << t;
  return f.poses.front();
}

Vec3 joint(const PoseRecord& p, JointName j) {
  return p.joints[static_cast<std::size_t>(body::index(j))];
}

// A body place's room point and contact direction in a recorded pose.
Vec3 place_point(const PoseRecord& p, const messages::VirtualContact& v) {
  const auto& b = std::get<messages::VirtualContact::BodySource>(v.source);
  return joint(p, body::anatomical_ends(b.which).proximal) +
         p.crosses[static_cast<std::size_t>(body::index(b.which))] * v.point;
}
Vec3 place_direction(const PoseRecord& p, const messages::VirtualContact& v) {
  const auto& b = std::get<messages::VirtualContact::BodySource>(v.source);
  return glm::normalize(p.crosses[static_cast<std::size_t>(body::index(b.which))] * *v.direction);
}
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

}  // namespace
}  // namespace labansim::monitor
