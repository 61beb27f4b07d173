// §6.2 balance: the progression processor's answer to the monitor's Balance message.
#include "progression/progression_processor.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::progression {

using body::JointName;
using messages::Rational;

namespace {

// §6.1: legs change the centre of gravity a little, so a few rounds settle both.
constexpr int kSettleRounds = 5;

Vec3 flat(const Vec3& v) { return {v.x, v.y, 0.0}; }

}  // namespace

messages::BalanceReport ProgressionProcessor::balance(const messages::Balance& b,
                                                      actors::BodyPort& port) {
  measure(port);
  messages::BalanceReport report;
  if (b.supports.empty()) return report;  // §6.2: in the air, no adjustment
  std::vector<JointName> joints;
  std::vector<Vec3> points;
  for (const auto& s : b.supports) {
    if (std::find(joints.begin(), joints.end(), s.joint) == joints.end()) joints.push_back(s.joint);
    points.push_back(s.point);
  }
  // Chosen: while a support sign is active its own path governs (the walk's double support
  // passes outside the polygon for a moment, as walking does).
  // Chosen: a kneel's own path governs too, from its start until its rise has ended (kneels.hpp).
  if (supported_at(context_.plan, b.time) || kneels_.governs(b.time)) return report;
  if (joints.size() == 1) {
    // §6.2: one support: "whether or not an adjustment is made depends on the time until the
    // next support instruction".
    const auto next = next_support_start(context_.plan, b.time);
    if (next && context_.seconds(*next - b.time) <= context_.options.balance_horizon) return report;
  }
  const auto hull = convex_hull(points);
  const Vec3 cog = port.position(JointName::center_of_gravity);
  if (inside(hull, cog)) return report;
  // §6.2: "balance is established by rotating the center of gravity (in a non-forbidden
  // direction) to bring its projection within the support line or polygon. The remainder of
  // the body is simply displaced horizontally": the body above the supports moves, the
  // supporting legs turn about their planted ankles.
  const Vec3 target = nearest_inside(hull, cog, 0.01);
  pass_on_.adopt_turns(b.time, port);  // what the feet's processors turned this cycle stays turned
  free_feet(port);
  for (int round = 0; round < kSettleRounds; ++round) {
    const Vec3 now = port.position(JointName::center_of_gravity);
    const Vec3 d = flat(target - now);
    if (glm::length(d) < 1e-9) break;
    port.move(JointName::center_of_gravity, now + d, JointName::center_of_gravity);
    steps_.place_feet(b.time, port);
  }
  hold_feet(port);
  report.adjusted = true;
  report.shift = flat(port.position(JointName::center_of_gravity) - cog);
  return report;
}

}  // namespace labansim::progression
