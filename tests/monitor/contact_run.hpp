#pragma once
// What the contact tests of whole scores share: a score simulated through the processor
// network with its compiled blocks, and the places of a block in a recorded pose.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "actors/register_engine.hpp"
#include "monitor/contact_compile.hpp"
#include "monitor/contact_processor.hpp"
#include "network/simulation.hpp"
#include "notation/score.hpp"

namespace labansim::monitor::contact_test {

using messages::PoseRecord;
using network::FigureResult;
using network::simulate;
using network::SimulationOptions;
using network::SimulationResult;

inline std::string read(const std::string& path) {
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

/// Simulates `text` (the paper's priorities, one thread) and compiles its blocks as the
/// simulation did (from the figures' standard positions).
inline Outcome run(const std::string& text) {
  auto p = notation::read_score(text, "test.score");
  EXPECT_TRUE(p) << (p ? "" : p.error().render(text));
  if (!p) return {};
  Outcome out{p.value(), {}, {}};
  auto r = simulate(
      out.program, "", SimulationOptions{},
      [] {
        return std::make_shared<actors::RegisterEngine>(actors::InterpretOptions{},
                                                        actors::ExecutionOptions{});
      },
      make_policy("paper"));
  EXPECT_TRUE(r);
  if (!r) return out;
  out.result = r.value();
  std::vector<body::BodyDataBase> bodies;
  for (const auto& f : out.result.figures) bodies.push_back(f.standard);
  out.blocks =
      compile_contacts(out.program, bodies, objects_of(out.program), messages::Rational(100));
  return out;
}

inline body::Vec3 joint(const PoseRecord& p, body::JointName j) {
  return p.joints[static_cast<std::size_t>(body::index(j))];
}
inline const body::Mat3& cross(const PoseRecord& p, body::SegmentName s) {
  return p.crosses[static_cast<std::size_t>(body::index(s))];
}
/// The origin of a segment's cross (its anatomical proximal joint) in a recorded pose.
inline body::Vec3 origin(const PoseRecord& p, body::SegmentName s) {
  return joint(p, body::anatomical_ends(s).proximal);
}

/// A body place's fixed room point and contact direction in a recorded pose.
inline body::Vec3 place_point(const PoseRecord& p, const messages::VirtualContact& v) {
  const auto& b = std::get<messages::VirtualContact::BodySource>(v.source);
  return origin(p, b.which) + cross(p, b.which) * v.point;
}
inline body::Vec3 place_direction(const PoseRecord& p, const messages::VirtualContact& v) {
  const auto& b = std::get<messages::VirtualContact::BodySource>(v.source);
  return glm::normalize(cross(p, b.which) * *v.direction);
}

/// The recorded pose at exactly `t` (a failure, and the first pose, when there is none).
inline const PoseRecord& pose_at(const FigureResult& f, const messages::Rational& t) {
  for (const auto& p : f.poses)
    if (p.time == t) return p;
  ADD_FAILURE() << "no pose at " << t;
  return f.poses.front();
}

}  // namespace labansim::monitor::contact_test
