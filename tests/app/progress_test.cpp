// The progress bar of `labansim run`: drawn on stderr when asked (or on a terminal for a long
// run), never otherwise, and never in the outputs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/progress_bar.hpp"
#include "tests/app/cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using labansim::app::ProgressBar;
using labansim::app::ProgressMode;
using labansim::messages::Rational;

std::string stderr_of(const std::string& args, const fs::path& out) {
  fs::remove_all(out);
  const fs::path err = out.string() + ".stderr";
  const std::string cmd = std::string(LABANSIM_BINARY) + " " + args + " --out " + out.string() +
                          " >/dev/null 2>" + err.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(err, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kWalk = std::string(LABANSIM_SOURCE_DIR) + "/examples/walk.score";

TEST(ProgressBar, RendersTheFractionAndTheExactTime) {
  EXPECT_EQ(ProgressBar::render(0.5, Rational(1), Rational(2)),
            "[###############...............]  50%  t = 1 of 2");
  EXPECT_EQ(ProgressBar::render(1.0, Rational(7, 3), Rational(7, 3)),
            "[##############################] 100%  t = 7/3 of 7/3");
  EXPECT_EQ(ProgressBar::render(-1.0, Rational(0), Rational(2)),
            "[..............................]   0%  t = 0 of 2");
}

TEST(ProgressBar, NeverDrawsWhenOffOrNotATerminal) {
  std::ostringstream err;
  ProgressBar off(err, ProgressMode::never, true, Rational(2));
  off.update(Rational(1));
  off.finish();
  ProgressBar piped(err, ProgressMode::automatic, false, Rational(2));
  piped.update(Rational(1));
  piped.finish();
  EXPECT_EQ(err.str(), "");
}

TEST(ProgressBar, AlwaysEndsAtOneHundredPercent) {
  std::ostringstream err;
  ProgressBar bar(err, ProgressMode::always, false, Rational(2));
  bar.update(Rational(1, 25));
  bar.finish();
  EXPECT_NE(err.str().find("\r[##############################] 100%  t = 2 of 2\n"),
            std::string::npos)
      << err.str();
}

TEST(RunProgress, OnStderrOnlyWhenAskedAndTheOutputsAreUnchanged) {
  // Per process (fresh_dir): two suites running at once must not share the folders.
  const fs::path always_dir = labansim::test::fresh_dir("lp_always");
  const fs::path auto_dir = labansim::test::fresh_dir("lp_auto");
  const std::string always = stderr_of("run " + kWalk + " --progress always", always_dir);
  EXPECT_NE(always.find("100%  t = 2 of 2"), std::string::npos) << always;
  // stderr is a file here, so `auto` draws nothing.
  const std::string automatic = stderr_of("run " + kWalk, auto_dir);
  EXPECT_EQ(automatic.find('['), std::string::npos) << automatic;
  const std::string never =
      stderr_of("run " + kWalk + " --progress never", labansim::test::fresh_dir("lp_never"));
  EXPECT_EQ(never.find('['), std::string::npos) << never;
  for (const char* f : {"walk.frames.jsonl", "walk.bvh", "walk.report.txt"}) {
    std::ifstream a(always_dir / f, std::ios::binary), b(auto_dir / f, std::ios::binary);
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    EXPECT_EQ(sa.str(), sb.str()) << f;
  }
}

TEST(RunProgress, ABadModeIsRefused) {
  const std::string cmd =
      std::string(LABANSIM_BINARY) + " run " + kWalk + " --progress sometimes >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
