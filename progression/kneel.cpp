#include "progression/kneel.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::progression {

using body::JointName;

namespace {

Rational first_length(const messages::ProgressionInstruction& pi) {
  Rational d(0);
  if (pi.action.substreams.empty()) return d;
  for (const auto& i : pi.action.substreams.front().instructions) d += messages::duration_of(i);
  return d;
}

}  // namespace

bool is_knee(JointName j) { return j == JointName::left_knee || j == JointName::right_knee; }

JointName ankle_of_knee(JointName knee) {
  return knee == JointName::right_knee ? JointName::right_ankle : JointName::left_ankle;
}

std::vector<KneelSign> kneel_signs(const messages::ProgressionStream& stream) {
  std::vector<KneelSign> out;
  for (const auto& pi : stream.instructions) {
    const auto* j = std::get_if<JointName>(&pi.agent);
    if (!j || !is_knee(*j) || pi.action.substreams.empty()) continue;
    Rational t = pi.start;
    for (const auto& i : pi.action.substreams.front().instructions) {
      const Rational d = messages::duration_of(i);
      if (std::holds_alternative<messages::DirectionSign>(i))
        out.push_back({*j, ankle_of_knee(*j), t, t + d, std::nullopt, std::nullopt});
      t += d;
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const KneelSign& a, const KneelSign& b) { return a.start < b.start; });
  // The rise: the first instruction of the leg's ankle at or after the kneel's end, before the
  // same knee kneels again.
  for (std::size_t k = 0; k < out.size(); ++k) {
    std::optional<Rational> limit;
    for (std::size_t n = k + 1; n < out.size(); ++n) {
      if (out[n].knee == out[k].knee) {
        limit = out[n].start;
        break;
      }
    }
    for (const auto& pi : stream.instructions) {
      const auto* j = std::get_if<JointName>(&pi.agent);
      if (!j || *j != out[k].ankle || pi.start < out[k].end) continue;
      if (limit && pi.start >= *limit) continue;
      if (!out[k].rise_start || pi.start < *out[k].rise_start) {
        out[k].rise_start = pi.start;
        out[k].rise_end = pi.start + first_length(pi);
      }
    }
  }
  return out;
}

messages::ProgressionStream without_kneels(const messages::ProgressionStream& stream,
                                           const std::vector<KneelSign>& kneels) {
  messages::ProgressionStream out = stream;
  std::erase_if(out.instructions, [&](const messages::ProgressionInstruction& pi) {
    const auto* j = std::get_if<JointName>(&pi.agent);
    if (!j) return false;
    if (is_knee(*j)) return true;
    return std::any_of(kneels.begin(), kneels.end(), [&](const KneelSign& k) {
      return k.ankle == *j && k.rise_start && *k.rise_start == pi.start;
    });
  });
  return out;
}

LowerLegTurn lower_leg_turn(actors::BodyPort& port, const Leg& leg, const Vec3& left,
                            const Vec3& knee0) {
  struct Ball {
    Vec3 rel;
    double r;
  };
  std::vector<Ball> knee_ball, foot_balls;
  {
    const auto& shank = port.segment(leg.shank).surface;
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < shank.size(); ++i) {
      if (shank[i].origin.z < shank[nearest].origin.z) nearest = i;
    }
    if (!shank.empty())
      knee_ball.push_back(
          {port.point_on(leg.shank, shank[nearest].origin) - knee0, shank[nearest].radius});
    for (const auto& sp : port.segment(leg.foot).surface)
      foot_balls.push_back({port.point_on(leg.foot, sp.origin) - knee0, sp.radius});
  }
  auto lowest = [&](const std::vector<Ball>& balls, double psi) {
    const Mat3 r = body::rotation_about(left, psi);
    double low = 1e300;
    for (const auto& b : balls) low = std::min(low, (r * b.rel).z - b.r);
    return low;
  };
  auto gap = [&](double psi) { return lowest(knee_ball, psi) - lowest(foot_balls, psi); };
  double psi = body::kPi / 2;
  for (double lo = 0; lo < 3.0 && !knee_ball.empty() && !foot_balls.empty(); lo += 0.01) {
    if (gap(lo) > 0 && gap(lo + 0.01) <= 0) {
      double a = lo, b = lo + 0.01;
      for (int n = 0; n < 50; ++n) ((gap((a + b) / 2) > 0) ? a : b) = (a + b) / 2;
      psi = (a + b) / 2;
      break;
    }
  }
  return {psi, knee_ball.empty() ? 0.0 : -lowest(knee_ball, psi)};
}

}  // namespace labansim::progression
