// The record's codec (messages/codec.hpp): every field of every message survives the binary
// form (decode(encode(m)) encodes to the same bytes and equals m where the type compares),
// the JSON prints every field, and bytes the writer did not write are refused with the byte.
#include "messages/codec.hpp"

#include <gtest/gtest.h>

#include "body/data_base.hpp"
#include "body/primitives.hpp"

namespace labansim::messages {
namespace {

using body::JointName;

std::string bytes_of(const NetworkMessage& m) {
  std::string out;
  encode(m, out);
  return out;
}

NetworkMessage round_trip(const NetworkMessage& m, const body::BodyDataBase* standard = nullptr) {
  const std::string b = bytes_of(m);
  auto d = decode(b, static_cast<std::uint8_t>(m.index()), standard);
  EXPECT_TRUE(d) << (d ? "" : d.error().render());
  return d ? d.value() : NetworkMessage{};
}

std::string json_of(const NetworkMessage& m) {
  std::string out;
  append_json(m, out);
  return out;
}

Dispatch a_dispatch() {
  DirectionSign s;
  s.duration = Rational(3, 4);
  s.direction =
      ModifiedCoordinateTriple{CoordinateTriple{Horizontal::left, Level::high, Sagittal::forward},
                               {AngularModifier{Rational(1, 8), CoordinateTriple{}},
                                BendStretch{{BendStretchKind::fold, Rational(1, 2)},
                                            Surface{{JointName::left_elbow, JointName::left_wrist},
                                                    Rational(1, 3),
                                                    Rational(2, 3)}}}};
  s.proximal_joint = JointName::left_shoulder;
  s.kind = DescriptionKind::movement;
  PlacementModifier p;
  p.origin = InternalOrigin{Surface{{JointName::neck, JointName::head}, Rational(0), Rational(1)}};
  p.orientation.low_high = BodyOrientation{JointName::center_hip, JointName::neck};
  s.modifiers.placement = p;
  s.modifiers.deviations.push_back({Rational(1, 2), CoordinateTriple{}, Degree::lesser});
  s.modifiers.inclusions.push_back({Rational(1, 4), {JointName::left_wrist}, Degree::greater});
  s.modifiers.intermediate_joints.push_back({Rational(0), Leading{{JointName::left_elbow}}});
  return Dispatch{JointName::left_shoulder, Rational(5, 2), s};
}

TEST(Codec, ADispatchKeepsEveryFieldOfItsInstruction) {
  const Dispatch d = a_dispatch();
  EXPECT_EQ(std::get<Dispatch>(round_trip(d)), d);
  const std::string j = json_of(d);
  EXPECT_NE(j.find("\"start\":\"5/2\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"deviations\":[{\"duration\":\"1/2\""), std::string::npos) << j;
  EXPECT_NE(j.find("{\"BendStretch\":"), std::string::npos) << j;
}

TEST(Codec, ASequenceMutationKeepsItsSteps) {
  Mutation m;
  m.kind = Mutation::Kind::sequence;
  Mutation step;
  step.kind = Mutation::Kind::bend;
  step.joint = JointName::left_elbow;
  step.other = JointName::left_wrist;
  step.vector = body::Vec3(0.1, -0.2, 0.30000000000000004);
  step.amount = 0.25;
  step.toward = body::Vec3(0, 0, -1);
  m.steps = {step, step};
  m.steps[1].directions = {body::Vec3(1, 0, 0)};
  const auto back = std::get<Mutation>(round_trip(m));
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.steps[0].vector.z, 0.30000000000000004);  // all 17 digits
  EXPECT_EQ(back.steps[1].directions.size(), 1u);
  EXPECT_EQ(bytes_of(back), bytes_of(m));
  EXPECT_NE(json_of(m).find("\"primitive\":\"SEQUENCE\""), std::string::npos);
  EXPECT_NE(json_of(m).find("\"steps\":[{\"primitive\":\"BEND\""), std::string::npos);
}

TEST(Codec, EveryMessageTypeRoundTrips) {
  CycleReport report;
  report.active.resize(2);
  report.active[0].id = 5;
  report.active[0].kind = "direction";
  report.active[0].query_cross = std::make_shared<const body::Reference>(
      body::Reference{JointName::left_shoulder,
                      body::FixedDirection{body::AbsoluteVector{{1, 0, 0}}},
                      {},
                      body::TangentDirection{0, 1}});
  report.active[1].id = 9;
  report.shortest_delay = Rational(1, 50);
  report.events.push_back(
      {InstructionEvent::Kind::limit, 3, JointName::left_knee, "direction 1", "stop",
       body::LimitHit{body::LimitKind::twist, body::SegmentName::left_shank, JointName::left_knee},
       0.5});
  Execute execute{{3, 4},
                  Rational(1, 25),
                  StepAnswer{true, {1, 2, 3}, body::Mat3(2.0), {4, 5, 6}, JointName::left_ankle}};
  ExecuteDone done;
  done.contacts.push_back({7, 2, {0.1, 0.2, 0.3}, 0.4, 1, {0, 0, 0.01}, 0.2, std::nullopt});
  AttachContact attach;
  attach.contact.source = ContactBodySource{1, body::SegmentName::left_hand, 3};
  attach.until = Rational(7, 3);
  ProgressReport progress;
  progress.contacts.push_back({GeneratedContact::Action::release, JointName::right_ankle,
                               SupportPart::toe, Rational(1, 2)});
  progress.dispatches.push_back(a_dispatch());
  Query q;
  q.kind = Query::Kind::resolve_with_position;
  q.reference = body::Reference{};
  MutationReply mr;
  mr.result.completed = false;
  mr.result.refused = "not proximal";
  mr.results.push_back(mr.result);
  const std::vector<NetworkMessage> all{
      BeginCycle{Rational(2), Rational(1, 3)},
      report,
      execute,
      done,
      q,
      mr,
      Stop{},
      attach,
      ContactAck{ActivePair{}},
      ContactQuery{3, 2, {1, 1, 1}},
      ContactPoint{{1, 2, 3}, false, body::Vec3(0, 1, 0), true},
      done.contacts[0],
      AchieveContacts{Rational(1, 25), {1, 2}, false},
      ProgressionStart{Rational(0)},
      Progress{Rational(1), Rational(1, 25)},
      progress,
      Balance{Rational(1), {SupportPoint{JointName::left_ankle, {0, 0.1, 0}}}},
      BalanceReport{true, {0.01, 0, 0}, {}},
      a_dispatch(),
      DispatchAck{false}};
  for (const NetworkMessage& m : all) {
    const NetworkMessage back = round_trip(m);
    ASSERT_EQ(back.index(), m.index());
    EXPECT_EQ(bytes_of(back), bytes_of(m)) << type_name(m);
    EXPECT_EQ(type_index(type_name(m)), m.index());
  }
  // The register a pair shares is a copy, equal in value (ActivePair compares the pointer).
  CycleReport back = std::get<CycleReport>(round_trip(report));
  ASSERT_TRUE(back.active[0].query_cross);
  EXPECT_EQ(*back.active[0].query_cross, *report.active[0].query_cross);
  back.active[0].query_cross = report.active[0].query_cross;
  EXPECT_EQ(back, report);
  EXPECT_EQ(std::get<Execute>(round_trip(execute)), execute);
  EXPECT_EQ(std::get<ProgressReport>(round_trip(progress)), progress);
  EXPECT_EQ(std::get<AttachContact>(round_trip(attach)), attach);
}

TEST(Codec, AReplysSegmentAndSnapshotAreRebuiltOnTheFiguresBody) {
  body::BodyDataBase db = body::BodyDataBase::standard(1.6, 60);
  body::move(db, JointName::left_wrist,
             db.position(JointName::left_shoulder) + body::Vec3(0.3, 0.3, 0),
             JointName::left_shoulder);
  db.set_forbidden(JointName::right_knee, {body::Vec3(1, 0, 0)});
  QueryReply r;
  r.segment = std::make_shared<const body::Segment>(db.segment(body::SegmentName::left_forearm));
  r.snapshot = std::make_shared<const body::BodyDataBase>(db);
  const body::BodyDataBase standard = body::BodyDataBase::standard(1.6, 60);
  const auto back = std::get<QueryReply>(round_trip(r, &standard));
  ASSERT_TRUE(back.segment && back.snapshot);
  EXPECT_EQ(back.segment->distance, r.segment->distance);
  EXPECT_EQ(back.segment->frame, r.segment->frame);
  for (int j = 0; j < body::kJointCount; ++j) {
    const auto joint = body::joint_at(j);
    EXPECT_NEAR(glm::length(back.snapshot->position(joint) - db.position(joint)), 0, 1e-12)
        << body::name(joint);
  }
  EXPECT_EQ(back.snapshot->forbidden(JointName::right_knee).size(), 1u);
  EXPECT_EQ(bytes_of(back), bytes_of(r));
}

TEST(Codec, BytesItDidNotWriteAreRefusedWithTheirOffset) {
  const std::string b = bytes_of(a_dispatch());
  const auto type = static_cast<std::uint8_t>(NetworkMessage(a_dispatch()).index());
  auto truncated = decode(std::string_view(b).substr(0, b.size() - 3), type, nullptr, "r.lsr", 100);
  ASSERT_FALSE(truncated);
  EXPECT_EQ(truncated.error().front().file, "r.lsr");
  EXPECT_NE(truncated.error().front().path.find("byte "), std::string::npos);
  auto longer = decode(b + "x", type, nullptr);
  ASSERT_FALSE(longer);
  EXPECT_NE(longer.error().front().expected.find("end"), std::string::npos);
  std::string bad = b;
  bad[0] = static_cast<char>(99);  // the processor: no such joint
  auto enumerator = decode(bad, type, nullptr);
  ASSERT_FALSE(enumerator);
  EXPECT_EQ(enumerator.error().front().path, "byte 0");
  EXPECT_FALSE(decode(b, kMessageTypes, nullptr));
}

}  // namespace
}  // namespace labansim::messages
