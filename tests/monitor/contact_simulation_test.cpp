// §5.2 contact processing in whole simulations through the processor network: the hand clap
// of Figure 5.7, a maintained contact that holds then drifts, an unachievable contact, two
// figures touching hands, bone lengths, determinism over thread counts, and the support
// contacts the progression processor generates.
#include <gtest/gtest.h>

#include <cmath>

#include "actors/register_engine.hpp"
#include "monitor/contact_processor.hpp"
#include "network/simulation.hpp"
#include "notation/score.hpp"
#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using body::JointName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;

using contact_test::read;
using messages::PoseRecord;
using network::simulate;
using network::SimulationOptions;
using network::SimulationResult;
using network::FigureResult;

SimulationResult run(const std::string& text, int threads = 1) {
  auto p = notation::read_score(text, "test.score");
  EXPECT_TRUE(p) << (p ? "" : p.error().render(text));
  SimulationOptions o;
  o.threads = threads;
  auto r = simulate(
      p.value(), "", o,
      [] {
        return std::make_shared<actors::RegisterEngine>(actors::InterpretOptions{},
                                                        actors::ExecutionOptions{});
      },
      make_policy("paper"));
  EXPECT_TRUE(r);
  return r.value();
}

// The judgements of the distance (a "facing short" report may come with them, at `at`).
std::vector<ContactRecord> judgements(const FigureResult& f) {
  std::vector<ContactRecord> out;
  for (const auto& c : f.contacts)
    if (c.status != Status::facing_short) out.push_back(c);
  return out;
}

Vec3 at(const PoseRecord& p, JointName j) {
  return p.joints[static_cast<std::size_t>(body::index(j))];
}

using contact_test::pose_at;

void expect_rigid_bones(const FigureResult& f) {
  double worst = 0;
  for (const auto& p : f.poses) {
    for (int i = 0; i < body::kBodySegmentCount; ++i) {
      const auto s = body::segment_at(i);
      const auto ends = body::anatomical_ends(s);
      const double l0 = f.standard.segment(s).distance;
      if (l0 <= 0) continue;
      const double l = glm::length(at(p, ends.distal) - at(p, ends.proximal));
      worst = std::max(worst, std::abs(l - l0) / l0);
    }
  }
  EXPECT_LT(worst, 1e-9);
}

double flexion(const PoseRecord& p, JointName shoulder, JointName elbow, JointName wrist) {
  return body::kPi -
         body::angle_between(at(p, shoulder) - at(p, elbow), at(p, wrist) - at(p, elbow));
}

TEST(ContactSimulation, HandClapOfFigure57) {
  const auto r = run(read(LABANSIM_SOURCE_DIR "/examples/hand_clap.score"));
  const auto& f = r.figures.front();
  ASSERT_EQ(f.contacts.size(), 1u);
  EXPECT_EQ(f.contacts[0].status, Status::made);
  EXPECT_EQ(f.contacts[0].time, Rational(2));
  EXPECT_LT(f.contacts[0].distance, 1e-3);  // the palms meet within tolerance at the contact time
  // The frame at 2 lists the contact.
  ASSERT_EQ(pose_at(f, Rational(2)).contacts.size(), 1u);
  EXPECT_EQ(pose_at(f, Rational(2)).contacts[0], "dancer right_hand - dancer left_hand");
  // The palms meet in front of the body in its sagittal plane (y = 0): both delegates move
  // from the same state, half each (docs/contacts.md), so the wrists are mirror images.
  const Vec3 rw = at(pose_at(f, Rational(2)), JointName::right_wrist);
  const Vec3 lw = at(pose_at(f, Rational(2)), JointName::left_wrist);
  EXPECT_NEAR(rw.y + lw.y, 0.0, 0.003);
  EXPECT_LT(std::abs(rw.y - lw.y), 0.2);
  expect_rigid_bones(f);

  for (auto side :
       {std::array{JointName::right_shoulder, JointName::right_elbow, JointName::right_wrist},
        std::array{JointName::left_shoulder, JointName::left_elbow, JointName::left_wrist}}) {
    const Vec3 s = at(pose_at(f, Rational(1)), side[0]);
    const Vec3 start = at(pose_at(f, Rational(1)), side[2]);
    const Vec3 end = at(pose_at(f, Rational(2)), side[2]);
    // The chord in the horizontal plane of the shoulders, its normal away from the shoulder.
    const Vec3 chord = glm::normalize(end - start);
    Vec3 n = (s - start) - glm::dot(s - start, chord) * chord;
    n = -glm::normalize(n);
    const double h = glm::length((s - start) - glm::dot(s - start, chord) * chord);
    double least = 1e9, mid = 0, most_flexion = 0;
    for (const auto& p : f.poses) {
      if (!(p.time > Rational(1) && p.time < Rational(2))) continue;
      const double off = glm::dot(at(p, side[2]) - start, n);
      least = std::min(least, off);
      if (p.time == Rational(38, 25)) mid = off;
      most_flexion = std::max(most_flexion, flexion(p, side[0], side[1], side[2]));
    }
    // Curved path: outside the straight line, well away from it half way.
    EXPECT_GT(least, 0.0);
    EXPECT_GT(mid, 0.1);
    // A deformed (straight) path would bring the wrist within h of the shoulder: the elbow
    // flexion that needs (law of cosines) is never reached.
    const double a = glm::length(at(f.poses.front(), side[1]) - at(f.poses.front(), side[0]));
    const double b = glm::length(at(f.poses.front(), side[2]) - at(f.poses.front(), side[1]));
    const double needed = body::kPi - std::acos((a * a + b * b - h * h) / (2 * a * b));
    EXPECT_LT(most_flexion, needed) << "h " << h;
  }
}

const char* kMaintain = R"(
object "the barre" bar from (0.62, -0.6, 1.38) to (0.62, 0.6, 1.38) radius 0.02
figure dancer {
  stream right wrist {
    direction 1 place middle forward proximal right shoulder position
    direction 2 right middle place proximal right shoulder position
  }
  contacts {
    contact at 1 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/2 touch maintain
      object "the barre" passive
    }
    contact at 2 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/2 touch in passing
      object "the barre" passive
    }
  }
}
)";

TEST(ContactSimulation, MaintainedContactHoldsThenDrifts) {
  const auto r = run(kMaintain);
  const auto& f = r.figures.front();
  std::vector<Status> seen;
  for (const auto& c : f.contacts) seen.push_back(c.status);
  ASSERT_GE(f.contacts.size(), 4u);
  // Block 1: made at 1, maintained to 2 (its until, from the sign without "maintain").
  EXPECT_EQ(f.contacts[0].status, Status::made);
  EXPECT_EQ(f.contacts[0].time, Rational(1));
  EXPECT_LT(f.contacts[0].distance, 1e-3);
  bool maintained = false;
  for (const auto& c : f.contacts) {
    if (c.block == f.contacts[0].block && c.status == Status::maintained) {
      maintained = true;
      EXPECT_EQ(c.time, Rational(2));
      EXPECT_LT(c.distance, 1e-3);  // the largest distance over every cycle of maintenance
    }
    EXPECT_NE(c.status, Status::failed);
    EXPECT_NE(c.status, Status::broken);
  }
  EXPECT_TRUE(maintained);
  // Every frame from 1 to 2 lists the contact; after 2 the hand drifts to the side.
  for (const auto& p : f.poses) {
    if (p.time >= Rational(1) && p.time <= Rational(2)) {
      EXPECT_FALSE(p.contacts.empty()) << p.time;
    }
    if (p.time > Rational(2)) {
      EXPECT_TRUE(p.contacts.empty()) << p.time;
    }
  }
  const Vec3 w2 = at(pose_at(f, Rational(2)), JointName::right_wrist);
  const Vec3 w3 = at(pose_at(f, Rational(3)), JointName::right_wrist);
  EXPECT_GT(glm::length(w3 - w2), 0.3);
  expect_rigid_bones(f);
}

TEST(ContactSimulation, UnachievableContactIsReportedWithTimeAndDistance) {
  const auto r = run(R"(
figure dancer {
  stream right wrist {
    direction 1 place low place proximal right shoulder position
  }
  contacts {
    contact at 1 {
      person dancer surface from right wrist to right end of hand displacement 1/2 point 1/4 touch
      object "floor" passive
    }
  }
}
)");
  const auto& f = r.figures.front();
  const auto contacts = judgements(f);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].status, Status::failed);
  EXPECT_EQ(contacts[0].time, Rational(1));
  // The hanging palm is some 0.7 m above the floor; the arm from the shoulder cannot close it.
  EXPECT_GT(contacts[0].distance, 0.4);
  EXPECT_LT(contacts[0].distance, 1.0);
  expect_rigid_bones(f);
}

const char* kTwo = R"(
figure anna {
  stream right wrist {
    direction 1 place middle forward proximal right shoulder position
  }
  contacts {
    contact at 1 {
      person anna surface from right wrist to right end of hand displacement 1/2 point 1/4 touch
      person ben surface from left wrist to left end of hand displacement 1/2 point 1/4 touch
    }
  }
}
figure ben {
  stream left wrist {
    direction 1 place middle forward proximal left shoulder position
  }
}
)";

TEST(ContactSimulation, TwoFiguresTouchHands) {
  const auto r = run(kTwo);
  ASSERT_EQ(r.figures.size(), 2u);
  const auto& anna = r.figures[0];
  const auto contacts = judgements(anna);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].status, Status::made);
  EXPECT_LT(contacts[0].distance, 1e-3);
  EXPECT_TRUE(r.figures[1].contacts.empty());  // judged once, by the figure of contact 1
  // Both hands moved toward each other (both are active): each crossed its forward middle.
  const Vec3 a = at(pose_at(anna, Rational(1)), JointName::right_wrist);
  const Vec3 b = at(pose_at(r.figures[1], Rational(1)), JointName::left_wrist);
  EXPECT_GT(a.y, -0.15);
  EXPECT_LT(b.y, 0.15);
  // The further rounds move both places at once, half each (docs/contacts.md, "Two figures"):
  // the two figures stand on the same spot, so the wrists meet as mirror images in the sagittal
  // plane (the rounds in turn, place 1 then place 2, left them 13 mm and 19.5 mm apart).
  std::cout << "two figures: wrists y " << (a.y + b.y) * 1000 << " mm, x " << (a.x - b.x) * 1000
            << " mm, z " << (a.z - b.z) * 1000 << " mm from mirror images\n";
  EXPECT_NEAR(a.y + b.y, 0.0, 1e-4);
  EXPECT_NEAR(a.x, b.x, 1e-4);
  EXPECT_NEAR(a.z, b.z, 1e-4);
  EXPECT_FALSE(pose_at(r.figures[1], Rational(1)).contacts.empty());
  expect_rigid_bones(anna);
  expect_rigid_bones(r.figures[1]);
}

std::string fingerprint(const SimulationResult& r) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& f : r.figures) {
    for (const auto& p : f.poses)
      for (const auto& j : p.joints) out << j.x << ' ' << j.y << ' ' << j.z << '\n';
    for (const auto& c : f.contacts)
      out << static_cast<int>(c.status) << c.time << c.distance << '\n';
    for (const auto& e : f.record.entries()) out << e.type << e.payload << '\n';
  }
  return out.str();
}

TEST(ContactSimulation, SameResultForOneTwoAndFourThreads) {
  for (const char* text : {kTwo, kMaintain}) {
    const std::string one = fingerprint(run(text, 1));
    EXPECT_EQ(one, fingerprint(run(text, 2)));
    EXPECT_EQ(one, fingerprint(run(text, 4)));
  }
}

TEST(ContactProcessor, AssimilatesGeneratedSupports) {
  auto room = std::make_shared<Room>(std::vector<AuxiliaryObject>{{}}, 1, false);
  ContactProcessor cp(0, {}, room, Rational(1, 25), Rational(10));
  using G = messages::GeneratedContact;
  cp.assimilate(
      {G::Action::make, JointName::right_ankle, messages::SupportPart::heel, Rational(0)});
  cp.assimilate({G::Action::make, JointName::left_ankle, messages::SupportPart::sole, Rational(0)});
  cp.assimilate(
      {G::Action::release, JointName::right_ankle, messages::SupportPart::heel, Rational(1, 2)});
  // Nothing is current before the monitor has judged the blocks at their time.
  EXPECT_TRUE(cp.supports().empty());
  const auto blocks = cp.blocks();
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].kind, messages::BlockKind::support);
  ASSERT_TRUE(blocks[0].until);
  EXPECT_EQ(*blocks[0].until, Rational(1, 2));  // released
  EXPECT_EQ(*blocks[1].until, Rational(10));    // held to the end of the score
  EXPECT_TRUE(cp.passive_points().empty());
}

}  // namespace
}  // namespace labansim::monitor
