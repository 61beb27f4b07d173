// frontends/json_tree: every value's offset, syntax errors with line:col, the depth bound.
#include <gtest/gtest.h>

#include "frontends/json_tree.hpp"

namespace labansim::frontends {
namespace {

TEST(JsonTree, EveryValueKnowsWhereItStarts) {
  const std::string text = "{\n  \"a\": [1, -2.5e1, \"x\\\"y\"],\n  \"b\": {\"c\": true, \"d\": null}\n}";
  auto r = parse_json(text, "t.json");
  ASSERT_TRUE(r) << r.error().render(text);
  const JsonValue& root = r.value();
  ASSERT_EQ(root.keys.size(), 2u);
  EXPECT_EQ(root.offset, 0u);
  EXPECT_EQ(root.key_offsets[0], text.find("\"a\""));
  const JsonValue& a = root.items[0];
  EXPECT_EQ(a.offset, text.find('['));
  ASSERT_EQ(a.items.size(), 3u);
  EXPECT_EQ(a.items[0].offset, text.find('1'));
  EXPECT_EQ(a.items[1].text, "-2.5e1");
  EXPECT_EQ(a.items[1].offset, text.find("-2.5e1"));
  EXPECT_EQ(a.items[2].text, "x\"y");
  EXPECT_EQ(a.items[2].offset, text.find("\"x"));
  const JsonValue& b = root.items[1];
  EXPECT_EQ(b.items[0].offset, text.find("true"));
  EXPECT_EQ(b.items[1].offset, text.find("null"));
  const LineIndex lines(text);
  EXPECT_EQ(lines.position(text.find("null")), (SourcePosition{3, 25}));
}

TEST(JsonTree, NumbersAtTheEndOfTheText) {
  auto r = parse_json("12", "t.json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r.value().text, "12");
  EXPECT_EQ(r.value().offset, 0u);
}

TEST(JsonTree, ASyntaxErrorHasItsLineAndColumn) {
  const std::string text = "{\n  \"a\": [1, 2,, 3]\n}";
  auto r = parse_json(text, "t.json");
  ASSERT_FALSE(r);
  ASSERT_EQ(r.error().size(), 1u);
  const Diagnostic& d = r.error().front();
  EXPECT_EQ(d.position, (SourcePosition{2, 14}));
  EXPECT_NE(d.message.find("malformed JSON"), std::string::npos) << d.message;
}

TEST(JsonTree, NestingIsBounded) {
  const std::string text = std::string(1000, '[') + std::string(1000, ']');
  auto r = parse_json(text, "t.json");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().front().message.find("deeper than 64"), std::string::npos);
  EXPECT_EQ(r.error().front().position, (SourcePosition{1, 65}));
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_TRUE(parse_json(ok, "t.json"));
}

}  // namespace
}  // namespace labansim::frontends
