#pragma once
// Runs a score of examples/ through the whole network (monitor, joint processors with the
// RegisterEngine, progression processor), as `labansim run` does, and reads geometry off the
// recorded poses.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "actors/register_engine.hpp"
#include "body/data_base.hpp"
#include "network/simulation.hpp"
#include "notation/score.hpp"

namespace labansim::testing {

inline messages::Program read_example(const std::string& name) {
  const std::string path = std::string(LABANSIM_SOURCE_DIR) + "/examples/" + name;
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  auto p = notation::read_score(ss.str(), path);
  if (!p) throw std::runtime_error(path + ": does not read");
  return p.value();
}

inline network::SimulationResult run_program(const messages::Program& program, int threads = 1) {
  network::SimulationOptions o;
  o.threads = threads;
  actors::InterpretOptions interp;
  interp.convention = program.settings.convention.value_or(messages::CoordinateConvention::cube);
  auto r = network::simulate(
      program, std::string(LABANSIM_SOURCE_DIR) + "/examples", o,
      [&] { return std::make_shared<actors::RegisterEngine>(interp, actors::ExecutionOptions{}); },
      monitor::make_policy("paper"));
  if (!r) throw std::runtime_error("simulation failed");
  return r.value();
}

using messages::to_double;

/// A joint's room position in a recorded pose.
inline body::Vec3 at(const messages::PoseRecord& p, body::JointName j) {
  return p.joints[static_cast<std::size_t>(body::index(j))];
}

/// The heading of a direction in the floor's plane, in degrees counterclockwise from the room's X.
inline double yaw_of(const body::Vec3& v) { return std::atan2(v.y, v.x) / body::kDegree; }

/// The pelvis's facing (its forward axis's heading), in degrees.
inline double pelvis_yaw(const messages::PoseRecord& p) {
  return yaw_of(p.crosses[static_cast<std::size_t>(body::index(body::SegmentName::pelvis))][0]);
}

/// A foot's heading from its ankle to its end, in degrees.
inline double foot_yaw(const messages::PoseRecord& p, body::JointName ankle, body::JointName end) {
  return yaw_of(at(p, end) - at(p, ankle));
}

/// The left ankle's offset from the right one along the room's Y (the stance's left at the start).
inline double side(const messages::PoseRecord& p) {
  return at(p, body::JointName::left_ankle).y - at(p, body::JointName::right_ankle).y;
}
/// The left ankle's offset from the right one along the room's X (forward at the start).
inline double ahead(const messages::PoseRecord& p) {
  return at(p, body::JointName::left_ankle).x - at(p, body::JointName::right_ankle).x;
}

/// Whether the frame lists a support of `joint` (its report name, e.g. "left_ankle").
inline bool supports(const messages::PoseRecord& p, const std::string& joint) {
  for (const auto& s : p.supports) {
    if (s.rfind(joint + ":", 0) == 0) return true;
  }
  return false;
}

/// An angle in degrees wrapped into (-180, 180].
inline double wrapped(double degrees) {
  while (degrees > 180) degrees -= 360;
  while (degrees <= -180) degrees += 360;
  return degrees;
}

/// The recorded pose at exactly time `t`.
inline const messages::PoseRecord& pose_at(const network::FigureResult& f,
                                          const messages::Rational& t) {
  for (const auto& p : f.poses) {
    if (p.time == t) return p;
  }
  throw std::runtime_error("no pose at " + std::to_string(to_double(t)));
}

/// Every bone of every frame keeps the standard body's length to 1e-9 relative.
inline void expect_bone_lengths(const network::FigureResult& f) {
  for (const auto& p : f.poses) {
    for (int i = 0; i < body::kBodySegmentCount; ++i) {
      const auto s = body::segment_at(i);
      const auto e = body::anatomical_ends(s);
      const double l = glm::length(p.joints[static_cast<std::size_t>(body::index(e.distal))] -
                                   p.joints[static_cast<std::size_t>(body::index(e.proximal))]);
      EXPECT_NEAR(l / f.standard.segment(s).distance, 1.0, 1e-9) << body::name(s);
    }
  }
}

/// A body data base put into a recorded pose (segment crosses and the root's position), so
/// that the sphere geometry of a frame can be read with the data base's own functions.
struct PoseGeometry {
  const body::BodyDataBase& standard;
  const messages::PoseRecord& pose;

  body::Vec3 joint(body::JointName j) const {
    return pose.joints[static_cast<std::size_t>(body::index(j))];
  }
  /// The room centre of a sphere of a segment (twist ignored: the feet are not twisted here).
  body::Vec3 sphere(body::SegmentName s, std::size_t k) const {
    const auto& seg = standard.segment(s);
    const auto ends = body::anatomical_ends(s);
    const body::Mat3& f = pose.crosses[static_cast<std::size_t>(body::index(s))];
    return joint(ends.proximal) + f * seg.surface[k].origin;
  }
  double radius(body::SegmentName s, std::size_t k) const {
    return standard.segment(s).surface[k].radius;
  }
  std::size_t spheres(body::SegmentName s) const { return standard.segment(s).surface.size(); }
};

// The centre of a foot's spheres' floor points (a foot turning on the spot keeps it).
inline body::Vec3 floor_centre(const PoseGeometry& g, body::SegmentName foot) {
  body::Vec3 sum(0.0);
  for (std::size_t k = 0; k < g.spheres(foot); ++k) {
    const body::Vec3 c = g.sphere(foot, k);
    sum += body::Vec3(c.x, c.y, 0.0);
  }
  return sum / static_cast<double>(g.spheres(foot));
}

// Every sphere of a supporting foot that touches the floor in two successive frames keeps its
// floor point within 1 mm; returns how many were compared (and the largest slide in `worst`).
// A foot that `pivots` (foot, time of the later frame) may turn on the spot: then the centre of
// its spheres' floor points keeps within 1 mm instead. A foot that `rolls` is not compared (the
// caller checks it: a foot turning on its toe sphere).
inline std::size_t expect_no_slide(const network::FigureResult& f, double* worst = nullptr,
                                   std::function<bool(body::SegmentName, double)> pivots = {},
                                   std::function<bool(body::SegmentName, double)> rolls = {}) {
  std::size_t compared = 0;
  for (std::size_t k = 1; k < f.poses.size(); ++k) {
    const PoseGeometry g0{f.standard, f.poses[k - 1]}, g1{f.standard, f.poses[k]};
    for (auto [foot, name] : {std::pair{body::SegmentName::left_foot, "left_ankle:"},
                              std::pair{body::SegmentName::right_foot, "right_ankle:"}}) {
      bool supports = false;
      for (const auto& s : f.poses[k].supports) supports = supports || s.rfind(name, 0) == 0;
      if (!supports) continue;
      if (rolls && rolls(foot, to_double(f.poses[k].time))) continue;
      if (pivots && pivots(foot, to_double(f.poses[k].time))) {
        ++compared;
        const double slide = glm::length(floor_centre(g1, foot) - floor_centre(g0, foot));
        if (worst != nullptr) *worst = std::max(*worst, slide);
        EXPECT_LT(slide, 1e-3) << name << " pivot at " << to_double(f.poses[k].time);
        continue;
      }
      for (std::size_t i = 0; i < g1.spheres(foot); ++i) {
        const body::Vec3 a = g0.sphere(foot, i), b = g1.sphere(foot, i);
        const double r = g1.radius(foot, i);
        if (a.z - r > 1e-3 || b.z - r > 1e-3) continue;
        ++compared;
        const double slide = glm::length(body::Vec3(b.x - a.x, b.y - a.y, 0.0));
        if (worst != nullptr) *worst = std::max(*worst, slide);
        EXPECT_LT(slide, 1e-3) << name << i << " at " << to_double(f.poses[k].time);
      }
    }
  }
  return compared;
}

/// The legs never meet: no collision in the report between a left and a right leg segment
/// (thigh, shank, foot), each one a failure with its time and depth.
inline void expect_legs_never_meet(const network::FigureResult& f) {
  const auto left = [](body::SegmentName s) {
    return s == body::SegmentName::left_thigh || s == body::SegmentName::left_shank ||
           s == body::SegmentName::left_foot;
  };
  const auto right = [](body::SegmentName s) {
    return s == body::SegmentName::right_thigh || s == body::SegmentName::right_shank ||
           s == body::SegmentName::right_foot;
  };
  for (const auto& p : f.poses) {
    for (const auto& c : p.collisions) {
      if ((left(c.a) && right(c.b)) || (right(c.a) && left(c.b)))
        ADD_FAILURE() << "legs collide at " << messages::to_double(p.time) << " depth " << c.depth;
    }
  }
}

}  // namespace labansim::testing
