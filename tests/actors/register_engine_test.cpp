// The engine's pairs are ones §5.1's priorities accept: the scope of an instruction is its own
// register's, also when it generated others (guidance's facing), and a refused instruction is
// scoped outside its own joint. (Found by the ASan build, whose assertions are on: the guidance
// instruction reported the wrist as its own augmented scope joint.)
#include <gtest/gtest.h>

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
  EXPECT_GE(s->local_order(), 1);
  EXPECT_LE(s->local_order(), 7);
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
