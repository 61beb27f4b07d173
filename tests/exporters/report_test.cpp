// The §2.3 report: positions per frame, events under the frame they lead up to, a summary.
#include "exporters/report.hpp"

#include <gtest/gtest.h>
#include <sstream>

#include "body/collision.hpp"
#include "motion.hpp"

namespace labansim::exporters {
namespace {

using messages::Rational;

std::vector<ReportEvent> sample_events() {
  std::vector<ReportEvent> e;
  e.push_back(
      {Rational(1, 25), "dancer",
       InstructionStarted{"right_wrist", "(place; high; forward)", "walk.ls:3:5", Rational(1, 2)}});
  body::Collision c;
  c.a = body::SegmentName::right_hand;
  c.b = body::SegmentName::left_thigh;
  c.feature_a = "palm";
  c.feature_b = "front_of_thigh";
  c.depth = 0.0041;
  e.push_back({Rational(2, 25), "dancer", CollisionEvent{c}});
  e.push_back({Rational(2, 25), "dancer",
               limit_event_of({body::LimitKind::stop, body::SegmentName::right_forearm,
                               body::JointName::right_wrist},
                              "right_wrist", "(place; high; forward)", 0.0123)});
  e.push_back({Rational(1, 50), "dancer",
               ContactEvent{"right_end_of_foot", "floor", true, "", 0, 0, std::nullopt}});
  e.push_back({Rational(9, 25), "dancer",
               InstructionFinished{"right_wrist", "(place; high; forward)", "walk.ls:3:5", false}});
  e.push_back({Rational(1), "", NoteEvent{"end of score"}});
  return e;
}

TEST(Report, EventLinesNameEverything) {
  const auto e = sample_events();
  EXPECT_EQ(event_line(e[0]),
            "1/25        dancer  started    right_wrist: (place; high; forward) for 1/2  "
            "[walk.ls:3:5]");
  EXPECT_EQ(event_line(e[1]),
            "2/25        dancer  collision  right_hand (palm) with left_thigh (front_of_thigh), "
            "4.1 mm deep");
  EXPECT_EQ(event_line(e[2]),
            "2/25        dancer  limit      right_wrist: stop function at right_wrist "
            "(right_forearm), 0.0123 not done, in (place; high; forward)");
  EXPECT_EQ(event_line(e[3]), "1/50        dancer  contact    right_end_of_foot touches floor");
  EXPECT_EQ(event_line(e[4]),
            "9/25        dancer  finished   right_wrist: (place; high; forward) (stopped short)  "
            "[walk.ls:3:5]");
  EXPECT_EQ(event_line(e[5]), "1           -  note       end of score");
}

TEST(Report, AFacingCutShortNamesTheAngleLeftAndTheLimit) {
  ContactEvent c{"dancer right_hand", "rail", true, "facing short", 0.0004, 0, std::nullopt};
  c.angle = 24.1234 * body::kDegree;
  c.limit = body::LimitHit{body::LimitKind::twist, body::SegmentName::right_hand,
                           body::JointName::right_end_of_hand};
  EXPECT_EQ(event_line({Rational(1), "dancer", c}),
            "1           dancer  contact    facing short: dancer right_hand with rail, 24.123 deg "
            "left, twist limit at right_end_of_hand (right_hand)");
  c.limit.reset();
  EXPECT_EQ(event_line({Rational(1), "dancer", c}),
            "1           dancer  contact    facing short: dancer right_hand with rail, 24.123 deg "
            "left, no limit reported");
}

TEST(Report, SupportWeightsAreListedWithTheSupports) {
  auto motion = testing::sample_motion(2);
  motion.poses[1].weights = {{"dancer right_foot - the floor", 686.70049}};
  const auto& frames = motion.frames;
  std::ostringstream out;
  write_report(out, frames, {});
  const std::string text = out.str();
  const auto second = text.find("frame at 0.04 s");
  ASSERT_NE(second, std::string::npos);
  EXPECT_EQ(text.find("    weights:"),
            text.find("    weights: dancer right_foot - the floor 686.7 N\n", second));
  EXPECT_LT(text.find("supports:", second), text.find("weights:", second));
}

TEST(Report, PositionsPerFrameThenTheEventsLeadingUpToIt) {
  const auto motion = testing::sample_motion(3);  // t = 0, 1/25, 2/25
  const auto& frames = motion.frames;
  std::ostringstream out;
  ReportOptions options;
  options.title = "sample";
  write_report(out, frames, sample_events(), options);
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("labansim report: sample\n3 frames, 6 events\n", 0), 0u) << text;
  const auto f0 = text.find("frame at 0 s (time 0)");
  const auto f1 = text.find("frame at 0.04 s (time 1/25)");
  const auto f2 = text.find("frame at 0.08 s (time 2/25)");
  const auto after = text.find("after the last frame");
  ASSERT_TRUE(f0 < f1 && f1 < f2 && f2 < after && after != std::string::npos) << text;
  // The contact at 1/50 and the start at 1/25 are listed with the frame at 1/25, in time order.
  const auto contact = text.find("contact    right_end_of_foot");
  const auto started = text.find("started    right_wrist");
  EXPECT_TRUE(f1 < contact && contact < started && started < f2) << text;
  // Same time: given order kept (collision before limit), both with the frame at 2/25.
  const auto collision = text.find("collision  right_hand");
  const auto limit = text.find("limit      right_wrist");
  EXPECT_TRUE(f2 < collision && collision < limit && limit < after) << text;
  EXPECT_GT(text.find("finished   right_wrist"), after);
  // The standard position's table: fixed columns, four decimals.
  EXPECT_NE(text.find("    center_hip                  0.0000    0.0000    0.9275\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("    supports: right_end_of_foot\n    contacts: none\n"), std::string::npos);
  EXPECT_NE(text.find("summary: started 1, finished 1, limit 1, collision 1, contact 1, note 1\n"),
            std::string::npos);
}

TEST(Report, EventsOnlyAndDeterministic) {
  const auto motion = testing::sample_motion(2);
  const auto& frames = motion.frames;
  ReportOptions options;
  options.positions = false;
  std::ostringstream a;
  std::ostringstream b;
  write_report(a, frames, sample_events(), options);
  write_report(b, frames, sample_events(), options);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(a.str().find("center_hip"), std::string::npos);
}

TEST(Report, CollisionsFromTheBodyDataBaseAreReportedWithFeatures) {
  // Left hand brought across into the right thigh: a real find_collisions result.
  auto db = body::BodyDataBase::standard();
  body::move(db, body::JointName::left_end_of_hand,
             db.position(body::JointName::right_hip) + body::Vec3(0.09, 0, -0.12),
             body::JointName::left_shoulder);
  const auto collisions = body::find_collisions(db);
  ASSERT_FALSE(collisions.empty());
  const ReportEvent e{Rational(1), "dancer", CollisionEvent{collisions.front()}};
  const std::string line = event_line(e);
  EXPECT_NE(line.find(" with "), std::string::npos) << line;
  EXPECT_NE(line.find("mm deep"), std::string::npos) << line;
}

}  // namespace
}  // namespace labansim::exporters
