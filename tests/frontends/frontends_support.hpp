#pragma once
// What the front-end tests share: reading files, running a program through the whole network
// as `labansim run` does, and reading directions off the recorded poses.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "actors/register_engine.hpp"
#include "body/data_base.hpp"
#include "frontends/read_program.hpp"
#include "network/simulation.hpp"

namespace labansim::fe_testing {

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path shared_gestures() {
  return std::filesystem::path(LABANSIM_SHARED_DIR) / "data" / "ms-labanotation";
}

inline std::filesystem::path led_examples() {
  return std::filesystem::path(LABANSIM_SOURCE_DIR) / "examples" / "led";
}

/// The files of a folder with an extension, sorted; empty when the folder is absent.
inline std::vector<std::string> files_in(const std::filesystem::path& dir, const std::string& ext) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() == ext) out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// A gtest parameter name for a file name.
inline std::string test_name(const std::string& file) {
  std::string out;
  for (char c : file.substr(0, file.rfind('.'))) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

inline network::SimulationResult simulate(const messages::Program& program,
                                          const messages::Rational& frame_rate) {
  network::SimulationOptions o;
  o.frame_rate = frame_rate;
  o.record = false;
  actors::InterpretOptions interp;
  interp.convention = program.settings.convention.value_or(messages::CoordinateConvention::cube);
  auto r = network::simulate(
      program, LABANSIM_SOURCE_DIR, o,
      [&] { return std::make_shared<actors::RegisterEngine>(interp, actors::ExecutionOptions{}); },
      monitor::make_policy("paper"));
  if (!r) throw std::runtime_error("simulation failed: " + r.error().render());
  return std::move(r).value();
}

inline body::Vec3 joint(const messages::PoseRecord& p, body::JointName j) {
  return p.joints[static_cast<std::size_t>(body::index(j))];
}
inline const body::Mat3& cross(const messages::PoseRecord& p, body::SegmentName s) {
  return p.crosses[static_cast<std::size_t>(body::index(s))];
}

/// The figure's heading (the pelvis's forward axis in the floor), radians counterclockwise.
inline double heading(const messages::PoseRecord& p) {
  const body::Vec3 x = cross(p, body::SegmentName::pelvis)[0];
  return std::atan2(x.y, x.x);
}

/// A room direction in the figure's cross: turned back by its heading.
inline body::Vec3 in_figure(const messages::PoseRecord& p, const body::Vec3& v) {
  return body::rotation_about(body::Vec3(0, 0, 1), -heading(p)) * v;
}

inline double degrees_between(const body::Vec3& a, const body::Vec3& b) {
  return body::angle_between(glm::normalize(a), glm::normalize(b)) / body::kDegree;
}

inline const messages::PoseRecord& pose_at(const network::FigureResult& f,
                                          const messages::Rational& t) {
  for (const auto& p : f.poses) {
    if (p.time == t) return p;
  }
  throw std::runtime_error("no pose at " + std::to_string(messages::to_double(t)));
}

}  // namespace labansim::fe_testing
