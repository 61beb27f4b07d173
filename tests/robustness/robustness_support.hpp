// What the robustness tests share: the examples, reading a file, one simulation of a program
// through the whole network, and the soundness of its poses.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "actors/register_engine.hpp"
#include "body/data_base.hpp"
#include "network/simulation.hpp"

namespace labansim::testing {

inline const std::filesystem::path kExamples =
    std::filesystem::path(LABANSIM_SOURCE_DIR) / "examples";

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The program through the whole network (paper policy, unrecorded, at most 3000 cycles).
inline Result<network::SimulationResult> simulate(const messages::Program& program,
                                                  int threads = 1) {
  network::SimulationOptions o;
  o.record = false;
  o.max_cycles = 3000;
  o.threads = threads;
  actors::InterpretOptions interp;
  interp.convention = program.settings.convention.value_or(messages::CoordinateConvention::cube);
  return network::simulate(
      program, kExamples.string(), o,
      [&] { return std::make_shared<actors::RegisterEngine>(interp, actors::ExecutionOptions{}); },
      monitor::make_policy("paper"));
}

// Every bone of every pose keeps this body's length (below); every position is finite. Returns the
// unsound poses and describes the first.
inline int unsound_poses(const network::FigureResult& f, std::string* first) {
  int bad = 0;
  for (std::size_t k = 0; k < f.poses.size(); ++k) {
    const auto& p = f.poses[k];
    std::string why;
    for (const auto& j : p.joints)
      if (!std::isfinite(j.x + j.y + j.z)) why = "a position is not finite";
    for (int i = 0; i < body::kBodySegmentCount && why.empty(); ++i) {
      const auto s = body::segment_at(i);
      const auto e = body::anatomical_ends(s);
      const double l = glm::length(p.joints[static_cast<std::size_t>(body::index(e.distal))] -
                                   p.joints[static_cast<std::size_t>(body::index(e.proximal))]);
      const double standard = f.standard.segment(s).distance;
      // 1e-9 relative, as the issue asks; with a 0.1 mm bone among 1 m ones that is below
      // what doubles hold at room coordinates (1e-13 m, 500 ulps of 1.5 m), so the floor is
      // 1e-12 m (seen: 1.2e-13 m on a 0.0001 m forearm after a two-segment MOVE).
      if (!(std::abs(l - standard) <= std::max(1e-9 * standard, 1e-12)))
        why = std::string(body::name(s)) + ": relative length error " +
              (std::ostringstream() << (l / standard - 1.0) << " of " << standard << " m").str();
    }
    if (why.empty()) continue;
    if (bad++ == 0) *first = "pose " + std::to_string(k) + ": " + why;
  }
  return bad;
}

}  // namespace labansim::testing
