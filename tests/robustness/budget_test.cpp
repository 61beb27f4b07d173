// Issue 23, "A budget for every run": scores that validate but imply more frames, memory or
// output than the limits allow are refused before the simulation starts, naming the part of
// the score and the option that raises the limit; the score's settings are bounded as the
// options are; an input file has a size limit. Each case: non-zero exit, the message, under
// 5 s of CPU, nothing new in the folder.
#include <string>

#include "hostile_support.hpp"

namespace labansim::hostile {
namespace {

struct Budget : CaseFolder {};

TEST_F(Budget, ALongDirectionIsOverTheFrameLimit) {
  const auto s =
      score(one_stream("direction 1000000000 place high forward proximal left shoulder position"));
  expect_refused(dir, run_args(s), 1,
                 {"figure a, stream left wrist ends at 1000000000 time units", "25000000001 frames",
                  "over the limit of 1000000 frames", "--max-frames"});
}

TEST_F(Budget, TheLimitIsRaisedByItsOption) {
  const auto s = score(one_stream("null 1000"));  // 25001 frames
  expect_refused(dir, run_args(s, {"--max-frames", "25000"}), 1, {"--max-frames"});
  // One more frame allowed, and the memory estimate is the next limit met.
  expect_refused(dir, run_args(s, {"--max-frames", "25001", "--max-memory", "1M"}), 1,
                 {"of memory, over the limit of 1 MiB", "--max-memory"});
}

TEST_F(Budget, TheScoresFrameRateIsBoundedAsTheOption) {
  const auto s = score("frame rate 1000000000\n" + one_stream("null 1"));
  expect_refused(dir, run_args(s), 1,
                 {"case.score:1:12: error: the frame rate is out of range", "10000"});
}

TEST_F(Budget, AFastScoreFrameRateNamesTheSetting) {
  const auto s = score("frame rate 10000\n" + one_stream("null 1000"));
  expect_refused(dir, run_args(s), 1, {"the score's `frame rate`", "--max-frames"});
}

TEST_F(Budget, SecondsPerTimeUnitAreBounded) {
  const auto s = score("seconds per time unit 1000000000\n" + one_stream("null 1"));
  expect_refused(dir, run_args(s), 1, {"seconds per time unit is too large", "3600"});
  const auto t = score("seconds per time unit 3600\n" + one_stream("null 100"), "hour.score");
  expect_refused(dir, run_args(t), 1,
                 {"the score's `seconds per time unit`", "9000001 frames", "--max-frames"});
}

TEST_F(Budget, TheHeightAndMassAreBoundedAsTheOptions) {
  const auto s =
      score("figure a {\n  height 100\n  mass 100000\n  stream left wrist { null 1 }\n}\n");
  expect_refused(dir, run_args(s), 1,
                 {"case.score:2:10: error: the height is out of range", "0.3 to 3 metres",
                  "the mass is out of range"});
}

TEST_F(Budget, ALateProgressionInstructionIsNamed) {
  const auto s = score(
      "figure a {\n  progression {\n    agent left ankle start 1000000000 {\n"
      "      direction 1 place middle forward proximal left hip movement\n    }\n  }\n}\n");
  expect_refused(dir, run_args(s), 1,
                 {"figure a, a progression instruction ends at", "--max-frames"});
}

TEST_F(Budget, ALateContactSignIsNamed) {
  const auto s = score(
      "figure a {\n  stream left wrist { null 1 }\n  contacts {\n    contact at 1000000000 {\n"
      "      person a surface from right wrist to right end of hand displacement 1/2 point 0 "
      "near\n      object \"the floor\" passive\n    }\n  }\n}\n");
  expect_refused(dir, run_args(s), 1, {"figure a, a contact sign ends at", "--max-frames"});
}

TEST_F(Budget, ManyTinyInstructionsTracedAreOverTheMemoryLimit) {
  // A trace keeps the message record of every cycle (without one the outputs stream and the
  // run's memory does not grow with its cycles).
  std::string nulls;
  for (int i = 0; i < 200'000; ++i) nulls += "null 1/999 ";
  const auto s = score(one_stream(nulls));
  expect_refused(
      dir, run_args(s, {"--trace", (dir / "t.json").string()}), 1,
      {"of memory", "figure a, stream left wrist has 200000 instructions", "--max-memory"});
}

TEST_F(Budget, TenThousandEmptyFiguresAreOverTheMemoryLimit) {
  std::string figures;
  for (int i = 0; i < 10'000; ++i) figures += "figure f" + std::to_string(i) + " { }\n";
  const auto s = score(figures);
  expect_refused(dir, run_args(s), 1, {"the score has 10000 figures", "--max-memory"});
}

TEST_F(Budget, AHugeFigureNameIsRefused) {
  const auto s =
      score("figure " + std::string(1'000'000, 'n') + " { stream left wrist { null 1 } }\n");
  expect_refused(dir, run_args(s), 1,
                 {"case.score:1:8: error: the figure name is too long",
                  "at most 256 characters, found 1000000 characters"});
}

TEST_F(Budget, TheOutputsHaveALimit) {
  const auto s = score(one_stream("null 1000"));
  expect_refused(dir, run_args(s, {"--max-output", "1M"}), 1,
                 {"the outputs would be about", "over the limit of 1 MiB",
                  "figure a, stream left wrist ends at 1000 time units", "--max-output"});
}

TEST_F(Budget, TheWalkTracedAtTheHighestRateIsOverTheMemoryLimit) {
  const std::string walk = (fs::path(LABANSIM_SOURCE_DIR) / "examples" / "walk.score").string();
  expect_refused(dir, run_args(walk, {"--rate", "10000", "--trace", (dir / "t.json").string()}), 1,
                 {"figure walker", "10000 frames per second (--rate)", "--max-memory"});
}

TEST_F(Budget, ANanRateIsRefused) {
  const auto s = score(one_stream("null 1"));
  expect_refused(dir, run_args(s, {"--rate", "nan"}), 2, {"--rate", "not a finite number"});
  expect_refused(dir, run_args(s, {"--rate", "inf"}), 2, {"--rate", "not a finite number"});
}

TEST_F(Budget, AnEndlessDeviceIsRefusedAtTheInputLimit) {
  expect_refused(dir, run_args("/dev/zero"), 1,
                 {"/dev/zero:1:8388609: error: the file is longer than the input limit of 8388608 bytes",
                  "--max-input"});
}

TEST_F(Budget, ALargeFileIsRefusedByItsSize) {
  const auto s = score("# " + std::string(5000, 'x') + "\n" + one_stream("null 1"));
  expect_refused(dir, run_args(s, {"--max-input", "4k"}), 1,
                 {"bytes long, over the input limit of 4096 bytes (raise it with --max-input"});
}

}  // namespace
}  // namespace labansim::hostile
