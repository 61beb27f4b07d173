#include "progression/stance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "progression/horizontal.hpp"

namespace labansim::progression {

using body::JointName;

namespace {

constexpr JointName kAnkles[] = {JointName::left_ankle, JointName::right_ankle};
// A turned knee or foot mends a small miss only (chosen: beyond 0.3, a metre and a radian
// summed, the search of place_planted is not tried; a failing one cost 49 placements).
constexpr double kMendable = 0.3;
// A crossed foot's heel lowers by at most this much a second from the lift it took in the cycle
// before (chosen: 1.25 rad/s, 0.05 rad a 0.04 s frame, about 1.2 cm at the heel; its admissible
// lifts are windows that alternated between frames: docs/progression.md, "Cross steps").
constexpr double kLowering = 1.25;

}  // namespace

Vec3 raised_ankle(const Foot& f, double rise) {
  // The heel lifts about the centre of the toe sphere (as at toe-off), so its floor point stays.
  const Vec3 pivot = f.spot + f.frame * f.toe;
  const Vec3 d = flat(pivot - f.spot);
  const Vec3 fwd = glm::length(d) > 1e-12 ? glm::normalize(d) : Vec3(1, 0, 0);
  return pivot + body::rotation_about(glm::cross(Vec3(0, 0, 1), fwd), rise) * (f.spot - pivot);
}

Mat3 raised_frame(const Foot& f, double rise) {
  const Vec3 d = flat(f.frame * f.toe);
  const Vec3 fwd = glm::length(d) > 1e-12 ? glm::normalize(d) : Vec3(1, 0, 0);
  return body::rotation_about(glm::cross(Vec3(0, 0, 1), fwd), rise) * f.frame;
}

bool place_planted(actors::BodyPort& port, const Leg& leg, const Vec3& spot, const Mat3& frame,
                   bool crossed, bool raised) {
  if (place_leg(port, leg, spot, frame)) return true;
  if (!crossed) return false;
  if (raised) {
    const auto& surface = port.segment(leg.foot).surface;
    Vec3 toe(0.0);
    double far = -1e300;
    for (const auto& sp : surface) {
      if (sp.origin.z > far) {
        far = sp.origin.z;
        toe = sp.origin;
      }
    }
    const Vec3 axis = frame * toe;
    if (glm::length(axis) > 1e-9) {
      for (int k = 1; k <= 8; ++k) {
        for (const double sense : {1.0, -1.0}) {
          const Mat3 turned = body::rotation_about(glm::normalize(axis), sense * 0.05 * k) * frame;
          if (place_leg(port, leg, spot, turned)) return true;
        }
      }
    }
  }
  for (int k = 1; k <= 16; ++k) {
    const double o = 0.05 * k;
    if (place_leg(port, leg, spot, frame, o) || place_leg(port, leg, spot, frame, -o)) return true;
  }
  return place_leg(port, leg, spot, frame);
}

Stance::Stance(const ProgressionContext& context) : context_(context) {}

void Stance::measure(actors::BodyPort& port) {
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  const Vec3 cog = port.position(JointName::center_of_gravity);
  for (JointName a : kAnkles) {
    Foot f;
    f.leg = leg_of(a);
    f.spot = port.position(a);
    f.frame = port.cross(f.leg.foot);
    f.flat_local = glm::transpose(stance) * f.frame;
    f.lateral = glm::dot(f.spot - cog, stance[1]);
    f.toe = glm::transpose(f.frame) * (toe_pivot(port, f.leg.foot) - f.spot);
    feet_[a] = f;
  }
}

void Stance::lift(JointName ankle) {
  Foot& f = feet_[ankle];
  f.planted = false;
  f.crossed = false;
  f.rise = 0;
  f.rise_from = 0;
}

Stance::HeelLift& Stance::heel_lift_of(JointName ankle) {
  HeelLift& memory = heel_lifts_[ankle];
  if (memory.cycle != context_.now) {
    memory.before = memory.now;
    memory.failed_before = memory.failed;
    memory.before_cycle = memory.cycle;
    memory.cycle = context_.now;
  }
  return memory;
}

std::vector<double> Stance::lifts_to_try(const Foot& f, const HeelLift* memory) const {
  // A foot that no lift placed in the cycle before and that cannot pivot (pivot_failed) starts
  // from that result: only the lifts 0.05 either side of it are tried (chosen: the full scan,
  // 20 placements each a MOVE by chain descent, failing again every cycle made an odd score
  // crawl; docs/performance.md, "Odd scores").
  const bool failing = memory != nullptr && memory->failed_before && f.pivot_failed;
  std::vector<double> lifts;
  if (failing) {
    for (const double d : {-0.05, 0.0, 0.05}) {
      const double phi = memory->before + d;
      if (phi > f.rise && phi <= 1.0 + 1e-9) lifts.push_back(phi);
    }
  } else {
    for (double phi = f.rise + 0.05; phi <= 1.0 + 1e-9; phi += 0.05) lifts.push_back(phi);
  }
  return lifts;
}

bool Stance::place_planted_foot(actors::BodyPort& port, const Foot& f) {
  // A support at high level stands on the balls of the feet (support_levels.hpp).
  Vec3 spot = f.rise > 0 ? raised_ankle(f, f.rise) : f.spot;
  Mat3 frame = f.rise > 0 ? raised_frame(f, f.rise) : f.frame;
  // A rear foot rolls onto its toes when the hip draws away or the ankle cannot bend far
  // enough (§2.4 toe-off): the heel lifts about the toe sphere's centre, so that its floor
  // point does not move. The least lift that the leg can take is found by bisection.
  const Vec3 hip = port.position(f.leg.hip);
  const double limit = context_.options.rear_reach * context_.figure.reach;
  const bool crossed = f.crossed;  // landed from a cross step (side_steps.hpp)
  // A crossed foot continues from its last lift: the least lift that works no lower than the
  // last cycle's less kLowering (its heel lowers smoothly rather than jumping between windows).
  double floor_lift = -1e300;
  HeelLift* memory = nullptr;
  if (crossed) {
    memory = &heel_lift_of(f.leg.ankle);
    if (memory->before >= 0)
      floor_lift =
          memory->before - kLowering * context_.seconds(context_.now - memory->before_cycle);
  }
  auto took = [&](double phi, bool failed) {
    if (memory == nullptr) return;
    memory->now = phi;
    memory->failed = failed;
  };
  if (floor_lift <= f.rise && glm::length(hip - spot) <= limit &&
      place_planted(port, f.leg, spot, frame, crossed)) {
    took(f.rise, false);
    return true;
  }
  const Vec3 pivot = f.spot + f.frame * f.toe;
  const Vec3 axis = glm::cross(Vec3(0, 0, 1), horizontal_unit(pivot - f.spot, Vec3(1, 0, 0)));
  auto lifted = [&](double phi, Vec3& p, Mat3& fr) {
    const Mat3 r = body::rotation_about(axis, phi);
    p = pivot + r * (f.spot - pivot);
    fr = r * f.frame;
  };
  // The least lift that works: scanned upward, then refined (the admissible lifts are a
  // window: too much lift meets the plantar flexion limit).
  auto residual = [&](double phi) {
    Vec3 p;
    Mat3 fr;
    lifted(phi, p, fr);
    if (glm::length(hip - p) > limit) return 1e9;
    const double r = leg_residual(port, f.leg, p, fr);
    if (r < 1e-6 || !crossed || r > kMendable) return r;
    return place_planted(port, f.leg, p, fr, true) ? 0.0 : r;
  };
  double lo = f.rise, hi = -1, best = 1e300, best_phi = f.rise;
  for (const double phi : lifts_to_try(f, memory)) {
    if (phi < floor_lift) {  // below the continuation's floor: not taken
      lo = phi;
      continue;
    }
    const double r = residual(phi);
    if (r < best) {
      best = r;
      best_phi = phi;
    }
    if (r < 1e-6) {
      hi = phi;
      break;
    }
    lo = phi;
  }
  const bool found = hi >= 0;
  if (!found) {
    hi = best_phi;  // nothing admissible: the lift that leaves the least undone
  } else {
    lo = std::max(lo, std::min(floor_lift, hi));
    for (int k = 0; k < 10; ++k) {
      const double mid = (lo + hi) / 2;
      (residual(mid) < 1e-6 ? hi : lo) = mid;
    }
  }
  lifted(hi, spot, frame);
  took(hi, !found);
  return place_planted(port, f.leg, spot, frame, crossed) || found;
}

bool Stance::behind_the_others(JointName ankle, const Vec3& spot, const Vec3& forward) const {
  bool behind = false;
  for (const auto& [a, g] : feet_) {
    if (a == ankle || !g.planted) continue;
    if (glm::dot(spot - g.spot, forward) >= 0) return false;
    behind = true;
  }
  return behind;
}

bool Stance::on_other_side(JointName joint, const Mat3& stance) const {
  const Foot& f = feet_.at(joint);
  const Vec3 left = glm::cross(Vec3(0, 0, 1), horizontal_unit(stance[0], Vec3(1, 0, 0)));
  bool other = false;
  for (const auto& [a, g] : feet_) {
    if (a == joint || !g.planted) continue;
    if (glm::dot(f.spot - g.spot, left) * f.lateral >= 0) return false;
    other = true;
  }
  return other;
}

void Stance::pivot_on_ball(actors::BodyPort& port, Foot& f) {
  // Chosen: the foot turns out behind, as a dancer's; the toe sphere, the only one on the
  // floor, stays (docs/progression.md, "Cross steps").
  if (place_planted_foot(port, f) || f.pivot_failed) return;
  const Foot kept = f;
  const Vec3 pivot = f.spot + f.frame * f.toe;
  for (int k = 1; k <= 16; ++k) {
    for (const double sense : {1.0, -1.0}) {
      const Mat3 q = body::rotation_about(Vec3(0, 0, 1), sense * 0.05 * k);
      f.spot = pivot + q * (kept.spot - pivot);
      f.frame = body::orthonormalized(q * kept.frame);
      if (place_planted_foot(port, f)) {
        return;
      }
    }
  }
  // None works: the foot stays as it was, and later cycles do not search again while it stands
  // (chosen: a search that failed, 33 leg placements, every cycle made odd scores crawl).
  f = kept;
  f.pivot_failed = true;
  place_planted_foot(port, f);
}

void Stance::place_planted_feet(actors::BodyPort& port) {
  const Vec3 forward = horizontal_unit(port.cross(body::SegmentName::whole_body)[0], Vec3(1, 0, 0));
  for (auto& [ankle, f] : feet_) {
    if (!f.planted) {
      f.pivot_failed = false;
      heel_lifts_.erase(ankle);
      continue;
    }
    if (f.crossed && f.rise > 0 && behind_the_others(ankle, f.spot, forward)) {
      pivot_on_ball(port, f);
    } else {
      place_planted_foot(port, f);
    }
  }
}

}  // namespace labansim::progression
