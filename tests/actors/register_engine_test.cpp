// The engine's pairs are ones §5.1's priorities accept: the scope of an instruction is its own
// register's, also when it generated others (guidance's facing), and a refused instruction is
// scoped outside its own joint. (Found by the ASan build, whose assertions are on: the guidance
// instruction reported the wrist as its own augmented scope joint.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "actors/register_engine.hpp"
#include "notation/score.hpp"

namespace labansim::actors {
namespace {

std::unique_ptr<ExecutionState> interpret_first(const std::string& stream_body,
                                                body::JointName processor) {
  const std::string text = "figure f {\n  stream left wrist {\n" + stream_body + "\n  }\n}\n";
  auto program = notation::read_score(text, "test.score");
  EXPECT_TRUE(program) << text;
  if (!program) return nullptr;
  const auto& sub =
      std::get<messages::Substream>(program.value().figures[0].streams[0].stream.elements[0]);
  static body::BodyDataBase db = body::BodyDataBase::standard();
  DirectBodyPort port(db);
  RegisterEngine engine({}, {});
  return engine.interpret(sub.instructions[0], processor, port);
}

TEST(RegisterEngine, GuidanceKeepsTheDirectionSignsScope) {
  auto s = interpret_first(
      "    direction 2 place middle forward proximal left shoulder position\n"
      "      intermediate delay 0 guidance surface from left wrist to left end of hand "
      "displacement 1/2 point 1/2",
      body::JointName::left_wrist);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->fixed_end(), body::JointName::left_shoulder);
  EXPECT_NE(s->augmented_scope_joint(), body::JointName::left_wrist);
  // Its place in the processor's §4.3 order is the direction position's, not the facing's.
  EXPECT_EQ(s->local_order(), 7);
}

// The hand's room orientation after each cycle of a direction sign of the left wrist,
// cycles of 1/4, with or without guidance by the back of the hand delayed by 3/8.
std::vector<body::Mat3> hand_crosses(bool guided) {
  const std::string modifier =
      guided
          ? "\n      intermediate delay 3/8 guidance surface from left wrist to left end of hand "
            "displacement 1/2 point 3/4"
          : "";
  const std::string text =
      "figure f {\n  stream left wrist {\n"
      "    direction 2 place middle forward proximal left shoulder position" +
      modifier + "\n  }\n}\n";
  auto program = notation::read_score(text, "test.score");
  EXPECT_TRUE(program) << text;
  if (!program) return {};
  const auto& sub =
      std::get<messages::Substream>(program.value().figures[0].streams[0].stream.elements[0]);
  body::BodyDataBase db = body::BodyDataBase::standard();
  DirectBodyPort port(db);
  RegisterEngine engine({}, {});
  auto state = engine.interpret(sub.instructions[0], body::JointName::left_wrist, port);
  EXPECT_TRUE(state);
  if (!state) return {};
  std::vector<body::Mat3> out;
  const messages::Rational interval(1, 4);
  std::vector<messages::InstructionEvent> events;
  for (int k = 0; k < 8; ++k) {
    state->step(interval, messages::Rational(2) - interval * k, port, events);
    out.push_back(port.cross(body::SegmentName::left_hand));
  }
  return out;
}

double angle_between(const body::Mat3& a, const body::Mat3& b) {
  const body::Mat3 r = glm::transpose(a) * b;
  return std::acos(std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0, -1.0, 1.0));
}

TEST(RegisterEngine, GuidanceBeginsAfterItsDelay) {
  // §2.2.1 intermediate joints = (delay; ... guidance): the generated facing (§4.1.1) runs over
  // half of what follows the delay: from 3/8 to 3/8 + (2 - 3/8) / 2 = 19/16, both inside cycles.
  // The hand's room orientation with guidance against the same sign without it:
  const auto plain = hand_crosses(false);
  const auto guided = hand_crosses(true);
  ASSERT_EQ(plain.size(), 8u);
  ASSERT_EQ(guided.size(), 8u);
  std::vector<double> apart;
  for (int k = 0; k < 8; ++k) apart.push_back(angle_between(plain[k], guided[k]));
  // After the first cycle (t = 1/4) nothing has turned the hand yet: the same matrices.
  double same = 0;
  for (int c = 0; c < 3; ++c) same = std::max(same, glm::length(plain[0][c] - guided[0][c]));
  EXPECT_LT(same, 1e-12);
  // By t = 1/2 it has turned (the part of the cycle after 3/8), and it keeps turning to 19/16.
  EXPECT_GT(apart[1], 0.1);
  EXPECT_GT(apart[2], apart[1] + 0.1);
  EXPECT_GT(apart[3], apart[2] + 0.1);
  // The cycle [1, 5/4] holds only the facing's last 3/16: less turning than the cycle before.
  EXPECT_GT(apart[4], apart[3]);
  EXPECT_LT(apart[4] - apart[3], apart[3] - apart[2]);
  // From t = 5/4 on only the arm's movement separates the two (a few milliradians per cycle).
  for (int k = 5; k < 8; ++k) EXPECT_LT(std::abs(apart[k] - apart[k - 1]), 0.02) << k;
}

TEST(RegisterEngine, AFacingIsScopedAtItsJointsParent) {
  // §4.1.3: a facing's fixed end is the processor's own joint; its pair is scoped one joint up
  // so that §5.1's trees hold the segment (found by the ASan build: a facing passed on to a
  // supporting ankle reached the paper policy scoped at the ankle itself).
  auto s = interpret_first(
      "    facing 1 surface from left wrist to left end of hand displacement 1/2 point 1/4 "
      "toward place middle forward",
      body::JointName::left_wrist);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->fixed_end(), body::JointName::left_wrist);
  EXPECT_EQ(s->augmented_scope_joint(), body::JointName::left_elbow);
  EXPECT_EQ(s->local_order(), 5);
}

TEST(RegisterEngine, ARefusedInstructionIsScopedAtItsJointsParent) {
  // A fixed end that is not proximal to the processor's joint cannot be executed (the
  // validator keeps it out of scores; a rerooted body can still meet it).
  auto s = interpret_first("    direction 2 place middle forward proximal left shoulder position",
                           body::JointName::right_wrist);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->augmented_scope_joint(), body::JointName::right_elbow);
  EXPECT_GE(s->local_order(), 1);
  EXPECT_LE(s->local_order(), 7);
}

}  // namespace
}  // namespace labansim::actors
