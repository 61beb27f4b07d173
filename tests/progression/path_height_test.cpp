// §6.1 a shape path with a vertical component (examples/dip_walk.score: six forward steps along
// a straight path that sinks 4 cm and rises back), in numbers against the same walk on the
// path's floor projection: the centre of gravity is lower by the path's depth where it is along
// the path, the feet stay on the floor and do not slide, the bones keep their lengths.
#include <gtest/gtest.h>

#include <cmath>

#include "progression/shape_paths.hpp"
#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using messages::Rational;

using testing::at;

// The score, and the same score with the path's z scaled by `scale` (0: on the floor).
messages::Program scaled(const std::string& score, double scale) {
  auto program = testing::read_example(score);
  for (auto& pi : program.figures[0].progression.instructions) {
    for (auto& sub : pi.action.substreams) {
      for (auto& i : sub.instructions) {
        if (auto* s = std::get_if<messages::ShapeDescription>(&i)) {
          for (auto& v : s->path) v.z *= scale;
        }
      }
    }
  }
  return program;
}

// The path's height (metres, negative below) along it, as the processor lays it (the spline
// through the score's points, progression/shape_paths.cpp).
progression::LaidPath laid(const std::string& score) {
  const auto program = testing::read_example(score);
  for (const auto& pi : program.figures[0].progression.instructions) {
    for (const auto& sub : pi.action.substreams) {
      for (const auto& i : sub.instructions) {
        if (const auto* s = std::get_if<messages::ShapeDescription>(&i))
          return progression::lay_path(*s, Rational(0), body::Vec3(0.0), body::Mat3(1.0));
      }
    }
  }
  throw std::runtime_error("no shape path");
}

// The floor point of a foot's toe sphere (the sphere farthest along the foot): a foot landing on
// its ball keeps it where the flat foot would have it (support_levels.cpp, raised_ankle).
body::Vec3 toe_point(const network::FigureResult& f, const messages::PoseRecord& p,
                     body::SegmentName foot) {
  const testing::PoseGeometry g{f.standard, p};
  const auto& surface = f.standard.segment(foot).surface;
  std::size_t toe = 0;
  for (std::size_t k = 1; k < surface.size(); ++k) {
    if (surface[k].origin.z > surface[toe].origin.z) toe = k;
  }
  const body::Vec3 c = g.sphere(foot, toe);
  return {c.x, c.y, 0.0};
}

// The largest distance between where each landing foot's toe sphere stands at its landing in
// `score` and in the same score with the path on the floor (the landings at 1, 2, ..., 5), each
// within `tolerance`.
double worst_landing(const std::string& score, double tolerance) {
  const auto hilly = testing::run_program(scaled(score, 1)),
             level = testing::run_program(scaled(score, 0));
  double worst = 0;
  for (int k = 1; k <= 5; ++k) {
    const auto foot = k % 2 == 1 ? body::SegmentName::right_foot : body::SegmentName::left_foot;
    const double d = glm::length(
        toe_point(hilly.figures[0], testing::pose_at(hilly.figures[0], Rational(k)), foot) -
        toe_point(level.figures[0], testing::pose_at(level.figures[0], Rational(k)), foot));
    EXPECT_LT(d, tolerance) << score << " landing at " << k;
    worst = std::max(worst, d);
  }
  return worst;
}

struct HeightRun {
  double worst = 0;           // the pelvis's largest difference from the path's height
  double extreme = 0;         // the pelvis's largest change from the level walk (signed)
  double cog_extreme = 0;     // the centre of gravity's
  double highest_sphere = 0;  // a supporting foot's highest sphere off the floor (heel lift)
  std::vector<double> error;  // per frame up to t = 5, the pelvis's difference from the height
};

// Runs `score` and the same on the floor, and checks frame by frame: the centre of gravity's x as
// on the level path, every supporting foot with a sphere on the floor, no sliding, the bones.
HeightRun run_heights(const std::string& score) {
  const auto hilly = testing::run_program(scaled(score, 1)),
             level = testing::run_program(scaled(score, 0));
  const auto& fd = hilly.figures[0];
  const auto& fl = level.figures[0];
  EXPECT_EQ(fd.poses.size(), fl.poses.size());
  const progression::LaidPath path = laid(score);
  const double x0 = at(fd.poses.front(), JointName::center_of_gravity).x;
  HeightRun out;
  for (std::size_t k = 0; k < std::min(fd.poses.size(), fl.poses.size()); ++k) {
    if (fd.poses[k].time > Rational(5)) break;  // §2.4: the last step ends over its foot
    const body::Vec3 hd = at(fd.poses[k], JointName::center_hip),
                     hl = at(fl.poses[k], JointName::center_hip);
    const double x = at(fd.poses[k], JointName::center_of_gravity).x;
    EXPECT_LT(std::abs(x - at(fl.poses[k], JointName::center_of_gravity).x), 1e-2)
        << testing::to_double(fd.poses[k].time);
    const double change = hd.z - hl.z, expected = path.height(x - x0);
    out.error.push_back(change - expected);
    out.worst = std::max(out.worst, std::abs(change - expected));
    if (std::abs(change) > std::abs(out.extreme)) out.extreme = change;
    const double cog = at(fd.poses[k], JointName::center_of_gravity).z -
                       at(fl.poses[k], JointName::center_of_gravity).z;
    if (std::abs(cog) > std::abs(out.cog_extreme)) out.cog_extreme = cog;
  }
  // The feet stay on the floor: every supporting foot has a sphere within 1 mm of it.
  for (const auto& p : fd.poses) {
    const testing::PoseGeometry g{fd.standard, p};
    for (auto [foot, name] : {std::pair{body::SegmentName::left_foot, "left_ankle:"},
                              std::pair{body::SegmentName::right_foot, "right_ankle:"}}) {
      bool supports = false;
      for (const auto& s : p.supports) supports = supports || s.rfind(name, 0) == 0;
      if (!supports) continue;
      double lowest = 1e9, highest = -1e9;
      for (std::size_t i = 0; i < g.spheres(foot); ++i) {
        lowest = std::min(lowest, g.sphere(foot, i).z - g.radius(foot, i));
        highest = std::max(highest, g.sphere(foot, i).z - g.radius(foot, i));
      }
      out.highest_sphere = std::max(out.highest_sphere, highest);
      EXPECT_LT(std::abs(lowest), 1e-3) << name << testing::to_double(p.time);
    }
  }
  EXPECT_GT(testing::expect_no_slide(fd), 250u);
  testing::expect_bone_lengths(fd);
  return out;
}

TEST(PathHeight, TheCentreOfGravitySinksAndRisesWithThePath) {
  // Chosen: the path's z is laid on the hips (the supporting leg's pendulum height): the pelvis
  // sinks by the path's depth where the centre of gravity is along it (within 7 mm: measured
  // 5.6 mm at worst, in the second step, where the pelvis lags the path's descent by that and
  // catches up by the third; elsewhere within 2 mm), the centre of gravity by most of it (the
  // knees come forward as they bend: the low walk's hips go down 4.7 cm, its centre of gravity
  // 4.0 cm).
  const HeightRun r = run_heights("dip_walk.score");
  for (std::size_t k = 0; k < r.error.size(); ++k) EXPECT_LT(std::abs(r.error[k]), 7e-3) << k;
  EXPECT_LT(r.extreme, -0.035);
  EXPECT_LT(r.cog_extreme, -0.03);
  std::printf(
      "path height (dip): pelvis within %.4f m of the path's height, deepest %.4f, centre of "
      "gravity deepest %.4f\n",
      r.worst, r.extreme, r.cog_extreme);
}

TEST(PathHeight, TheFeetLandWhereTheLevelWalksDo) {
  // Each landing's toe sphere within 1 cm of the level walk's on the rising path (a landing the
  // leg cannot reach flat comes down on its ball where the step length says). On the sinking
  // path no landing is shortened by the leg's reach; its landings differ from the level walk's
  // by up to 2.1 cm (measured; docs/progression.md, "Not done"): tested within 2.5 cm.
  const double rise = worst_landing("rise_walk.score", 1e-2),
               dip = worst_landing("dip_walk.score", 2.5e-2);
  std::printf(
      "path height: landings' toe spheres within %.4f m (rise), %.4f m (dip) of the level\n", rise,
      dip);
}

TEST(PathHeight, TheHipsRiseWithARisingPath) {
  // examples/rise_walk.score: the same path upside down (up 4 cm, within the high level's 8.2 cm
  // rise): the pelvis rises by the path's height where the centre of gravity is along it, the
  // supporting heels lifting where the legs cannot reach the floor flat from there; a landing
  // foot that cannot reach the floor flat from the raised hip lands on its ball where the step
  // length says (chosen; docs/progression.md, "Paths that rise"): tested within 1 cm.
  const HeightRun r = run_heights("rise_walk.score");
  for (std::size_t k = 0; k < r.error.size(); ++k) EXPECT_LT(std::abs(r.error[k]), 1e-2) << k;
  EXPECT_GT(r.extreme, 0.035);
  EXPECT_GT(r.cog_extreme, 0.03);
  std::printf(
      "path height (rise): pelvis within %.4f m of the path's height, highest %.4f, centre of "
      "gravity highest %.4f, a supporting foot's sphere up to %.4f\n",
      r.worst, r.extreme, r.cog_extreme, r.highest_sphere);
}

}  // namespace
}  // namespace labansim

namespace labansim::progression {
namespace {

TEST(LaidPath, KeepsThePathsHeightFromItsFirstPoint) {
  messages::ShapeDescription s;
  s.duration = Rational(2);
  s.kind = messages::DescriptionKind::movement;
  s.path = {{0, 0, 0.5}, {1, 0, 0.4}, {2, 0, 0.5}};
  const LaidPath p = lay_path(s, Rational(0), Vec3(0, 0, 0.9), Mat3(1.0));
  ASSERT_EQ(p.heights.size(), p.samples.size());
  EXPECT_NEAR(p.length(), 2.0, 1e-3);  // the floor projection's length
  EXPECT_NEAR(p.height(0), 0.0, 1e-12);
  EXPECT_NEAR(p.height(1.0), -0.1, 1e-3);
  EXPECT_NEAR(p.height(2.0), 0.0, 1e-9);
  EXPECT_NEAR(p.height(5.0), 0.0, 1e-9);  // beyond the end: the end's
  for (const auto& v : p.samples) EXPECT_EQ(v.z, 0.0);
}

}  // namespace
}  // namespace labansim::progression
