// Checks that text cannot reach (negative numbers, bad names, non-finite reals) on programs
// built in code, and diagnostics without a source map carrying their structural path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "notation/validator.hpp"

namespace labansim::notation {
namespace {

namespace m = labansim::messages;
using body::JointName;

m::Program one_stream(m::Instruction i, JointName joint = JointName::left_wrist) {
  m::Program p;
  m::FigureProgram f;
  f.name = "a";
  f.streams.push_back({joint, m::Stream{{m::Substream{{std::move(i)}}}}});
  p.figures.push_back(std::move(f));
  return p;
}

std::vector<std::string> messages_of(const Diagnostics& d) {
  std::vector<std::string> out;
  for (const auto& x : d.items()) out.push_back(x.message);
  return out;
}

TEST(Validator, ValidProgramHasNoDiagnostics) {
  m::DirectionSign d;
  d.proximal_joint = JointName::left_shoulder;
  EXPECT_TRUE(validate(one_stream(d)).empty());
}

TEST(Validator, DiagnosticsWithoutTextCarryTheirPath) {
  const auto d = validate(one_stream(m::NullInstruction{m::Rational(0)}));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.front().path, "/figure0/stream0/e0/i0/duration");
  EXPECT_EQ(d.front().position.line, 0);
}

TEST(Validator, NegativeNumbersFromCode) {
  m::RevolutionSign r;
  r.proximal_joint = JointName::left_elbow;
  r.amount.magnitude = m::Rational(-1, 2);
  EXPECT_EQ(messages_of(validate(one_stream(r))),
            std::vector<std::string>{"the number of revolutions cannot be negative"});

  m::Program p;
  m::FigureProgram f;
  f.name = "a";
  f.progression.instructions.push_back({JointName::left_ankle, m::Rational(-1), {}});
  m::ContactSign cs;
  cs.time = m::Rational(-1);
  cs.contacts.push_back({m::AuxiliaryObject{"floor"}, {}});
  cs.contacts.push_back({m::AuxiliaryObject{"wall"}, {}});
  f.contacts.signs.push_back(cs);
  p.figures.push_back(f);
  EXPECT_EQ(messages_of(validate(p)),
            (std::vector<std::string>{
                "a start time cannot be negative", "a contact time cannot be negative",
                "a contact sign needs a person who is not passive (§5.2.1: contact 1 is active)",
                "contact names an object that is not in the room"}));
}

TEST(Validator, NamesAndTextFromCode) {
  m::Program p;
  m::FigureProgram f;
  f.name = "two words";
  f.body_file = std::string("a\nb");
  p.figures.push_back(f);
  EXPECT_EQ(messages_of(validate(p)),
            (std::vector<std::string>{"a figure name is a word",
                                      "the body file name holds a control character"}));
}

TEST(Validator, NonFiniteShapeVector) {
  m::ShapeDescription s;
  s.proximal_joint = JointName::left_shoulder;
  s.path = {{0, 0, 0}, {std::numeric_limits<double>::infinity(), 0, 0}};
  EXPECT_EQ(messages_of(validate(one_stream(s))),
            std::vector<std::string>{"a shape vector is not finite"});
}

TEST(Validator, RootChangesWhichJointIsProximal) {
  m::DirectionSign d;
  d.proximal_joint = JointName::left_hip;
  auto p = one_stream(d, JointName::left_knee);
  EXPECT_TRUE(validate(p).empty());
  p.figures[0].root = JointName::left_ankle;
  EXPECT_EQ(
      messages_of(validate(p)),
      std::vector<std::string>{"the proximal joint does not lie between the joint and the root"});
  p.figures[0].streams[0].stream =
      m::Stream{{m::Substream{{m::DirectionSign{1, {}, JointName::left_ankle, {}, {}}}}}};
  EXPECT_TRUE(validate(p).empty());
}

TEST(Validator, WholeBodyAgentSkipsTheProximalCheck) {
  m::Program p;
  m::FigureProgram f;
  f.name = "a";
  m::DirectionSign d;
  d.proximal_joint = JointName::left_hip;
  m::RevolutionSign r;  // the whole body turns (it has no direction sign: rule 15)
  r.proximal_joint = JointName::left_hip;
  f.progression.instructions.push_back({m::WholeBody{}, 0, m::Concurrency{{m::Substream{{r}}}}});
  f.progression.instructions.push_back(
      {JointName::left_ankle, 0, m::Concurrency{{m::Substream{{d}}}}});
  p.figures.push_back(f);
  EXPECT_TRUE(validate(p).empty()) << validate(p).render();
}

}  // namespace
}  // namespace labansim::notation
