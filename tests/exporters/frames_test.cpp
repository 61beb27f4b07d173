// The frames file: JSON Lines, fixed key order, deterministic numbers.
#include "exporters/frames.hpp"

#include <gtest/gtest.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exporters/number_format.hpp"
#include "motion.hpp"

namespace labansim::exporters {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(NumberText, FixedPrecisionWithoutTrailingZerosOrNegativeZero) {
  EXPECT_EQ(number_text(0.5, 9), "0.5");
  EXPECT_EQ(number_text(1.0, 9), "1");
  EXPECT_EQ(number_text(0.0, 9), "0");
  EXPECT_EQ(number_text(-0.0, 9), "0");
  EXPECT_EQ(number_text(-4e-10, 9), "0");
  EXPECT_EQ(number_text(-6e-10, 9), "-0.000000001");
  EXPECT_EQ(number_text(1234.5678901234, 9), "1234.567890123");
  EXPECT_EQ(number_text(-92.75, 6), "-92.75");
  EXPECT_EQ(number_text(100.0, 0), "100");
  EXPECT_EQ(messages::to_string(messages::Rational(3, 6)), "1/2");
  EXPECT_EQ(messages::to_string(messages::Rational(-2)), "-2");
  EXPECT_EQ(messages::to_string(messages::Rational(0)), "0");
}

TEST(Frames, OneLinePerFrameInAFixedShape) {
  const auto motion = testing::sample_motion(5);
  const auto& frames = motion.frames;
  std::ostringstream out;
  write_frames(out, frames);
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(
      lines[0].rfind(R"({"t":0,"time":"0","figure":"dancer","joints":{"center_hip":[0,0,)", 0), 0u)
      << lines[0];
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto j = nlohmann::ordered_json::parse(lines[k]);
    std::vector<std::string> keys;
    for (const auto& [key, value] : j.items()) keys.push_back(key);
    // One figure: the issue's {"t", "joints", ...} with the figure's members at the top.
    EXPECT_EQ(keys,
              (std::vector<std::string>{"t", "time", "figure", "joints", "supports", "contacts"}));
    EXPECT_DOUBLE_EQ(j["t"].get<double>(), frames[k].seconds);
    EXPECT_EQ(j["time"], messages::to_string(frames[k].time));
    EXPECT_EQ(j["figure"], "dancer");
    const auto& fig = j;
    ASSERT_EQ(fig["joints"].size(), 25u);
    int i = 0;
    for (const auto& [name, xyz] : fig["joints"].items()) {
      EXPECT_EQ(name, body::name(body::joint_at(i)));
      const body::Vec3& p = frames[k].figures[0].pose->joints[static_cast<std::size_t>(i)];
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(xyz[static_cast<std::size_t>(c)].get<double>(), p[c], 0.5e-9) << name;
      }
      ++i;
    }
    EXPECT_EQ(fig["supports"], nlohmann::json::array({"right_end_of_foot"}));
    EXPECT_EQ(fig["contacts"], nlohmann::json::array());
  }
}

TEST(Frames, SeveralFiguresAreNestedInScoreOrder) {
  const messages::PoseRecord zoe = testing::rest_pose();
  messages::PoseRecord al = testing::rest_pose();
  al.contacts = {"left_end_of_hand - zoe:right_end_of_hand"};
  Frame f;
  f.time = messages::Rational(7, 3);
  f.seconds = 7.0 / 3.0;
  f.figures.push_back({"zoe", &zoe});
  f.figures.push_back({"al \"the\" second", &al});
  const std::string line = frame_line(f);
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  EXPECT_EQ(line.rfind(R"({"t":2.333333333,"time":"7/3","figures":{"zoe":{)", 0), 0u) << line;
  const auto j = nlohmann::ordered_json::parse(line);
  EXPECT_EQ(j["figures"].begin().key(), "zoe");
  std::vector<std::string> keys;
  for (const auto& [key, value] : j["figures"]["zoe"].items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"joints", "supports", "contacts"}));
  EXPECT_EQ(j["figures"]["al \"the\" second"]["contacts"][0],
            "left_end_of_hand - zoe:right_end_of_hand");
}

TEST(Frames, SupportWeightsFollowTheContactsInTheirOrder) {
  messages::PoseRecord stander = testing::rest_pose();
  Frame f;
  f.figures.push_back({"stander", &stander});
  stander.contacts = {"stander right_foot - the floor", "stander left_foot - the floor"};
  // No support bearing weight: no "weights" key at all.
  EXPECT_EQ(frame_line(f).find("weights"), std::string::npos);
  stander.weights = {{"stander right_foot - the floor", 300.1234564},
                     {"stander left_foot - the floor", 386.25}};
  const std::string line = frame_line(f);
  EXPECT_NE(line.find(R"("weights":{"stander right_foot - the floor":300.123456,)"
                      R"("stander left_foot - the floor":386.25}})"),
            std::string::npos)
      << line;
  const auto j = nlohmann::ordered_json::parse(line);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"t", "time", "figure", "joints", "supports", "contacts",
                                            "weights"}));
  EXPECT_EQ(j["weights"].begin().key(), "stander right_foot - the floor");
}

TEST(Frames, TheFileHoldsExactlyTheStreamedBytes) {
  const auto motion = testing::sample_motion(3);
  const auto& frames = motion.frames;
  std::ostringstream out;
  write_frames(out, frames);
  const auto path = std::filesystem::path(::testing::TempDir()) / "labansim_frames.jsonl";
  ASSERT_TRUE(write_frames_file(path, frames));
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), out.str());
  // Twice the same: nothing depends on the run.
  std::ostringstream again;
  write_frames(again, testing::sample_motion(3).frames);
  EXPECT_EQ(again.str(), out.str());
}

}  // namespace
}  // namespace labansim::exporters
