// §5.2 what the contacts leave in the outputs of `labansim run`, read back as a user reads them:
// the weight register of support contacts in the frames (examples/contact_weights.score), and a
// facing the limits cut short in the report (examples/contact_barre.score: anna's palm on the
// barre, which her hand's twist limit leaves short).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "body/data_base.hpp"
#include "monitor/contact_processor.hpp"
#include "tests/app/cli_support.hpp"

namespace labansim::exporters {
namespace {

namespace fs = std::filesystem;

using test::fresh_dir;
using test::run_labansim;
using test::slurp;

const std::string kExamples = std::string(LABANSIM_SOURCE_DIR) + "/examples/";

TEST(ContactOutputs, TheFramesWeightsSumToTheBodysWeight) {
  const fs::path out = fresh_dir("weights");
  ASSERT_EQ(run_labansim("run " + kExamples + "contact_weights.score --out " + out.string()), 0);
  const double body_weight = body::BodyDataBase::standard().total_mass() * monitor::kGravity;
  std::istringstream lines(slurp(out / "contact_weights.frames.jsonl"));
  int frames = 0, with_palms = 0;
  double worst = 0, first_left = 0, first_right = 0, last_left = 0, last_left_foot = 0;
  const std::string left = "stander left_hand - the barre";
  const std::string right = "stander right_hand - the barre";
  const std::string left_foot = "stander left_foot - the floor";
  const std::string right_foot = "stander right_foot - the floor";
  for (std::string line; std::getline(lines, line); ++frames) {
    const auto j = nlohmann::ordered_json::parse(line);
    const auto& f = j;  // one figure: its members at the top (docs/outputs.md)
    const double t = j["t"].get<double>();
    // The progression processor's feet bear weight in every frame (its support ledger); the
    // palms from their contact (1 s) until they are released at the end (3 s).
    ASSERT_TRUE(f.contains("weights")) << line.substr(0, 60);
    std::vector<std::string> keys;
    double sum = 0;
    for (const auto& [k, v] : f["weights"].items()) {
      keys.push_back(k);
      sum += v.get<double>();
      EXPECT_GT(v.get<double>(), 0.0) << k << " " << t;
    }
    worst = std::max(worst, std::abs(sum - body_weight) / body_weight);
    if (t < 1.0 - 1e-9 || t > 3.0 - 1e-9) {
      EXPECT_EQ(keys, (std::vector<std::string>{left_foot, right_foot})) << t;
      continue;
    }
    // The feet in joint order, then both supports in compile order, once each, and the palms
    // listed among the contacts in force.
    EXPECT_EQ(keys, (std::vector<std::string>{left_foot, right_foot, right, left})) << t;
    for (const auto& k : {right, left}) {
      EXPECT_NE(std::find(f["contacts"].begin(), f["contacts"].end(), k), f["contacts"].end());
    }
    if (with_palms++ == 0) {
      first_left = f["weights"][left].get<double>();
      first_right = f["weights"][right].get<double>();
    }
    last_left = f["weights"][left].get<double>();
    last_left_foot = f["weights"][left_foot].get<double>();
  }
  std::cout << frames << " frames, " << with_palms << " with the palms; body weight " << body_weight
            << " N, worst relative error of the sum " << worst << "; left palm " << first_left
            << " N at 1 -> " << last_left << " N at 74/25, left foot " << last_left_foot << " N\n";
  EXPECT_EQ(frames, 76);      // 3 s at 25 frames per second
  EXPECT_EQ(with_palms, 50);  // from 1 s to 74/25 s
  EXPECT_LT(worst, 1e-6);
  // Standing square to the barre the palms share nearly equally (their facings of the barre,
  // cut short by the hands' twist limits at 13.04 and 11.46 degrees, are not mirror images:
  // 0.062 N apart; docs/contacts.md); leaning to the left moves weight onto the left palm and
  // the left foot.
  EXPECT_NEAR(first_left, first_right, 2e-4 * body_weight);
  EXPECT_GT(last_left, first_left);
  EXPECT_GT(last_left_foot, 0.5 * (body_weight - 2 * first_left));
  // The report lists the weights with each frame's supports.
  const std::string report = slurp(out / "contact_weights.report.txt");
  EXPECT_NE(report.find("    weights: " + left_foot + " "), std::string::npos);
  EXPECT_NE(report.find(", " + right + " "), std::string::npos);
}

// The walk (examples/walk.score): the progression processor's feet bear the body's weight in
// every frame, both feet in double support, the one planted foot alone in single support.
TEST(ContactOutputs, TheWalksFeetBearTheBodysWeight) {
  const fs::path out = fresh_dir("walk_weights");
  ASSERT_EQ(run_labansim("run " + kExamples + "walk.score --out " + out.string()), 0);
  const double body_weight = body::BodyDataBase::standard().total_mass() * monitor::kGravity;
  EXPECT_NEAR(body_weight, 686.7, 1e-9);
  std::istringstream lines(slurp(out / "walk.frames.jsonl"));
  int frames = 0, doubles = 0, singles = 0;
  double worst = 0;
  for (std::string line; std::getline(lines, line); ++frames) {
    const auto j = nlohmann::ordered_json::parse(line);
    const auto& f = j;  // one figure: its members at the top (docs/outputs.md)
    ASSERT_TRUE(f.contains("weights")) << line.substr(0, 60);
    double sum = 0;
    std::vector<std::string> feet;
    for (const auto& [k, v] : f["weights"].items()) {
      feet.push_back(k);
      sum += v.get<double>();
    }
    worst = std::max(worst, std::abs(sum - body_weight) / body_weight);
    // One weight per supporting joint of the frame's supports.
    std::vector<std::string> supported;
    for (const auto& s : f["supports"]) {
      const std::string n = s.get<std::string>();
      const std::string side = n.substr(0, n.find('_'));
      supported.push_back("walker " + side + "_foot - the floor");
    }
    EXPECT_EQ(feet, supported) << j["time"];
    if (feet.size() == 2) ++doubles;
    if (feet.size() == 1) ++singles;
  }
  std::cout << frames << " frames: " << doubles << " in double support, " << singles
            << " in single support; worst relative error of the sum " << worst << "\n";
  EXPECT_EQ(frames, 51);
  EXPECT_EQ(doubles + singles, frames);
  EXPECT_GT(doubles, 10);
  EXPECT_GT(singles, 10);
  EXPECT_LT(worst, 1e-6);
}

TEST(ContactOutputs, TheReportSaysWhenAFacingIsCutShort) {
  const fs::path out = fresh_dir("facing");
  ASSERT_EQ(run_labansim("run " + kExamples + "contact_barre.score --out " + out.string()), 0);
  const std::string report = slurp(out / "contact_barre.report.txt");
  const std::string head =
      "1           anna  contact    facing short: anna right_hand with the barre, ";
  const auto at = report.find(head);
  ASSERT_NE(at, std::string::npos)
      << report.substr(report.size() > 2000 ? report.size() - 2000 : 0);
  const std::string line = report.substr(at, report.find('\n', at) - at);
  std::cout << line << "\n";
  // "<angle> deg left, <limit> at <joint> (<segment>)": an angle beyond the 2 deg tolerance.
  const double angle = std::stod(line.substr(head.size()));
  EXPECT_GT(angle, 2.0);
  EXPECT_TRUE(std::regex_search(
      line, std::regex(" deg left, (stop function|twist limit) at [a-z_]+ \\([a-z_]+\\)$")))
      << line;
}

}  // namespace
}  // namespace labansim::exporters
