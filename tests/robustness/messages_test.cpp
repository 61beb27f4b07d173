// Issue 23, "Clear messages": every I/O failure gives its reason (errno's), an error's excerpt
// is clipped to about 120 columns around the caret, a UTF-8 byte-order mark is named and
// skipped.
#include <string>

#include "hostile_support.hpp"

namespace labansim::hostile {
namespace {

struct Messages : CaseFolder {};

TEST_F(Messages, AMissingFileGivesTheReason) {
  const std::string missing = (dir / "nosuch.score").string();
  expect_refused(dir, run_args(missing), 2,
                 {"nosuch.score: error: cannot open the file: No such file or directory"});
  for (const char* command : {"check", "fmt", "convert"})
    expect_refused(dir, {command, missing}, 2, {"cannot open the file: No such file or directory"});
}

TEST_F(Messages, ASymlinkLoopGivesTheReason) {
  fs::create_symlink(dir / "loop_b.score", dir / "loop_a.score");
  fs::create_symlink(dir / "loop_a.score", dir / "loop_b.score");
  expect_refused(dir, run_args((dir / "loop_a.score").string()), 2,
                 {"cannot open the file: Too many levels of symbolic links"});
}

TEST_F(Messages, AnUnwritableOutputGivesTheReason) {
  const auto s = score(one_stream("null 1"));
  expect_refused(dir, {"run", s, "--out", "/proc/labansim-no-such-folder"}, 2,
                 {"/proc/labansim-no-such-folder: error: cannot create the output folder: "});
  expect_refused(dir, {"run", s, "--out", (dir / "out").string(), "--frames", "/proc/version"}, 2,
                 {"/proc/version: error: cannot create a file beside it: "});
}

TEST_F(Messages, TheExcerptOfAHugeLineIsClipped) {
  const std::string name(1'000'000, 'a');
  const auto s = score("figure " + name + " { } !\n");
  const Outcome o = expect_refused(dir, run_args(s), 1, {"case.score:1:1000013: error"});
  EXPECT_LT(o.err.size(), 2000u) << "the excerpt echoes the line";
  std::istringstream lines(o.err);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  ", 0) != 0) continue;  // the excerpt and caret lines are indented
    EXPECT_LE(line.size(), 2 + 120 + 6u) << line.substr(0, 200);
  }
  // The caret stands under the '!' of the excerpt.
  const auto bang = o.err.find("{ } !\n");
  ASSERT_NE(bang, std::string::npos) << o.err;
  const auto line_start = o.err.rfind('\n', bang) + 1;
  const auto caret_line = o.err.substr(bang + 6, o.err.find('\n', bang + 6) - bang - 6);
  EXPECT_EQ(caret_line.find('^'), bang + 4 - line_start) << o.err;
}

TEST_F(Messages, AByteOrderMarkIsNamedAndSkipped) {
  const auto s = score("\xEF\xBB\xBF" + one_stream("null 1"));
  const Outcome o = run(run_args(s));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("case.score:1:1: warning: the file begins with a UTF-8 byte-order mark "
                       "(EF BB BF), skipped"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find("0xef"), std::string::npos) << o.err;
  // An error after the mark is found where it is.
  const auto bad = score(
      "\xEF\xBB\xBF"
      "figure a {\n  stream left wrist { null -1 }\n}\n",
      "bad.score");
  expect_refused(dir, {"check", bad}, 1, {"byte-order mark", "bad.score:2:"});
}

}  // namespace
}  // namespace labansim::hostile
