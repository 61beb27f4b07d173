// The front ends on the command line: `run`, `check` and `convert` take gestures and LED
// scores; bad input is a clear error with its position and exit 1, nothing on stdout and no
// output file; `convert --to score` prints exactly what `fmt` prints of it.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "../app/cli_support.hpp"
#include "frontends_support.hpp"

namespace labansim::frontends {
namespace {

namespace fs = std::filesystem;

struct Output {
  int code = -1;
  std::string out, err;
};

/// Runs `labansim ARGS`, its stdout and stderr captured.
Output run(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string(LABANSIM_BINARY) + " " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Output o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = test::slurp(out);
  o.err = test::slurp(err);
  return o;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// A keyframe object of the suite's format, every limb down.
std::string frame(const std::string& time) {
  return "{\"start time\": [\"" + time + "\"], \"head\": [\"Forward\", \"Normal\"],"
         " \"right elbow\": [\"Place\", \"Low\"], \"right wrist\": [\"Place\", \"Low\"],"
         " \"left elbow\": [\"Place\", \"Low\"], \"left wrist\": [\"Place\", \"Low\"]}";
}
const std::string kGesture = "{\"g\": {\"Position0\": " + frame("1") + "}}\n";
const std::string kStaff =
    "Stav   0  96   12   1   1  756 B\nStav   1 133   48   1   1  720 L\n"
    "Stav   2 170   12   1   1  756 B\nBars   1  30   96   1 170    3 L\n";

struct BadFile {
  std::string name;
  std::string text;
  std::string position;  // "file:line:col" suffix expected in stderr
};

std::vector<BadFile> bad_files() {
  std::string unknown = kGesture;
  unknown.replace(unknown.find("[\"Place\", \"Low\"]"), 16, "[\"Up\", \"Low\"]");
  std::string level = kGesture;
  level.replace(level.find("\"Normal\""), 8, "\"Middle\"");
  const std::string order =
      "{\"g\": {\"P0\": " + frame("500") + ",\n\"P1\": " + frame("100") + "}}\n";
  std::mt19937 random(19);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = static_cast<char>(random() & 0xff);
  return {
      {"malformed.json", "{\"g\": {\"Position0\": [1, 2,, 3]}}", ":1:27: error: malformed JSON"},
      {"direction.json", unknown, ":1:90: error: unknown direction"},
      {"level.json", level, ":1:63: error: unknown level"},
      {"order.json", order, ":2:22: error: the start time is not later than the previous"},
      {"fields.lbn", kStaff + "Dirn  10 122  121   4  10\n", ":5:26: error: the line has no HEIGHT"},
      {"column.lbn", kStaff + "Dirn  10 922  121   4  10   23 M\n", ":5:1: error: the symbol stands in no column"},
      {"nostaff.lbn", "Dirn  10 122  121   4  10   23 M\n", ":1:1: error: the score has no staff"},
      {"random.lbn", bytes, ":1:"},
      {"random.json", bytes, ":1:"},
      {"big.json", std::string(10 << 20, ' '), ":1:8388609: error: the file is 10485760 bytes long"},
  };
}

TEST(FrontendsCli, BadInputIsAClearErrorWithItsPositionAndExitOne) {
  const fs::path dir = test::fresh_dir("frontends_bad");
  fs::create_directories(dir);
  for (const auto& b : bad_files()) {
    const fs::path p = dir / b.name;
    write(p, b.text);
    for (const std::string command : {"check", "convert"}) {
      const Output o = run(command + " '" + p.string() + "'", dir);
      EXPECT_EQ(o.code, 1) << b.name << " " << command << "\n" << o.err;
      EXPECT_TRUE(o.out.empty()) << b.name << " " << command;
      EXPECT_NE(o.err.find(p.string() + b.position), std::string::npos)
          << b.name << " " << command << "\n" << o.err.substr(0, 2000);
    }
    const fs::path out = dir / ("out_" + b.name);
    const Output o = run("run '" + p.string() + "' --progress never --out '" + out.string() + "'", dir);
    EXPECT_EQ(o.code, 1) << b.name << "\n" << o.err.substr(0, 2000);
    EXPECT_FALSE(fs::exists(out)) << b.name;
  }
}

TEST(FrontendsCli, ConvertPrintsWhatFmtPrints) {
  const fs::path dir = test::fresh_dir("frontends_convert");
  fs::create_directories(dir);
  std::vector<fs::path> inputs;
  for (const auto& n : fe_testing::files_in(fe_testing::led_examples(), ".lbn"))
    inputs.push_back(fe_testing::led_examples() / n);
  const auto gestures = fe_testing::files_in(fe_testing::shared_gestures(), ".json");
  for (std::size_t i = 0; i < gestures.size(); i += 9) inputs.push_back(fe_testing::shared_gestures() / gestures[i]);
  for (const auto& in : inputs) {
    const Output c = run("convert '" + in.string() + "' --to score", dir);
    ASSERT_EQ(c.code, 0) << in << "\n" << c.err;
    const fs::path score = dir / "converted.score";
    write(score, c.out);
    const Output f = run("fmt '" + score.string() + "'", dir);
    ASSERT_EQ(f.code, 0) << in << "\n" << f.err;
    EXPECT_EQ(f.out, c.out) << in;
  }
}

TEST(FrontendsCli, RunAndCheckTakeGesturesAndScoresByExtensionOrContent) {
  const fs::path dir = test::fresh_dir("frontends_run");
  fs::create_directories(dir);
  const fs::path gesture = dir / "gesture.txt";  // no extension that tells: the content does
  write(gesture, kGesture);
  EXPECT_EQ(run("check '" + gesture.string() + "'", dir).code, 0);
  const Output r = run("run '" + gesture.string() + "' --progress never --out '" + (dir / "g").string() + "'", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "g" / "gesture.frames.jsonl"));
  const fs::path led = dir / "walk.txt";
  write(led, test::slurp(fe_testing::led_examples() / "walk_forward.lbn"));
  EXPECT_EQ(run("check '" + led.string() + "'", dir).code, 0);
  const Output w = run("convert '" + led.string() + "' --bpm 60", dir);
  EXPECT_EQ(w.code, 0);
  EXPECT_NE(w.out.find("seconds per time unit 1/23"), std::string::npos) << w.out;
}

}  // namespace
}  // namespace labansim::frontends
