// §5.2 what the contacts leave in the outputs of `labansim run`, read back as a user reads them:
// the weight register of support contacts in the frames (examples/contact_weights.score), and a
// facing the limits cut short in the report (examples/contact_facing_limit.score).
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

namespace labansim::exporters {
namespace {

namespace fs = std::filesystem;

int run_labansim(const std::string& args) {
  const std::string cmd = std::string(LABANSIM_BINARY) + " " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("labansim_test_outputs_" + name);
  fs::remove_all(d);
  return d;
}

const std::string kExamples = std::string(LABANSIM_SOURCE_DIR) + "/examples/";

TEST(ContactOutputs, TheFramesWeightsSumToTheBodysWeight) {
  const fs::path out = fresh_dir("weights");
  ASSERT_EQ(run_labansim("run " + kExamples + "contact_weights.score --out " + out.string()), 0);
  const double body_weight = body::BodyDataBase::standard().total_mass() * monitor::kGravity;
  std::istringstream lines(slurp(out / "contact_weights.frames.jsonl"));
  int frames = 0, weighed = 0;
  double worst = 0, first_left = 0, last_left = 0;
  const std::string left = "stander left_hand - the barre";
  const std::string right = "stander right_hand - the barre";
  for (std::string line; std::getline(lines, line); ++frames) {
    const auto j = nlohmann::ordered_json::parse(line);
    const auto& f = j;  // one figure: its members at the top (docs/outputs.md)
    const double t = j["t"].get<double>();
    if (!f.contains("weights")) {
      // Before the supports are made (at 1 s) nothing bears weight; after, both do until
      // they are released at the end (3 s).
      EXPECT_TRUE(t < 1.0 - 1e-9 || t > 3.0 - 1e-9) << line.substr(0, 60);
      continue;
    }
    std::vector<std::string> keys;
    double sum = 0;
    for (const auto& [k, v] : f["weights"].items()) {
      keys.push_back(k);
      sum += v.get<double>();
    }
    // Both supports in compile order, once each, and listed among the contacts in force.
    EXPECT_EQ(keys, (std::vector<std::string>{right, left})) << t;
    for (const auto& k : keys) {
      EXPECT_NE(std::find(f["contacts"].begin(), f["contacts"].end(), k), f["contacts"].end());
    }
    worst = std::max(worst, std::abs(sum - body_weight) / body_weight);
    if (weighed++ == 0) first_left = f["weights"][left].get<double>();
    last_left = f["weights"][left].get<double>();
  }
  std::cout << frames << " frames, " << weighed << " with weights; body weight " << body_weight
            << " N, worst relative error of the sum " << worst << "; left palm " << first_left
            << " N at 1 -> " << last_left << " N at 74/25\n";
  EXPECT_EQ(frames, 76);   // 3 s at 25 frames per second
  EXPECT_EQ(weighed, 50);  // from 1 s to 74/25 s
  EXPECT_LT(worst, 1e-6);
  // Standing square to the barre the palms share the weight about equally; leaning to the
  // left moves it onto the left palm.
  EXPECT_NEAR(first_left, 0.5 * body_weight, 0.01 * body_weight);
  EXPECT_GT(last_left, first_left + 0.02 * body_weight);
  // The report lists the weights with each frame's supports.
  const std::string report = slurp(out / "contact_weights.report.txt");
  EXPECT_NE(report.find("    weights: " + right + " "), std::string::npos);
}

TEST(ContactOutputs, TheReportSaysWhenAFacingIsCutShort) {
  const fs::path out = fresh_dir("facing");
  ASSERT_EQ(run_labansim("run " + kExamples + "contact_facing_limit.score --out " + out.string()),
            0);
  const std::string report = slurp(out / "contact_facing_limit.report.txt");
  const std::string head =
      "1           dancer  contact    facing short: dancer right_hand with rail, ";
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
