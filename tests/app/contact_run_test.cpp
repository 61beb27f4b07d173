// `labansim run` on the contact examples (§5.2): the report lists the contacts made, maintained,
// broken and failed with times and distances; the frames list each frame's contacts; the
// outputs are the same bytes for 1, 2 and 4 threads.
#include <gtest/gtest.h>

#include "tests/app/cli_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) { return labansim::test::run_labansim(args); }
using labansim::test::slurp;
fs::path fresh_dir(const std::string& name) { return labansim::test::fresh_dir("contact_" + name); }

const std::string kExamples = std::string(LABANSIM_SOURCE_DIR) + "/examples/";

TEST(ContactRun, HandClapReportAndFrames) {
  const fs::path out = fresh_dir("clap");
  ASSERT_EQ(run("run " + kExamples + "hand_clap.score --out " + out.string()), 0);
  const std::string report = slurp(out / "hand_clap.report.txt");
  EXPECT_NE(report.find("2           dancer  contact    made: dancer right_hand with dancer "
                        "left_hand, distance "),
            std::string::npos)
      << report.substr(report.size() > 3000 ? report.size() - 3000 : 0);
  const std::string frames = slurp(out / "hand_clap.frames.jsonl");
  // The frame at time 2 (the last) lists the contact; the first lists none.
  const auto last = frames.rfind("{\"t\":");
  EXPECT_NE(frames.find("\"contacts\":[\"dancer right_hand - dancer left_hand\"]", last),
            std::string::npos);
  EXPECT_NE(frames.substr(0, frames.find('\n')).find("\"contacts\":[]"), std::string::npos);
}

TEST(ContactRun, BarreTableAndTwoFiguresSameBytesForAnyThreads) {
  std::string golden[2];
  for (int threads : {1, 2, 4}) {
    const fs::path out = fresh_dir("barre" + std::to_string(threads));
    ASSERT_EQ(run("run " + kExamples + "contact_barre.score --threads " + std::to_string(threads) +
                  " --out " + out.string()),
              0);
    const std::string report = slurp(out / "contact_barre.report.txt");
    const std::string frames = slurp(out / "contact_barre.frames.jsonl");
    if (threads == 1) {
      golden[0] = report;
      golden[1] = frames;
      EXPECT_NE(report.find("made: anna right_hand with the barre"), std::string::npos);
      EXPECT_NE(report.find("maintained: anna right_hand with the barre"), std::string::npos);
      EXPECT_NE(report.find("made: anna left_hand with ben right_hand"), std::string::npos);
      EXPECT_NE(report.find("made: ben left_hand with table"), std::string::npos);
    } else {
      EXPECT_EQ(report, golden[0]) << threads;
      EXPECT_EQ(frames, golden[1]) << threads;
    }
  }
}

}  // namespace
