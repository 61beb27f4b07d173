// Issue 23, "No silent success": what is not a score is never a successful empty run. A file
// with no figure (empty, comments only, a truncation inside the header comment) is an error
// for `run` and a warning for `check` (exit 1 under --strict); lone CR line ends are line
// ends; a directory is an error.
#include <string>

#include "hostile_support.hpp"

namespace labansim::hostile {
namespace {

struct Silent : CaseFolder {};

TEST_F(Silent, AFileWithNoFigureIsAnErrorForRun) {
  for (const std::string& text :
       {std::string(), std::string("# a comment\n# and one more\n"), std::string("\n\n   \t\n")}) {
    const auto s = score(text);
    expect_refused(dir, run_args(s), 1,
                   {"case.score: error: the file has no figure: nothing to simulate"});
  }
}

TEST_F(Silent, AWalkCutInsideItsHeaderCommentIsAnError) {
  const std::string walk = [] {
    std::ifstream in(fs::path(LABANSIM_SOURCE_DIR) / "examples" / "walk.score");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  for (std::size_t cut : {1, 40, 120, 200}) {
    ASSERT_EQ(walk.substr(0, cut).find("figure"), std::string::npos) << cut;
    expect_refused(dir, run_args(score(walk.substr(0, cut))), 1, {"the file has no figure"});
  }
}

TEST_F(Silent, EveryExampleCutInsideItsHeaderIsAnError) {
  int cuts = 0;
  for (const auto& e : fs::directory_iterator(fs::path(LABANSIM_SOURCE_DIR) / "examples")) {
    if (e.path().extension() != ".score") continue;
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    // The cut: half-way through what comes before the first figure or setting.
    std::size_t header = 0;
    while (header < text.size() && (text[header] == '#' || text[header] == '\n')) {
      const auto nl = text.find('\n', header);
      if (nl == std::string::npos) break;
      header = nl + 1;
    }
    if (header < 2) continue;
    write(dir / "cut.score", text.substr(0, header / 2));
    const Outcome o = run({"run", (dir / "cut.score").string(), "--out", (dir / "out").string()});
    EXPECT_EQ(o.exit_code, 1) << e.path() << "\n" << o.err;
    EXPECT_NE(o.err.find("the file has no figure"), std::string::npos) << e.path() << "\n" << o.err;
    ++cuts;
  }
  EXPECT_GE(cuts, 40);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(Silent, AFileWithNoFigureIsAWarningForCheck) {
  const auto s = score("# nothing but a comment\n");
  const Outcome plain =
      expect_refused(dir, {"check", s}, 0, {"case.score: warning: the file has no figure"});
  (void)plain;
  expect_refused(dir, {"check", "--strict", s}, 1, {"warning: the file has no figure"});
  const auto good = score(one_stream("null 1"), "good.score");
  const Outcome strict_good = run({"check", "--strict", good});
  EXPECT_EQ(strict_good.exit_code, 0) << strict_good.err;
  EXPECT_EQ(strict_good.err, "");
}

TEST_F(Silent, LoneCarriageReturnsEndLines) {
  const auto s = score(
      "# a score saved with old Mac line ends\rfigure a {\r  stream left wrist { null 1 }\r}\r");
  const Outcome o = run(run_args(s));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("case.score:1:39: warning: the file ends lines with a lone CR"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("26 frames, 1 figure(s)"), std::string::npos) << o.err;
  // An error on the third line is reported there.
  const auto bad = score("figure a {\r  stream left wrist {\r    null -1\r  }\r}\r", "bad.score");
  expect_refused(dir, {"run", bad, "--out", (dir / "out2").string()}, 1, {"bad.score:3:10: error"});
}

TEST_F(Silent, ADirectoryIsAnError) {
  fs::create_directories(dir / "folder.score");
  expect_refused(dir, run_args((dir / "folder.score").string()), 2,
                 {"folder.score: error: is a directory, not a file"});
  expect_refused(dir, {"check", (dir / "folder.score").string()}, 2, {"is a directory"});
}

}  // namespace
}  // namespace labansim::hostile
