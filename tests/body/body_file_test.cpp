// Body files: overrides applied, bad files reported with file, line:col, JSON path and what
// was expected.
#include "body/body_file.hpp"

#include <gtest/gtest.h>

#include "body/data_base.hpp"

namespace labansim::body {
namespace {

Diagnostic only_error(std::string_view text) {
  auto r = parse_body_file(text, "b.json");
  EXPECT_FALSE(r) << "expected an error for: " << text;
  if (r) return {};
  EXPECT_EQ(r.error().size(), 1u) << r.error().render(text);
  return r.error().front();
}

TEST(BodyFile, OverridesDimensionsAndLimits) {
  const char* text = R"({
  "labansim_body": 1,
  "height": 1.6,
  "mass": 55,
  "segments": {
    "left_forearm": {"distance": 0.30, "mass": 1.5,
                     "stop": {"kind": "hinge", "flexion": 120},
                     "twist": {"positive_limit": 60, "negative_limit": -70}}
  },
  "joints": {"left_wrist": {"forbidden": [[0, 0, -2]]}}
})";
  auto r = parse_body_file(text, "b.json");
  ASSERT_TRUE(r) << r.error().render(text);
  const auto db = BodyDataBase::standard(r.value());
  EXPECT_NEAR(db.segment(SegmentName::left_forearm).distance, 0.30, 1e-12);
  EXPECT_NEAR(glm::length(db.position(JointName::left_wrist) - db.position(JointName::left_elbow)),
              0.30, 1e-12);
  EXPECT_NEAR(db.segment(SegmentName::left_forearm).mass, 1.5, 1e-12);
  EXPECT_NEAR(db.segment(SegmentName::left_forearm).stop.flexion_max, 120 * kDegree, 1e-12);
  EXPECT_NEAR(db.segment(SegmentName::left_forearm).twist.negative_limit, -70 * kDegree, 1e-12);
  EXPECT_NEAR(db.segment(SegmentName::right_forearm).distance, (0.630 - 0.485) * 1.6, 1e-9);
  EXPECT_NEAR(db.height(), 1.6, 1e-12);
  EXPECT_EQ(db.joint(JointName::left_wrist).location.forbidden.front(), Vec3(0, 0, -1));
  // Lengthened forearm: the body is still on the floor.
  EXPECT_NEAR(std::min(db.position(JointName::left_end_of_foot).z,
                       db.position(JointName::right_end_of_foot).z),
              0, 1e-9);
}

TEST(BodyFile, NotJson) {
  const auto d = only_error("{\n  \"labansim_body\": 1,\n  \"height\": ,\n}");
  EXPECT_EQ(d.message, "not valid JSON");
  EXPECT_EQ(d.position.line, 3);
  EXPECT_EQ(d.position.column, 13);
  EXPECT_EQ(d.expected, "'[', '{', or a literal");
  EXPECT_EQ(d.found, "','");
}

TEST(BodyFile, NotJsonSaysWhatWasExpected) {
  const auto d = only_error("{\"labansim_body\": 1, \"height\": 1..6}");
  EXPECT_EQ(d.message, "not valid JSON: invalid number");
  EXPECT_EQ(d.expected, "digit after '.'");
  EXPECT_EQ(d.found, "'1..'");
  const auto e = only_error("{\"labansim_body\": 1,\n \"height\": 1.6");
  EXPECT_EQ(e.message, "not valid JSON");
  EXPECT_EQ(e.expected, "'}'");
  EXPECT_EQ(e.found, "end of input");
}

TEST(BodyFile, MissingVersion) {
  const auto d = only_error("{\"height\": 1.7}");
  EXPECT_EQ(d.message, "missing field 'labansim_body'");
  EXPECT_EQ(d.position.line, 1);
  EXPECT_EQ(d.position.column, 1);
}

TEST(BodyFile, UnknownSegment) {
  const auto d = only_error("{\"labansim_body\": 1,\n \"segments\": {\"left_tail\": {}}}");
  EXPECT_EQ(d.message, "unknown segment 'left_tail'");
  EXPECT_EQ(d.path, "/segments/left_tail");
  EXPECT_EQ(d.position.line, 2);
  EXPECT_EQ(d.position.column, 15);
}

TEST(BodyFile, UnknownJoint) {
  const auto d =
      only_error("{\"labansim_body\": 1, \"joints\": {\"left_toe\": {\"forbidden\": []}}}");
  EXPECT_EQ(d.message, "unknown joint 'left_toe'");
  EXPECT_EQ(d.path, "/joints/left_toe");
  EXPECT_EQ(d.expected, "a joint name such as left_ankle");
}

TEST(BodyFile, NegativeLength) {
  const auto d =
      only_error("{\"labansim_body\": 1, \"segments\": {\"left_thigh\": {\"distance\": -0.4}}}");
  EXPECT_EQ(d.message, "'distance' is out of range");
  EXPECT_EQ(d.path, "/segments/left_thigh/distance");
  EXPECT_EQ(d.found, "-0.4");
  EXPECT_EQ(d.position.column, 62);
}

TEST(BodyFile, MissingStopField) {
  const auto d = only_error(
      "{\"labansim_body\": 1, \"segments\": {\"left_hand\": {\"stop\": {\"kind\": \"ball\", "
      "\"plus_x\": 10, \"minus_x\": 10, \"plus_y\": 10}}}}");
  EXPECT_EQ(d.message, "missing field 'minus_y'");
  EXPECT_EQ(d.path, "/segments/left_hand/stop");
}

TEST(BodyFile, WrongType) {
  const auto d = only_error("{\"labansim_body\": 1, \"mass\": \"heavy\"}");
  EXPECT_EQ(d.message, "'mass' must be a number");
  EXPECT_EQ(d.found, "a string \"heavy\"");
  EXPECT_EQ(d.position.column, 30);
}

TEST(BodyFile, UnknownField) {
  const auto d =
      only_error("{\"labansim_body\": 1, \"segments\": {\"left_hand\": {\"length\": 0.2}}}");
  EXPECT_EQ(d.message, "unknown field 'length'");
}

TEST(BodyFile, EveryErrorIsReported) {
  auto r = parse_body_file(
      "{\"labansim_body\": 2, \"height\": 9, \"segments\": {\"x\": 1, \"left_hand\": 3}}",
      "b.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().size(), 4u) << r.error().render();
  const std::string text = r.error().render();
  EXPECT_NE(text.find("b.json:1:"), std::string::npos);
}

TEST(BodyFile, MissingFileIsAnError) {
  auto r = read_body_file("/nonexistent/body.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().front().message, "cannot read the body file");
}

}  // namespace
}  // namespace labansim::body
