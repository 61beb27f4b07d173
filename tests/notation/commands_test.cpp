// `labansim check` and `labansim fmt` as a user runs them: exit codes, silence, atomic rewrite.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "test_files.hpp"
#include "tests/app/cli_support.hpp"

namespace labansim::notation {
namespace {

namespace fs = std::filesystem;

struct Run {
  int code = -1;
  std::string out;
  std::string err;
};

Run run(const std::string& args) {
  // Per process and call: two suites running at once must not share the files.
  static int calls = 0;
  static const fs::path dir = [] {
    const fs::path d = labansim::test::fresh_dir("cmd");
    fs::create_directories(d);
    return d;
  }();
  const std::string stem = "run_" + std::to_string(++calls);
  const fs::path out = dir / (stem + ".out");
  const fs::path err = dir / (stem + ".err");
  const std::string cmd =
      std::string(LABANSIM_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = testing::slurp(out);
  r.err = testing::slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

const std::string kSource = LABANSIM_SOURCE_DIR;

TEST(Commands, CheckIsSilentOnValidScores) {
  const auto r =
      run("check " + kSource + "/examples/walk.score " + kSource + "/examples/figure_2_9.score");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
}

TEST(Commands, CheckReportsInvalidScores) {
  const auto r = run("check " + kSource + "/tests/notation/bad/zero_null.score");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("zero_null.score:4:10: error: a null instruction lasts a positive time"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("^"), std::string::npos);
}

TEST(Commands, BadUsageExitsTwo) {
  EXPECT_EQ(run("check").code, 2);
  EXPECT_EQ(run("check --no-such-option x").code, 2);
  EXPECT_EQ(run("check /no/such/file.score").code, 2);
  EXPECT_EQ(run("fmt").code, 2);
}

TEST(Commands, FmtPrintsTheCanonicalText) {
  const auto r = run("fmt " + kSource + "/examples/walk.score");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind("seconds per time unit 1\n", 0), 0u);
  EXPECT_EQ(r.out.find('#'), std::string::npos);
}

TEST(Commands, FmtWritesNothingForInvalidScores) {
  const auto r = run("fmt " + kSource + "/tests/notation/bad/zero_null.score");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
}

TEST(Commands, FmtInPlaceRewritesAtomically) {
  const fs::path dir = labansim::test::fresh_dir("fmt");
  fs::create_directories(dir);
  const fs::path file = dir / "loose.score";
  { std::ofstream(file) << "figure a{stream left wrist{null 0.5 null 1/2}}"; }
  const auto r = run("fmt --in-place " + file.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(testing::slurp(file),
            "figure a {\n  stream left wrist {\n    null 1/2\n    null 1/2\n  }\n}\n");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u) << "a temporary file was left behind";

  { std::ofstream(file) << "# a comment\nfigure a{stream left wrist{null 1}}"; }
  const auto refused = run("fmt --in-place " + file.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_EQ(testing::slurp(file), "# a comment\nfigure a{stream left wrist{null 1}}");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace labansim::notation
