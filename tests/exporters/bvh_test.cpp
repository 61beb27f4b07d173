// The BVH writer: hierarchy, offsets, channels, Euler angles, and an independent C++ read-back
// (a small BVH parser and forward kinematics) beside the three.js one of bvh_readback_test.cpp.
#include "exporters/bvh.hpp"

#include <gtest/gtest.h>
#include <map>
#include <random>
#include <sstream>

#include "motion.hpp"

namespace labansim::exporters {
namespace {

using body::Mat3;
using body::Vec3;

/// What a BVH reader sees: nodes with offsets and channels, and the motion.
struct ParsedBvh {
  struct Node {
    std::string name;
    int parent = -1;
    Vec3 offset{0.0};
    std::vector<std::string> channels;
  };
  std::vector<Node> nodes;
  int frames = 0;
  double frame_time = 0;
  std::vector<std::vector<double>> motion;
};

ParsedBvh parse(const std::string& text) {
  std::istringstream in(text);
  ParsedBvh p;
  std::string tok;
  std::vector<int> stack;
  bool end_site = false;
  in >> tok;
  EXPECT_EQ(tok, "HIERARCHY");
  while (in >> tok && tok != "MOTION") {
    if (tok == "ROOT" || tok == "JOINT") {
      ParsedBvh::Node n;
      in >> n.name;
      n.parent = stack.empty() ? -1 : stack.back();
      p.nodes.push_back(n);
    } else if (tok == "End") {
      in >> tok;  // Site
      end_site = true;
    } else if (tok == "{") {
      stack.push_back(end_site ? -2 : static_cast<int>(p.nodes.size()) - 1);
      end_site = false;
    } else if (tok == "}") {
      stack.pop_back();
    } else if (tok == "OFFSET") {
      Vec3 o;
      in >> o.x >> o.y >> o.z;
      if (stack.back() >= 0) p.nodes[static_cast<std::size_t>(stack.back())].offset = o;
      if (stack.back() == -2) {
        EXPECT_EQ(o, Vec3(0.0));
      }
    } else if (tok == "CHANNELS") {
      int n = 0;
      in >> n;
      auto& node = p.nodes[static_cast<std::size_t>(stack.back())];
      node.channels.resize(static_cast<std::size_t>(n));
      for (auto& c : node.channels) in >> c;
    }
  }
  in >> tok >> p.frames;             // Frames: N
  in >> tok >> tok >> p.frame_time;  // Frame Time: T
  std::size_t values = 0;
  for (const auto& n : p.nodes) values += n.channels.size();
  for (int f = 0; f < p.frames; ++f) {
    std::vector<double> v(values);
    for (double& x : v) in >> x;
    p.motion.push_back(v);
  }
  EXPECT_TRUE(in.good() || in.eof());
  return p;
}

/// World positions (BVH cm) of every node at frame f.
std::vector<Vec3> forward_kinematics(const ParsedBvh& p, int f) {
  std::vector<Vec3> pos(p.nodes.size());
  std::vector<Mat3> rot(p.nodes.size());
  std::size_t k = 0;
  const auto& v = p.motion[static_cast<std::size_t>(f)];
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    const auto& n = p.nodes[i];
    Vec3 translation = n.offset;
    Mat3 local(1.0);
    for (const std::string& c : n.channels) {
      const double x = v[k++];
      if (c == "Xposition") translation.x += x;
      if (c == "Yposition") translation.y += x;
      if (c == "Zposition") translation.z += x;
      const double a = x * body::kDegree;
      if (c == "Xrotation") local = local * body::rotation_about(Vec3(1, 0, 0), a);
      if (c == "Yrotation") local = local * body::rotation_about(Vec3(0, 1, 0), a);
      if (c == "Zrotation") local = local * body::rotation_about(Vec3(0, 0, 1), a);
    }
    if (n.parent < 0) {
      pos[i] = translation;
      rot[i] = local;
    } else {
      const auto q = static_cast<std::size_t>(n.parent);
      pos[i] = pos[q] + rot[q] * translation;
      rot[i] = rot[q] * local;
    }
  }
  return pos;
}

std::string bvh_text(const testing::Motion& motion) {
  std::ostringstream out;
  write_bvh(out, testing::rest_pose(), motion.poses, testing::kRate);
  return out.str();
}

TEST(BvhHierarchy, TheBodyTreeRootedAtCenterHipWithHelpersAtTheBranchingJoints) {
  const auto nodes = bvh_hierarchy(testing::rest_pose());
  ASSERT_EQ(nodes.size(), 28u);  // 24 joints + 4 helpers
  EXPECT_EQ(nodes[0].name, "center_hip");
  EXPECT_EQ(nodes[0].parent, -1);
  std::map<std::string, const BvhNode*> by_name;
  for (const auto& n : nodes) {
    EXPECT_TRUE(by_name.emplace(n.name, &n).second) << "duplicate " << n.name;
    if (n.parent >= 0) {
      EXPECT_LT(n.parent, &n - nodes.data()) << "not preorder";
    }
  }
  for (int i = 0; i < body::kBodyJointCount; ++i) {
    EXPECT_TRUE(by_name.count(std::string(body::name(body::joint_at(i)))));
  }
  auto parent_name = [&](const std::string& n) {
    return nodes[static_cast<std::size_t>(by_name.at(n)->parent)].name;
  };
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    EXPECT_EQ(parent_name(s + "_clavicle"), s + "_sternal_link");
    EXPECT_EQ(parent_name(s + "_sternal_link"), "center_shoulder");
    EXPECT_EQ(parent_name(s + "_hip"), s + "_pelvic_link");
    EXPECT_EQ(parent_name(s + "_pelvic_link"), "center_hip");
    EXPECT_TRUE(by_name.at(s + "_sternal_link")->helper);
    EXPECT_EQ(by_name.at(s + "_pelvic_link")->offset, Vec3(0.0));
  }
  EXPECT_EQ(parent_name("neck"), "center_shoulder");
  EXPECT_EQ(by_name.at("center_shoulder")->segment, body::SegmentName::cervical);
  EXPECT_EQ(by_name.at("center_hip")->segment, body::SegmentName::pelvis);
  EXPECT_FALSE(by_name.at("head")->segment.has_value());
}

TEST(Bvh, HeaderChannelsAndOffsetsInCentimetresYUpFacingZ) {
  const std::string text = bvh_text(testing::sample_motion(2));
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT center_hip\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition "
                       "Yposition Zposition Zrotation Xrotation Yrotation\n",
                       0),
            0u)
      << text.substr(0, 200);
  EXPECT_NE(text.find("\nMOTION\nFrames: 2\nFrame Time: 0.04\n"), std::string::npos);
  const ParsedBvh p = parse(text);
  const auto db = body::BodyDataBase::standard();
  std::map<std::string, Vec3> offset;
  for (const auto& n : p.nodes) offset[n.name] = n.offset;
  // Up the spine is +Y; the left side is +X; the toes point +Z.
  const double pelvis = db.segment(body::SegmentName::pelvis).distance * 100;
  EXPECT_NEAR(offset["upper_rim_of_pelvis"].y, pelvis, 1e-6);
  EXPECT_GT(offset["left_clavicle"].x, 0);
  EXPECT_LT(offset["right_clavicle"].x, 0);
  EXPECT_GT(offset["left_end_of_foot"].z, 0);
  EXPECT_LT(offset["left_knee"].y, 0);
  for (const auto& n : p.nodes) EXPECT_EQ(n.channels.size(), n.parent < 0 ? 6u : 3u) << n.name;
}

TEST(Bvh, ForwardKinematicsOfTheFileReproducesEveryJoint) {
  const auto motion = testing::sample_motion(13);
  const ParsedBvh p = parse(bvh_text(motion));
  ASSERT_EQ(p.frames, 13);
  double worst = 0;
  for (int f = 0; f < p.frames; ++f) {
    const auto pos = forward_kinematics(p, f);
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const auto joint = body::joint_from_name(p.nodes[i].name);
      if (!joint) continue;  // a helper sits on its joint
      const Vec3 b = pos[i] / 100.0;
      const Vec3 room(b.z, b.x, b.y);
      const double e =
          glm::length(room - motion.poses[static_cast<std::size_t>(f)]
                                 .joints[static_cast<std::size_t>(body::index(*joint))]);
      worst = std::max(worst, e);
    }
  }
  EXPECT_LT(worst, 1e-7);  // printed to 1e-6 cm and 1e-6 degree
}

TEST(Bvh, EulerAnglesReproduceTheRotationIncludingGimbalLock) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Mat3> cases;
  for (int i = 0; i < 200; ++i) {
    const Vec3 axis = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    cases.push_back(body::rotation_about(axis, u(rng) * body::kPi));
  }
  for (double b : {body::kPi / 2, -body::kPi / 2, body::kPi / 2 - 1e-9}) {
    cases.push_back(body::rotation_about(Vec3(0, 0, 1), 0.3) *
                    body::rotation_about(Vec3(1, 0, 0), b) *
                    body::rotation_about(Vec3(0, 1, 0), -0.7));
  }
  for (const Mat3& r : cases) {
    const Vec3 e = euler_zxy(r);
    const Mat3 back = body::rotation_about(Vec3(0, 0, 1), e.x) *
                      body::rotation_about(Vec3(1, 0, 0), e.y) *
                      body::rotation_about(Vec3(0, 1, 0), e.z);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(back[c] - r[c]), 0, 1e-9);
  }
}

TEST(Bvh, EulerAnglesStayContinuousAcrossHalfTurns) {
  // A twist past 180 degrees keeps counting instead of jumping back by a whole turn.
  Vec3 previous(0.0);
  for (int deg = 0; deg <= 400; deg += 20) {
    previous = euler_zxy(body::rotation_about(Vec3(0, 1, 0), deg * body::kDegree), previous);
    EXPECT_NEAR(previous.z, deg * body::kDegree, 1e-9) << deg;
  }
}

TEST(Bvh, OneFilePerFigure) {
  EXPECT_EQ(bvh_path_for("out/walk.bvh", "dancer", 1), std::filesystem::path("out/walk.bvh"));
  EXPECT_EQ(bvh_path_for("out/walk.bvh", "dancer", 2),
            std::filesystem::path("out/walk.dancer.bvh"));
}

TEST(Bvh, TheSameFramesGiveTheSameBytes) {
  EXPECT_EQ(bvh_text(testing::sample_motion(6)), bvh_text(testing::sample_motion(6)));
}

}  // namespace
}  // namespace labansim::exporters
