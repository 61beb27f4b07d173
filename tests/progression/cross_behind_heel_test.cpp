// The crossed foot behind (examples/cross_behind.score: the left foot steps right-backward
// behind the right one at 2 and supports until the end at 3): its heel lowers smoothly
// (docs/progression.md, "Cross steps").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::SegmentName;
using messages::Rational;

// The heel sphere of a foot: the one nearest the ankle along the foot (its Z runs toward the
// toes).
std::size_t heel_sphere(const body::BodyDataBase& standard, SegmentName foot) {
  const auto& surface = standard.segment(foot).surface;
  std::size_t heel = 0;
  for (std::size_t k = 1; k < surface.size(); ++k) {
    if (surface[k].origin.z < surface[heel].origin.z) heel = k;
  }
  return heel;
}

// How far the bottom of a sphere is above the floor.
double above_floor(const testing::PoseGeometry& g, SegmentName foot, std::size_t k) {
  return g.sphere(foot, k).z - g.radius(foot, k);
}

class CrossBehind : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    result_ = new network::SimulationResult(
        testing::run_program(testing::read_example("cross_behind.score")));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  static const network::FigureResult& figure() { return result_->figures[0]; }
  static network::SimulationResult* result_;
};
network::SimulationResult* CrossBehind::result_ = nullptr;

// From the landing at 2 to the end at 3 the crossed foot's heel sphere changes its height by at
// most 1.5 cm a frame (0.04 s), and the change reverses its sign at most once (chosen: its lift
// may first grow, the hip drawing away over the crossed foot, then lower; before: 8.9, 3.9, 8.5,
// 3.3 cm at 2.32-2.44).
TEST_F(CrossBehind, TheCrossedFootsHeelLowersSmoothly) {
  const auto& f = figure();
  ASSERT_GT(f.poses.size(), 60u);
  const std::size_t heel = heel_sphere(f.standard, SegmentName::left_foot);
  std::vector<double> h;
  std::vector<double> at;
  for (const auto& p : f.poses) {
    if (p.time < Rational(2)) continue;
    h.push_back(above_floor({f.standard, p}, SegmentName::left_foot, heel));
    at.push_back(testing::to_double(p.time));
  }
  ASSERT_GT(h.size(), 20u);
  double worst = 0;
  int reversals = 0;
  double last = 0;
  for (std::size_t k = 1; k < h.size(); ++k) {
    const double d = h[k] - h[k - 1];
    worst = std::max(worst, std::abs(d));
    EXPECT_LE(std::abs(d), 0.015) << at[k];
    if (std::abs(d) > 1e-4) {  // a change of less than 0.1 mm has no sign worth the name
      if (last != 0 && (d > 0) != (last > 0)) ++reversals;
      last = d;
    }
  }
  EXPECT_LE(reversals, 1);
  // It does lower: flat (within 1 mm) at the end, and lifted at the landing.
  EXPECT_LT(h.back(), 1e-3);
  EXPECT_GT(h.front(), 0.01);
  std::printf(
      "cross_behind: the crossed heel %.4f m up at 2, %.4f at the end; largest change "
      "%.4f m a frame, %d reversal(s)\n",
      h.front(), h.back(), worst, reversals);
}

TEST_F(CrossBehind, BonesKeepTheirLengths) { testing::expect_bone_lengths(figure()); }

}  // namespace
}  // namespace labansim
