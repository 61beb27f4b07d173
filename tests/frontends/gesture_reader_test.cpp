// frontends/gesture_reader: the suite's structure, directions, levels and times; every error
// with its JSON pointer and line:col; the suite's own irregular times repaired with a warning.
#include <gtest/gtest.h>

#include "frontends/gesture_reader.hpp"
#include "frontends/read_program.hpp"

namespace labansim::frontends {
namespace {

std::string keyframe(const std::string& name, const std::string& time,
                     const std::string& right_elbow = "[\"Place\", \"Low\"]",
                     const std::string& extra = "") {
  return "    \"" + name + "\": {\n" +
         (time.empty() ? "" : "      \"start time\": [\"" + time + "\"],\n") +
         "      \"duration\": [\"0\"],\n"
         "      \"head\": [\"Forward\", \"Normal\"],\n"
         "      \"right elbow\": " + right_elbow + ",\n"
         "      \"right wrist\": [\"Place\", \"Low\"],\n"
         "      \"left elbow\": [\"Place\", \"Low\"],\n"
         "      \"left wrist\": [\"Place\", \"Low\"]" + extra + "\n"
         "    }";
}

std::string gesture(const std::vector<std::string>& frames) {
  std::string out = "{\n  \"g\": {\n";
  for (std::size_t i = 0; i < frames.size(); ++i) out += frames[i] + (i + 1 < frames.size() ? ",\n" : "\n");
  return out + "  }\n}\n";
}

TEST(GestureReader, ReadsTheSuitesFormat) {
  const std::string text = gesture({keyframe("Position0", "1"),
                                    keyframe("Position1", "500", "[\"Right Forward\", \"High\"]",
                                             ",\n      \"rotation\": [\"ToLeft\", \"45\"]")});
  Diagnostics w;
  auto g = read_gesture(text, "g.json", w);
  ASSERT_TRUE(g) << g.error().render(text);
  ASSERT_EQ(g.value().keyframes.size(), 2u);
  EXPECT_EQ(g.value().keyframes[1].time, messages::Rational(500));
  const auto& s = g.value().keyframes[1].signs[static_cast<std::size_t>(SuiteLimb::right_elbow)];
  EXPECT_EQ(s.direction, SuiteDirection::right_forward);
  EXPECT_EQ(s.level, SuiteLevel::high);
  EXPECT_EQ(*g.value().keyframes[1].rotation, messages::Rational(-45));  // to the left
  EXPECT_TRUE(w.empty());
  const SuiteAngles a = suite_angles(s);
  EXPECT_EQ(a.theta, 45);
  EXPECT_EQ(a.phi, -45);
}

struct Bad {
  std::string text;
  std::string pointer;
  std::string says;
};

TEST(GestureReader, EveryErrorHasItsPointerAndPosition) {
  const std::vector<Bad> cases = {
      {gesture({keyframe("Position0", "1", "[\"Forwards\", \"Low\"]")}),
       "/g/Position0/right elbow/0", "unknown direction"},
      {gesture({keyframe("Position0", "1", "[\"Forward\", \"Medium\"]")}),
       "/g/Position0/right elbow/1", "unknown level"},
      {gesture({keyframe("Position0", "1"), keyframe("Position1", "1500"), keyframe("Position2", "500")}),
       "/g/Position2/start time", "not later than the previous"},
      {gesture({keyframe("Position0", "1", "\"Forward\"")}), "/g/Position0/right elbow",
       "[direction, level]"},
      {gesture({keyframe("Position0", "soon")}), "/g/Position0/start time/0", "not a decimal"},
      {"{\"g\": []}", "/g", "object of keyframes"},
      {"[1, 2]", "/", "one gesture"},
  };
  for (const auto& c : cases) {
    Diagnostics w;
    auto g = read_gesture(c.text, "g.json", w);
    ASSERT_FALSE(g) << c.text;
    const Diagnostic& d = g.error().front();
    EXPECT_EQ(d.path, c.pointer) << g.error().render(c.text);
    EXPECT_NE(d.message.find(c.says), std::string::npos) << g.error().render(c.text);
    EXPECT_GT(d.position.line, 0);
  }
  // A missing field is at its keyframe's object.
  std::string missing = gesture({keyframe("Position0", "1")});
  missing.replace(missing.find("      \"head\": [\"Forward\", \"Normal\"],\n"), 37, "");
  Diagnostics w;
  auto g = read_gesture(missing, "g.json", w);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().front().message.find("no 'head'"), std::string::npos);
  EXPECT_EQ(g.error().front().position, (SourcePosition{3, 18}));
}

TEST(GestureReader, MalformedJsonIsAnErrorAtItsLineAndColumn) {
  const std::string text = "{\n  \"g\": {\n    \"Position0\": {\"start time\": [\"1\"],,}\n  }\n}\n";
  Diagnostics w;
  auto g = read_gesture(text, "g.json", w);
  ASSERT_FALSE(g);
  EXPECT_EQ(g.error().front().position, (SourcePosition{3, 39}));
  EXPECT_NE(g.error().front().message.find("malformed JSON"), std::string::npos);
}

TEST(GestureReader, TheSuitesIrregularTimesAreRepairedWithAWarning) {
  // As in the library: a negative time between two keyframes (open two arms), a missing one
  // at the end (wave happily), an earlier one after the keyframe marked last (theme head down
  // end), and 'Place Normal'.
  std::string last = keyframe("Position3", "200");
  last.replace(last.find("\"duration\": [\"0\"]"), 17, "\"duration\": [\"-1\"]");
  std::string ended = keyframe("Position2", "1500");
  ended.replace(ended.find("\"duration\": [\"0\"]"), 17, "\"duration\": [\"-1\"]");
  const std::string text =
      gesture({keyframe("Position0", "1"), keyframe("Position1", "-500", "[\"Place\", \"Normal\"]"),
               ended, last, keyframe("Position4", "")});
  Diagnostics w;
  auto g = read_gesture(text, "g.json", w);
  ASSERT_TRUE(g) << g.error().render(text);
  const auto& k = g.value().keyframes;
  ASSERT_EQ(k.size(), 4u);  // Position3 is not played
  EXPECT_EQ(k[1].time, messages::Rational(1501, 2));  // midway between 1 and 1500
  EXPECT_EQ(k[2].time, messages::Rational(1500));
  EXPECT_EQ(k[3].key, "Position4");
  EXPECT_EQ(k[3].time, messages::Rational(4499, 2));  // one interval (749.5) after the last
  ASSERT_EQ(w.size(), 4u) << w.render(text);
  EXPECT_NE(w.items()[0].message.find("Place Normal"), std::string::npos);
  EXPECT_NE(w.items()[1].message.find("negative start time"), std::string::npos);
  EXPECT_NE(w.items()[2].message.find("not played"), std::string::npos);
  EXPECT_NE(w.items()[3].message.find("no start time"), std::string::npos);
}

TEST(GestureReader, AFileTooLargeIsRefusedAtTheLimit) {
  const std::string text(kMaxFileBytes + 10, ' ');
  auto r = read_program("big.json", text);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().front().message.find("more than the 8388608 bytes"), std::string::npos);
  EXPECT_EQ(r.error().front().position, (SourcePosition{1, static_cast<int>(kMaxFileBytes) + 1}));
}

TEST(GestureReader, ANameTooLongForAFigureIsAnErrorAtTheName) {
  // The name becomes the figure's (figure_name), which the validator bounds: 256 characters
  // read, 257 refused at the name's key, not left to the validator (which has no position).
  std::string text = gesture({keyframe("Position0", "1")});
  const std::string at_limit = text.replace(text.find("\"g\""), 3, "\"" + std::string(256, 'g') + "\"");
  EXPECT_TRUE(read_program("g.json", at_limit)) << "a 256-character name is a figure name";
  std::string over = at_limit;
  over.insert(over.find('g'), "g");
  auto r = read_program("g.json", over);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().front().message.find("too long for a figure name"), std::string::npos)
      << r.error().render(over);
  EXPECT_EQ(r.error().front().position, (SourcePosition{2, 3}));
}

}  // namespace
}  // namespace labansim::frontends
