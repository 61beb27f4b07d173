// The conflict corpus (examples/conflicts/, docs/priorities.md "The conflict corpus"): every
// score under `paper` does what its comment says, in numbers: a joint's direction from
// another at the end, or a contact made or maintained within a distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "actors/register_engine.hpp"
#include "monitor/priority.hpp"
#include "network/simulation.hpp"
#include "notation/score.hpp"

namespace labansim::network {
namespace {

namespace fs = std::filesystem;
using J = body::JointName;

const fs::path kCorpus = fs::path(LABANSIM_SOURCE_DIR) / "examples" / "conflicts";

SimulationResult run_paper(const std::string& name) {
  std::ifstream in(kCorpus / name);
  std::stringstream text;
  text << in.rdbuf();
  auto program = notation::read_score(text.str(), name);
  EXPECT_TRUE(program) << (program ? "" : program.error().render(text.str()));
  if (!program) return {};
  SimulationOptions options;
  options.keep_poses = true;
  auto r = simulate(
      program.value(), kCorpus.string(), options,
      [] {
        return std::make_shared<actors::RegisterEngine>(actors::InterpretOptions{},
                                                        actors::ExecutionOptions{});
      },
      monitor::make_policy("paper"));
  EXPECT_TRUE(r) << name;
  return r ? std::move(r).value() : SimulationResult{};
}

// A joint's direction from another at the end of the run, against the comment's target.
struct DirectionCheck {
  const char* score;
  J joint, from;
  body::Vec3 target;
  double degrees = 2;
};

const double kS = 1 / std::sqrt(2.0);
const DirectionCheck kDirections[] = {
    {"case1_direction_and_rotation.score", J::right_wrist, J::right_shoulder, {0, -1, 0}},
    {"case1_direction_and_twist.score", J::left_wrist, J::left_shoulder, {1, 0, 0}},
    {"case2_elbow_then_wrist.score", J::right_wrist, J::right_shoulder, {0, 0, 1}},
    {"case2_elbow_then_wrist_left.score", J::left_wrist, J::left_shoulder, {1, 0, 0}},
    {"case3_two_scopes_one_wrist.score", J::right_wrist, J::right_elbow, {kS, 0, -kS}},
    {"case3_two_scopes_one_wrist_left.score", J::left_wrist, J::left_elbow, {kS, 0, -kS}},
    {"case4_elbow_and_wrist_from_clavicle.score", J::right_elbow, J::right_shoulder, {1, 0, 0}},
    {"case4_elbow_and_wrist_from_clavicle_left.score", J::left_elbow, J::left_shoulder, {1, 0, 0}},
    {"case4_elbow_and_wrist_from_clavicle_side.score", J::right_elbow, J::right_shoulder, {1, 0, 0}},
    {"case5_elbow_and_forearm.score", J::right_wrist, J::right_elbow, {1, 0, 0}},
    {"case5_elbow_and_forearm_left.score", J::left_wrist, J::left_elbow, {1, 0, 0}},
    {"case6_both_wrists_from_hip.score", J::right_wrist, J::center_hip, {kS, 0, kS}},
    {"case6_passive_contact_decides.score", J::right_wrist, J::center_shoulder, {1, 0, 0}, 3},
    {"case7_wrist_from_hip_and_from_shoulder.score", J::left_wrist, J::center_shoulder, {0, 1, 0}},
    {"case7_wrist_from_hip_and_from_shoulder_mirror.score", J::right_wrist, J::center_shoulder,
     {0, 0, 1}},
    {"heuristic1_support_leg_first.score", J::center_shoulder, J::center_hip, {kS, 0, kS}},
    {"heuristic1_support_leg_first_right.score", J::head, J::center_hip, {kS, 0, kS}},
};

TEST(ConflictCorpus, EachDirectionEndsWhereThePapersOrderPutsIt) {
  for (const auto& c : kDirections) {
    const auto r = run_paper(c.score);
    ASSERT_FALSE(r.figures.empty()) << c.score;
    ASSERT_FALSE(r.figures.front().poses.empty()) << c.score;
    const auto& joints = r.figures.front().poses.back().joints;
    const body::Vec3 d = glm::normalize(joints[body::index(c.joint)] - joints[body::index(c.from)]);
    const double degrees = std::acos(std::clamp(glm::dot(d, c.target), -1.0, 1.0)) * 180 / M_PI;
    EXPECT_LT(degrees, c.degrees) << c.score << ": ends at (" << d.x << ", " << d.y << ", " << d.z << ")";
  }
}

// A contact the comment says is made (or maintained) within `metres`, or (`made` false)
// judged failed at `metres` within 5 mm.
struct ContactCheck {
  const char* score;
  double metres;
  bool made = true;
};

const ContactCheck kContacts[] = {
    {"heuristic2_passive_palm_first.score", 0.143, false},
    {"compete_reach_while_stepping.score", 0.03},
    {"compete_clap_while_turning.score", 0.03},
    {"compete_hold_against_torso.score", 0.03},
    {"compete_two_figures_touch.score", 0.03},
};

TEST(ConflictCorpus, EachContactIsMadeAsThePapersOrderPromises) {
  for (const auto& c : kContacts) {
    const auto r = run_paper(c.score);
    std::size_t judged = 0;
    for (const auto& f : r.figures) {
      for (const auto& k : f.contacts) {
        using S = monitor::ContactRecord::Status;
        if (k.status != S::made && k.status != S::maintained && k.status != S::failed) continue;
        ++judged;
        const std::string which = std::string(c.score) + ": " + k.place_1 + " - " + k.place_2;
        if (!c.made) {
          EXPECT_EQ(k.status, S::failed) << which;
          EXPECT_NEAR(k.distance, c.metres, 0.005) << which;
          continue;
        }
        EXPECT_NE(k.status, S::failed) << which;
        EXPECT_LT(k.distance, c.metres) << which;
      }
    }
    EXPECT_GE(judged, 1u) << c.score << ": no contact judged";
  }
}

TEST(ConflictCorpus, HoldsAtLeastFourteenScoresAndTheTestsNameEach) {
  std::size_t scores = 0;
  for (const auto& e : fs::directory_iterator(kCorpus)) scores += e.path().extension() == ".score";
  EXPECT_GE(scores, 14u);
  EXPECT_EQ(scores, std::size(kDirections) + std::size(kContacts));
}

}  // namespace
}  // namespace labansim::network
