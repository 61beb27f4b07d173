// §6 the progression processor dispatching instructions to the joint processors, through the
// whole network: the swing of the walk's right foot (§2.4, §6.1 "the direction instructions
// passed on to the ankle processors"), a facing sign of a support joint passed on
// (examples/support_facing.score), the revolution signs a whole-body revolution introduces to
// the supports (examples/turn.score); and the pure functions behind them.
#include <gtest/gtest.h>

#include <cmath>

#include "progression/dispatch.hpp"
#include "progression/progression_processor.hpp"
#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using testing::foot_yaw;

using body::JointName;
using body::SegmentName;
using messages::Rational;

using testing::at;

// The yaw of a foot (degrees): the direction from its ankle to its end, on the floor.
using testing::pose_at;

std::vector<actors::RecordEntry> dispatches_to(const network::FigureResult& f, JointName j) {
  std::vector<actors::RecordEntry> out;
  for (const auto& e : f.record.entries()) {
    if (e.type == "Dispatch" && e.to == messages::processor_actor(j)) out.push_back(e);
  }
  return out;
}

const network::SimulationResult& walk() {
  static const auto r = testing::run_program(testing::read_example("walk.score"));
  return r;
}

TEST(Dispatch, TheSwingGoesToTheAnkleProcessorInAdvanceThroughTheMonitor) {
  const auto& f = walk().figures[0];
  const auto ankle = dispatches_to(f, JointName::right_ankle);
  ASSERT_EQ(ankle.size(), 1u);
  EXPECT_EQ(ankle[0].from, messages::kMonitor);  // never directly
  EXPECT_NE(ankle[0].payload.find("\"start\":\"1/2\""), std::string::npos) << ankle[0].payload;
  EXPECT_NE(ankle[0].payload.find("\"instruction\":{\"DirectionSign\":{\"duration\":\"1/2\""), std::string::npos);
  EXPECT_LT(ankle[0].time, Rational(1, 2));  // sent before its start: at 0, with the contacts
  EXPECT_TRUE(ankle[0].receipt_order.has_value());
  // The foot's orientation goes with it to the end-of-foot processor; the freed left foot's
  // swing (lift-off 3/2) is dispatched when the right foot's sign begins, at 1.
  EXPECT_EQ(dispatches_to(f, JointName::right_end_of_foot).size(), 2u);
  const auto left = dispatches_to(f, JointName::left_ankle);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].time, Rational(1));
  EXPECT_NE(left[0].payload.find("\"start\":\"3/2\""), std::string::npos);
  // The progression processor's report that carried it precedes it in the record.
  bool reported = false;
  for (const auto& e : f.record.entries()) {
    if (e.sequence >= ankle[0].sequence) break;
    if (e.type != "ProgressReport") continue;
    // Its dispatches: three objects, each beginning with its processor.
    const auto at = e.payload.find("\"dispatches\":[");
    std::size_t n = 0;
    for (auto k = e.payload.find("{\"processor\":", at); at != std::string::npos &&
                                                         k != std::string::npos;
         k = e.payload.find("{\"processor\":", k + 1))
      ++n;
    if (n == 3) reported = true;
  }
  EXPECT_TRUE(reported);
}

TEST(Dispatch, TheAnkleProcessorStartsItExactlyAtTheDispatchedTimeAndLandsAtHeelStrike) {
  const auto& f = walk().figures[0];
  std::optional<Rational> started, finished;
  for (const auto& e : f.events) {
    // The right ankle processor's own events (the progression processor reports its
    // instructions under their agents too, without a detail).
    if (e.event.processor != JointName::right_ankle || e.event.instruction != "direction 1/2")
      continue;
    if (e.event.kind == messages::InstructionEvent::Kind::started) {
      EXPECT_EQ(e.event.detail, "dispatched by the progression processor");
      started = e.time;
    }
    if (e.event.kind == messages::InstructionEvent::Kind::finished) finished = e.time;
  }
  ASSERT_TRUE(started && finished);
  EXPECT_EQ(*started, Rational(1, 2));
  EXPECT_EQ(*finished, Rational(1));
  // Its last cycle puts the ankle where the planted foot then stays (within a micrometre of the
  // next frames), flat: the heel strikes at 1.
  const body::Vec3 landed = at(pose_at(f, Rational(1)), JointName::right_ankle);
  EXPECT_LT(glm::length(at(pose_at(f, Rational(26, 25)), JointName::right_ankle) - landed), 1e-3);
  EXPECT_NEAR(landed.z, at(pose_at(f, Rational(2)), JointName::right_ankle).z, 1e-3);
  // It looks like a step: the foot leaves the floor and clears it on the way.
  EXPECT_GT(at(pose_at(f, Rational(19, 25)), JointName::right_ankle).z, landed.z + 0.03);
  for (const auto& p : f.poses) {
    if (p.time <= Rational(1, 2) || p.time >= Rational(1)) continue;
    const testing::PoseGeometry g{f.standard, p};
    for (std::size_t k = 0; k < g.spheres(SegmentName::right_foot); ++k) {
      EXPECT_GT(g.sphere(SegmentName::right_foot, k).z - g.radius(SegmentName::right_foot, k), 0.0)
          << testing::to_double(p.time);
    }
    EXPECT_TRUE(std::none_of(p.support_points.begin(), p.support_points.end(),
                             [](const auto& s) { return s.joint == JointName::right_ankle; }));
  }
}

TEST(Dispatch, AFacingSignOfASupportJointTurnsThatFoot) {
  const auto r = testing::run_program(testing::read_example("support_facing.score"));
  const auto& f = r.figures[0];
  const auto facing = dispatches_to(f, JointName::right_ankle);
  ASSERT_EQ(facing.size(), 1u);
  EXPECT_NE(facing[0].payload.find("\"instruction\":{\"FacingSign\":{\"duration\":\"1\""), std::string::npos);
  EXPECT_NE(facing[0].payload.find("\"start\":\"0\""), std::string::npos);
  const auto& first = f.poses.front();
  const auto& end = f.poses.back();
  EXPECT_NEAR(foot_yaw(first, JointName::right_ankle, JointName::right_end_of_foot), 0.0, 1e-6);
  // Its outer side (-Y) faces right-backward: the toes turn out 45° (clockwise), evenly over
  // the sign's unit.
  EXPECT_NEAR(foot_yaw(end, JointName::right_ankle, JointName::right_end_of_foot), -45.0, 1.0);
  EXPECT_NEAR(
      foot_yaw(pose_at(f, Rational(13, 25)), JointName::right_ankle, JointName::right_end_of_foot),
      -45.0 * 13 / 25, 1.0);
  // On the floor, about the ankle: the ankle stays, the foot stays flat; the left foot does not
  // move.
  EXPECT_LT(glm::length(at(end, JointName::right_ankle) - at(first, JointName::right_ankle)), 1e-3);
  EXPECT_NEAR(at(end, JointName::right_end_of_foot).z, at(first, JointName::right_end_of_foot).z,
              1e-3);
  EXPECT_LT(
      glm::length(at(end, JointName::left_end_of_foot) - at(first, JointName::left_end_of_foot)),
      1e-3);
  EXPECT_NEAR(foot_yaw(end, JointName::left_ankle, JointName::left_end_of_foot), 0.0, 0.1);
}

TEST(Dispatch, AWholeBodyRevolutionIntroducesRevolutionSignsToTheSupports) {
  const auto r = testing::run_program(testing::read_example("turn.score"));
  const auto& f = r.figures[0];
  for (JointName a : {JointName::left_ankle, JointName::right_ankle}) {
    const auto d = dispatches_to(f, a);
    ASSERT_EQ(d.size(), 1u) << body::name(a);
    EXPECT_NE(d[0].payload.find("\"instruction\":{\"RevolutionSign\":{\"duration\":\"2\""), std::string::npos);
    EXPECT_NE(d[0].payload.find("\"start\":\"0\""), std::string::npos);
  }
  // Each foot turns a quarter clockwise with the body, half of it by 1, each about its ankle.
  const auto& first = f.poses.front();
  const auto& end = f.poses.back();
  const std::pair<JointName, JointName> feet[] = {
      {JointName::left_ankle, JointName::left_end_of_foot},
      {JointName::right_ankle, JointName::right_end_of_foot}};
  for (const auto& [ankle, toe] : feet) {
    EXPECT_NEAR(foot_yaw(pose_at(f, Rational(1)), ankle, toe), -45.0, 2.0) << body::name(ankle);
    EXPECT_NEAR(foot_yaw(end, ankle, toe), -90.0, 1.0) << body::name(ankle);
    EXPECT_LT(glm::length(at(end, ankle) - at(first, ankle)), 5e-3) << body::name(ankle);
    EXPECT_NEAR(at(end, toe).z, at(first, toe).z, 1e-3) << body::name(ankle);
  }
}

TEST(Dispatch, RevolutionsAreIntroducedOnlyWhereNoneExists) {
  messages::RevolutionSign turn;
  turn.duration = Rational(2);
  turn.axis = messages::DirectionDescription{messages::CoordinateTriple{
      messages::Horizontal::place, messages::Level::high, messages::Sagittal::place}};
  turn.amount = {messages::RevolutionSense::clockwise, Rational(1, 4),
                 messages::RevolutionOrigin::current};
  messages::ProgressionStream stream;
  stream.instructions.push_back({messages::WholeBody{}, Rational(0), {{{{turn}}}}});
  auto own = turn;
  own.duration = Rational(1);
  own.proximal_joint = JointName::right_knee;
  stream.instructions.push_back({JointName::right_ankle, Rational(1), {{{{own}}}}});
  const auto out = progression::passed_on(stream, {JointName::left_ankle, JointName::right_ankle});
  // The right ankle has a revolution of its own during the turn: only the left gets one.
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].dispatch.processor, JointName::left_ankle);
  EXPECT_EQ(out[0].dispatch.start, Rational(0));
  const auto& r = std::get<messages::RevolutionSign>(out[0].dispatch.instruction);
  EXPECT_EQ(r.amount, turn.amount);
  EXPECT_EQ(r.duration, Rational(2));
  EXPECT_EQ(r.proximal_joint, JointName::left_hip);
  EXPECT_TRUE(std::holds_alternative<messages::WholeBody>(out[0].agent));
  // Starting after the right ankle's own has ended, both get one.
  stream.instructions[0].start = Rational(2);
  EXPECT_EQ(progression::passed_on(stream, {JointName::left_ankle, JointName::right_ankle}).size(),
            2u);
}

TEST(Dispatch, TheDirectionToAPointNamesThatPoint) {
  const double full = 0.85, minimum = 0.25;
  const messages::Surface back{
      {JointName::right_hip, JointName::right_ankle}, Rational(1, 2), Rational(1, 2)};
  for (const body::Vec3 v : {body::Vec3(0.2, -0.01, -0.8), body::Vec3(-0.3, 0.05, -0.7),
                             body::Vec3(0.0, 0.0, -0.845), body::Vec3(0.3, 0.2, -0.4)}) {
    const auto d = progression::direction_to(v, full, minimum, back);
    for (auto convention :
         {messages::CoordinateConvention::cube, messages::CoordinateConvention::sphere}) {
      const body::Vec3 p = progression::point_named(d, full, minimum, convention);
      EXPECT_LT(glm::length(p - v), 1e-6) << v.x << " " << v.y << " " << v.z;
    }
  }
}

}  // namespace
}  // namespace labansim

namespace labansim {
namespace {

TEST(Dispatch, AloneTheProgressionProcessorKeepsTheOriginalAndWhatItDispatched) {
  const auto program = testing::read_example("walk.score");
  progression::ProgressionProcessor p(program.figures[0].progression);
  auto db = body::BodyDataBase::standard();
  actors::DirectBodyPort port(db);
  const auto start =
      std::get<messages::ProgressReport>(p.handle(messages::ProgressionStart{}, port));
  EXPECT_TRUE(start.dispatches.empty());  // nothing of the walk starts at 0 for a joint processor
  p.handle(messages::BeginCycle{Rational(0), Rational(0)}, port);
  const auto first = std::get<messages::ProgressReport>(
      p.handle(messages::Progress{Rational(0), Rational(1, 10)}, port));
  // At 0, in advance: the right swing, to the ankle (1/2 from 1/2) and the end of the foot
  // (1/8 from 1/2, then 3/8 from 5/8).
  ASSERT_EQ(first.dispatches.size(), 3u);
  EXPECT_EQ(first.dispatches[0].processor, JointName::right_ankle);
  EXPECT_EQ(first.dispatches[0].start, Rational(1, 2));
  EXPECT_EQ(messages::duration_of(first.dispatches[0].instruction), Rational(1, 2));
  const auto& swing = std::get<messages::DirectionSign>(first.dispatches[0].instruction);
  EXPECT_EQ(swing.proximal_joint, JointName::right_hip);
  EXPECT_EQ(swing.kind, messages::DescriptionKind::position);
  ASSERT_EQ(swing.modifiers.deviations.size(), 1u);  // the clearance
  EXPECT_EQ(first.dispatches[1].processor, JointName::right_end_of_foot);
  EXPECT_EQ(first.dispatches[1].start, Rational(1, 2));
  EXPECT_EQ(first.dispatches[2].start, Rational(5, 8));
  // §6 the registers: the original instruction (the right ankle's sign at 1, whose landing the
  // swing prepares) and its interpretation for the joint processors.
  ASSERT_EQ(p.registers().interpreted.size(), 1u);
  const auto& in = p.registers().interpreted[0];
  EXPECT_EQ(std::get<JointName>(in.agent), JointName::right_ankle);
  EXPECT_EQ(in.start, Rational(1));
  EXPECT_EQ(
      std::get<messages::DirectionSign>(in.original),
      std::get<messages::DirectionSign>(
          program.figures[0].progression.instructions[1].action.substreams[0].instructions[0]));
  EXPECT_EQ(in.dispatched, first.dispatches);
}

}  // namespace
}  // namespace labansim
