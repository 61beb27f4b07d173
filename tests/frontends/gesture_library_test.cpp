// Every gesture of ../shared/data/ms-labanotation/ runs, and at every keyframe time the upper
// arms, forearms and the face are within 2 degrees of the suite's vectors wherever the body's
// limits admit the pose, and within 2 degrees of the nearest admissible pose elsewhere, with
// the limit reported (docs/frontends.md "Gestures": the table comes from gesture_errors.tsv,
// which this test writes beside itself).
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "frontends/gesture_compile.hpp"
#include "frontends/gesture_reader.hpp"
#include "frontends_support.hpp"

namespace labansim::frontends {
namespace {

using fe_testing::degrees_between;
using fe_testing::in_figure;
using body::Vec3;

constexpr double kTolerance = 2.0;  // degrees

struct Stat {
  double sum = 0, max = 0;
  int n = 0;
  void add(double e) {
    sum += e;
    max = std::max(max, e);
    ++n;
  }
  std::string text() const {
    if (n == 0) return "-";
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.2f / %.2f", sum / n, max);
    return buf;
  }
};

void append_row(const std::string& row) {
  const int fd = ::open("gesture_errors.tsv", O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) return;
  const auto n = ::write(fd, row.data(), row.size());
  (void)n;
  ::close(fd);
}

class GestureLibrary : public ::testing::TestWithParam<std::string> {};

TEST_P(GestureLibrary, ReachesEveryKeyframe) {
  const auto path = fe_testing::shared_gestures() / GetParam();
  const std::string text = fe_testing::file_text(path);
  auto reading = read_program(path.string(), text);
  ASSERT_TRUE(reading) << reading.error().render(text);
  Diagnostics w;
  auto gesture = read_gesture(text, path.string(), w);
  ASSERT_TRUE(gesture);
  const auto plans = plan_gesture(gesture.value(), GestureBody::standard());
  const auto result = fe_testing::simulate(reading.value().program, messages::Rational(1000));
  ASSERT_EQ(result.figures.size(), 1u);
  const auto& fig = result.figures.front();
  const auto& standard = fig.standard.segment(body::SegmentName::skull);

  Stat upper, forearm, head, limited, limited_to_suite, midway;
  int limited_limbs = 0;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const KeyframePlan& p = plans[k];
    const auto& pose = fe_testing::pose_at(fig, p.time);
    using J = body::JointName;
    const std::array<std::pair<J, J>, 2> shoulders_elbows = {{{J::right_shoulder, J::right_elbow},
                                                              {J::left_shoulder, J::left_elbow}}};
    const std::array<J, 2> wrists = {J::right_wrist, J::left_wrist};
    for (int side = 0; side < 2; ++side) {
      const auto [shoulder, elbow] = shoulders_elbows[static_cast<std::size_t>(side)];
      const body::Vec3 u = in_figure(pose, fe_testing::joint(pose, elbow) - fe_testing::joint(pose, shoulder));
      const body::Vec3 f = in_figure(pose, fe_testing::joint(pose, wrists[static_cast<std::size_t>(side)]) -
                                               fe_testing::joint(pose, elbow));
      const ArmPose& arm = p.arms[static_cast<std::size_t>(side)];
      const std::size_t upper_goal = side == 0 ? 1 : 3;
      const double to_plan_u = degrees_between(u, arm.upper), to_plan_f = degrees_between(f, arm.forearm);
      EXPECT_LE(to_plan_u, kTolerance) << GetParam() << " keyframe " << k << " side " << side << " upper arm";
      EXPECT_LE(to_plan_f, kTolerance) << GetParam() << " keyframe " << k << " side " << side << " forearm";
      if (arm.limits.empty()) {
        const double eu = degrees_between(u, p.goals[upper_goal]);
        const double ef = degrees_between(f, p.goals[upper_goal + 1]);
        EXPECT_LE(eu, kTolerance) << GetParam() << " keyframe " << k << " upper arm to the suite's";
        EXPECT_LE(ef, kTolerance) << GetParam() << " keyframe " << k << " forearm to the suite's";
        upper.add(eu);
        forearm.add(ef);
      } else {
        ++limited_limbs;
        limited.add(std::max(to_plan_u, to_plan_f));
        limited_to_suite.add(std::max(degrees_between(arm.upper, p.goals[upper_goal]),
                                      degrees_between(arm.forearm, p.goals[upper_goal + 1])));
      }
    }
    // Half way to the keyframe (a whole millisecond), the upper arms and forearms against the
    // suite's interpolation, linear in its angles (measured, not asserted: docs/frontends.md).
    const messages::Rational before = k == 0 ? messages::Rational(0) : plans[k - 1].time;
    const messages::Rational mid = (before + p.time) / 2;
    if (k > 0 && mid.denominator() == 1 && p.arms[0].limits.empty() && p.arms[1].limits.empty() &&
        plans[k - 1].arms[0].limits.empty() && plans[k - 1].arms[1].limits.empty()) {
      const auto& mp = fe_testing::pose_at(fig, mid);
      for (int side = 0; side < 2; ++side) {
        const auto [shoulder, elbow] = shoulders_elbows[static_cast<std::size_t>(side)];
        const std::size_t g = side == 0 ? 1 : 3;
        const auto& a = gesture.value().keyframes[k - 1].signs;
        const auto& b = gesture.value().keyframes[k].signs;
        const std::array<std::pair<J, J>, 2> segments = {{{shoulder, elbow}, {elbow, wrists[static_cast<std::size_t>(side)]}}};
        for (std::size_t q = 0; q < 2; ++q) {
          const SuiteAngles s0 = suite_angles(a[g + q]), s1 = suite_angles(b[g + q]);
          const Vec3 suite = suite_vector({(s0.theta + s1.theta) / 2, (s0.phi + s1.phi) / 2});
          midway.add(degrees_between(in_figure(mp, fe_testing::joint(mp, segments[q].second) -
                                                        fe_testing::joint(mp, segments[q].first)),
                                     suite));
        }
      }
    }
    const body::Vec3 face = in_figure(pose, fe_testing::cross(pose, body::SegmentName::skull) *
                                                standard.local_directions.forward);
    const double to_plan = degrees_between(face, p.head.face);
    EXPECT_LE(to_plan, kTolerance) << GetParam() << " keyframe " << k << " face";
    if (p.head.limits.empty()) {
      const double e = degrees_between(face, p.goals[0]);
      EXPECT_LE(e, kTolerance) << GetParam() << " keyframe " << k << " face to the suite's";
      head.add(e);
    } else {
      ++limited_limbs;
      limited.add(to_plan);
    }
  }
  // Every limb whose pose the limits do not admit is reported (a warning at its sign).
  int reported = 0;
  for (const auto& d : reading.value().warnings.items()) {
    if (d.message.find("the body's limits do not admit") != std::string::npos) ++reported;
  }
  EXPECT_EQ(reported, limited_limbs) << GetParam();
  append_row(GetParam() + "\t" + std::to_string(plans.size()) + "\t" + upper.text() + "\t" +
             forearm.text() + "\t" + head.text() + "\t" + std::to_string(limited_limbs) + "\t" +
             limited.text() + "\t" + limited_to_suite.text() + "\t" + midway.text() + "\n");
}

INSTANTIATE_TEST_SUITE_P(Shared, GestureLibrary,
                         ::testing::ValuesIn(fe_testing::files_in(fe_testing::shared_gestures(), ".json")),
                         [](const auto& info) { return fe_testing::test_name(info.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GestureLibrary);

TEST(GestureLibraryFolder, IsThere) {
  if (fe_testing::files_in(fe_testing::shared_gestures(), ".json").empty()) {
    GTEST_SKIP() << fe_testing::shared_gestures().string()
                 << " is absent: the gesture library tests do not run";
  }
  EXPECT_EQ(fe_testing::files_in(fe_testing::shared_gestures(), ".json").size(), 63u);
}

}  // namespace
}  // namespace labansim::frontends
