// frontends/led_*: the format as LINTEL reads it (fields, staves, columns, the start, timing),
// every error at its line:col, and every symbol compiled or listed with its reason.
#include <gtest/gtest.h>

#include "frontends/led_compile.hpp"
#include "frontends/led_reader.hpp"
#include "frontends/led_score.hpp"
#include "frontends_support.hpp"

namespace labansim::frontends {
namespace {

using messages::Rational;

const std::string kStaff =
    "Stav   0  96   12   1   1  756 B\n"
    "Stav   1 133   48   1   1  720 L\n"
    "Stav   2 170   12   1   1  756 B\n"
    "Bars   0  30   48   1 170    3 B\n"
    "Bars   1  30   96   1 170    3 L\n";

TEST(LedScore, ColumnsAreLintelsLcolx) {
  const std::string text = kStaff +
                           "Dirn  10 122  121   4  10   23 M\n"   // middle 127: left support
                           "Dirn   1 134  121   4  10   23 M\n"   // middle 139: right support
                           "Dirn   9 142  122   4  10   23 M\n"   // middle 147: column 2
                           "Dirn   1 158  122   4  10   23 L\n"   // middle 163: right leg gesture
                           "Dirn   3 170  144   4  10   23 M\n"   // middle 175: right arm
                           "Dirn   8  86  144   4  10   23 M\n";  // middle 91: left arm
  auto s = parse_led(text, "t.lbn");
  ASSERT_TRUE(s) << s.error().render(text);
  const auto& sym = s.value().symbols;
  ASSERT_EQ(sym.size(), 11u);
  EXPECT_EQ(sym[5].column, -1);
  EXPECT_EQ(sym[6].column, 1);
  EXPECT_EQ(sym[7].column, 2);
  EXPECT_EQ(sym[8].column, 3);
  EXPECT_EQ(sym[9].column, 4);
  EXPECT_EQ(sym[10].column, -4);
  EXPECT_EQ(s.value().double_bar_y, 96);
  EXPECT_EQ(s.value().start_y, 94);  // LINTEL's ystart: the double bar's y + 1 - 3
  EXPECT_EQ(sym[5].line, 6);
}

TEST(LedScore, StavesAreThreeLinesLeftToRightAndSymbolsGoToTheNearest) {
  const std::string text =
      "Stav   0 266   12   1   1  756 B\n"
      "Stav   1  96   12   1   1  756 B\n"
      "Stav   2 303   48   1   1  720 L\n"
      "Stav   3 170   12   1   1  756 B\n"
      "Stav   4 340   12   1   1  756 B\n"
      "Stav   5 133   48   1   1  720 L\n"
      "Bars   1  30   96   1 347    3 L\n"
      "Dirn  11 292  121   4  10   23 M\n";
  auto s = parse_led(text, "t.lbn");
  ASSERT_TRUE(s) << s.error().render(text);
  ASSERT_EQ(s.value().staves.size(), 2u);
  EXPECT_EQ(s.value().staves[0].centre, 133);
  EXPECT_EQ(s.value().staves[1].centre, 303);
  EXPECT_EQ(s.value().symbols.back().staff, 1);
  EXPECT_EQ(s.value().symbols.back().column, -1);
}

struct BadLine {
  std::string line;
  SourcePosition at;
  std::string says;
};

TEST(LedScore, EveryMalformedLineIsAnErrorAtItsPlace) {
  const std::vector<BadLine> cases = {
      {"Dirn  10 122  121   4  10", {6, 26}, "no HEIGHT field"},
      {"Dirn  10 122  121   4  10 23", {6, 29}, "no LEVEL field"},
      {"Dirn  10 122  121   4  10 23 Q", {6, 30}, "malformed LEVEL"},
      {"Dirn  10 1x2  121   4  10 23 M", {6, 10}, "malformed X field"},
      {"Dirx  10 122  121   4  10 23 M", {6, 1}, "unknown symbol menu"},
      {"Dirn  10 122  121   4  10 99999999999 M", {6, 27}, "malformed HEIGHT"},
      {"Dirn  10 922  121   4  10 23 M", {6, 1}, "stands in no column"},
  };
  for (const auto& c : cases) {
    const std::string text = kStaff + c.line + "\n";
    auto s = parse_led(text, "t.lbn");
    ASSERT_FALSE(s) << c.line;
    EXPECT_EQ(s.error().front().position, c.at) << c.line << "\n" << s.error().render(text);
    EXPECT_NE(s.error().front().message.find(c.says), std::string::npos) << s.error().render(text);
  }
}

TEST(LedScore, AScoreWithNoStaffOrNoStartIsAnError) {
  auto none = parse_led("Dirn  10 122  121   4  10   23 M\n", "t.lbn");
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().front().message.find("no staff"), std::string::npos);
  EXPECT_EQ(none.error().front().position, (SourcePosition{1, 1}));
  const std::string no_start =
      "Stav   0  96   12   1   1  756 B\nStav   1 133   48   1   1  720 L\n"
      "Stav   2 170   12   1   1  756 B\nDirn   3 170  144   4  10   23 M\n";
  auto s = parse_led(no_start, "t.lbn");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().front().message.find("no start"), std::string::npos);
}

TEST(LedRead, TheTempoGivesTheTimeUnit) {
  const std::string text = kStaff + "Dirn  10 122  121   4  10   23 M\n";
  Diagnostics w;
  auto p = read_led(text, "t.lbn", {}, w);
  ASSERT_TRUE(p);
  // LINTEL: 23 pixels a beat at 124 beats per minute.
  EXPECT_EQ(*p.value().settings.seconds_per_time_unit, Rational(60, 124 * 23));
  ReadOptions o;
  o.bpm = Rational(60);
  auto q = read_led(text, "t.lbn", o, w);
  ASSERT_TRUE(q);
  EXPECT_EQ(*q.value().settings.seconds_per_time_unit, Rational(1, 23));
  const auto& step = q.value().figures.front().progression.instructions.front();
  EXPECT_EQ(step.start, Rational(27));  // y 121 - ystart 94
  EXPECT_EQ(messages::duration_of(step.action.substreams.front().instructions.front()), Rational(23));
}

/// Every symbol of `text` is compiled or listed, and the listed ones are the warnings.
std::vector<bool> compile_accounting(const std::string& text, Diagnostics& warnings) {
  auto s = parse_led(text, "t.lbn");
  EXPECT_TRUE(s);
  if (!s) return {};
  led::Compiler c(s.value(), "t.lbn", Rational(1), warnings);
  c.run();
  return c.compiled();
}

TEST(LedRead, EverySymbolIsCompiledOrListedWithItsReason) {
  // Our own score in test1befclean.lbn's manner: bar numbers, contact bows with nothing at
  // their ends, area signs, a direction sign in column 2, turn signs with no pin, a tap.
  const std::string text = kStaff +
                           "Keys   1  18   98   2   5   12 L 1\n"
                           "Misc   1 150  112   4  40    8 B\n"
                           "Dirn  11 122  121   4  10   23 M\n"
                           "Dirn   9 142  122   4  10   23 M\n"
                           "Area   1 120  147   3  15   15 B\n"
                           "Bars   2  30  145   1 170    3 B\n"
                           "Rotn   2 134  144   4  10   23 M\n"
                           "Misc   5 110  121   4  10   23 B\n"
                           "Ways   1 180  150   3  10   10 B\n"
                           "Volm   7 170  170   1  10   10 B\n";  // a hold: compiled, no instruction
  Diagnostics w{1000};
  const auto compiled = compile_accounting(text, w);
  ASSERT_EQ(compiled.size(), 15u);
  int listed = 0;
  for (bool c : compiled) listed += c ? 0 : 1;
  EXPECT_EQ(listed, 7);  // Keys, Misc 1, Dirn col 2, Area, Rotn (no pin), Misc 5, Ways
  EXPECT_EQ(static_cast<int>(w.size()), listed);
  for (const auto& d : w.items()) {
    EXPECT_EQ(d.message.rfind("not compiled: ", 0), 0u) << d.message;
    EXPECT_GT(d.position.line, 5);
  }
  EXPECT_TRUE(compiled[7]);   // the support sign
  EXPECT_TRUE(compiled[10]);  // the bar line
  EXPECT_TRUE(compiled[14]);  // the hold
}

TEST(LedRead, OurExamplesCompileEverySymbol) {
  const auto files = fe_testing::files_in(fe_testing::led_examples(), ".lbn");
  ASSERT_GE(files.size(), 12u);
  for (const auto& name : files) {
    const std::string text = fe_testing::file_text(fe_testing::led_examples() / name);
    Diagnostics w{1000};
    const auto compiled = compile_accounting(text, w);
    int listed = 0;
    for (bool c : compiled) listed += c ? 0 : 1;
    // spot_turn.lbn's tap is the one sign our scores write that is not compiled.
    EXPECT_EQ(listed, name == "spot_turn.lbn" ? 1 : 0) << name << "\n" << w.render(text);
    EXPECT_EQ(static_cast<int>(w.size()), listed) << name;
    auto reading = read_program(name, text);
    EXPECT_TRUE(reading) << name;
  }
}

}  // namespace
}  // namespace labansim::frontends
