#include "progression/dispatch.hpp"

#include <algorithm>
#include <cmath>

#include "actors/body_geometry.hpp"
#include "actors/direction_vector.hpp"

namespace labansim::progression {

using body::JointName;
using body::Mat3;
using body::Vec3;
using messages::Rational;

namespace {

constexpr std::int64_t kDenominator = 1000000000;

Rational fraction_of(double x) {
  return Rational(std::llround(std::clamp(x, 0.0, 1.0) * static_cast<double>(kDenominator)),
                  kDenominator);
}

messages::CoordinateTriple triple(messages::Horizontal h, messages::Level l, messages::Sagittal s) {
  return messages::CoordinateTriple{h, l, s};
}

bool overlaps(const Rational& a0, const Rational& a1, const Rational& b0, const Rational& b1) {
  return a0 < b1 && b0 < a1;
}

}  // namespace

std::vector<PassedOn> passed_on(const messages::ProgressionStream& stream,
                                const std::vector<JointName>& supports) {
  struct Timed {
    messages::Agent agent;
    Rational start;
    const messages::Instruction* instruction;
  };
  std::vector<Timed> all;
  for (const auto& pi : stream.instructions) {
    for (const auto& sub : pi.action.substreams) {
      Rational t = pi.start;
      for (const auto& i : sub.instructions) {
        all.push_back({pi.agent, t, &i});
        t += messages::duration_of(i);
      }
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Timed& a, const Timed& b) { return a.start < b.start; });
  const auto is_support = [&](const messages::Agent& a) {
    const auto* j = std::get_if<JointName>(&a);
    return j && std::find(supports.begin(), supports.end(), *j) != supports.end();
  };
  std::vector<PassedOn> out;
  for (const Timed& x : all) {
    // §6.1: "Facing signs for a support joint are passed on to their respective processor
    // input streams."
    if (std::holds_alternative<messages::FacingSign>(*x.instruction) && is_support(x.agent)) {
      out.push_back(
          {x.agent, *x.instruction, {std::get<JointName>(x.agent), x.start, *x.instruction}});
      continue;
    }
    // §6.1: "Revolutions to the whole body change its orientation and introduce revolution
    // signs to the support joints unless these already exist."
    const auto* rev = std::get_if<messages::RevolutionSign>(x.instruction);
    if (!rev || !std::holds_alternative<messages::WholeBody>(x.agent)) continue;
    const Rational end = x.start + rev->duration;
    for (JointName j : supports) {
      const bool exists = std::any_of(all.begin(), all.end(), [&](const Timed& y) {
        const auto* a = std::get_if<JointName>(&y.agent);
        const auto* r = std::get_if<messages::RevolutionSign>(y.instruction);
        return a && *a == j && r && overlaps(y.start, y.start + r->duration, x.start, end);
      });
      if (exists) continue;
      messages::RevolutionSign introduced = *rev;
      // Chosen: the leg turns from its hip (a rigid ROTATE about the vertical through the hip
      // joint: the leg is back in line with the pelvis the body turned, and the foot has
      // turned with it); no placement modifier: the ankle processor's own cross.
      introduced.proximal_joint =
          j == JointName::left_ankle ? JointName::left_hip : JointName::right_hip;
      introduced.modifier.reset();
      out.push_back({x.agent, *x.instruction, {j, x.start, introduced}});
    }
  }
  return out;
}

messages::ModifiedCoordinateTriple direction_to(const Vec3& to, double full, double minimum,
                                                const messages::Surface& bend_surface) {
  using messages::Horizontal;
  using messages::Level;
  using messages::Sagittal;
  messages::ModifiedCoordinateTriple d;
  d.head = triple(Horizontal::place, Level::low, Sagittal::place);
  const double length = glm::length(to);
  if (length < 1e-12) return d;
  const Vec3 u = to / length;
  // In the sagittal plane first: from straight down toward forward (or backward) by the angle
  // of the point's projection on that plane, a fraction of the quarter turn between them.
  const double sagittal = std::hypot(u.x, u.z);
  if (sagittal > 1e-12) {
    const double angle = std::atan2(std::abs(u.x), -u.z);  // 0: down, pi/2: horizontal
    const Rational a = fraction_of(angle / (body::kPi / 2));
    if (a > Rational(0)) {
      d.tail.push_back(
          messages::AngularModifier{a, triple(Horizontal::place, Level::middle,
                                              u.x >= 0 ? Sagittal::forward : Sagittal::backward)});
    }
  }
  // Then sideways, perpendicular to that plane: the great circle toward left (right) is a
  // quarter turn from any direction of the sagittal plane.
  const double side = std::asin(std::clamp(std::abs(u.y), 0.0, 1.0));
  const Rational b = fraction_of(side / (body::kPi / 2));
  if (b > Rational(0)) {
    d.tail.push_back(messages::AngularModifier{
        b,
        triple(u.y >= 0 ? Horizontal::left : Horizontal::right, Level::middle, Sagittal::place)});
  }
  // §2.2.1 radial modifier: a bend of degree k puts the end at full - k (full - minimum).
  if (full - minimum > 1e-9 && length < full - 1e-9) {
    const Rational k = fraction_of((full - length) / (full - minimum));
    if (k > Rational(0)) {
      d.tail.push_back(messages::BendStretch{
          messages::BendStretchDescription{messages::BendStretchKind::bend, k}, bend_surface});
    }
  }
  return d;
}

Vec3 point_named(const messages::ModifiedCoordinateTriple& d, double full, double minimum,
                 messages::CoordinateConvention convention) {
  const auto r = actors::resolve_direction(d, convention, std::nullopt);
  if (!r.unit) return Vec3(0.0);
  return *r.unit * actors::radial_distance(r.radial, full, minimum, full);
}

Mat3 processor_cross(const Mat3& stance) {
  Vec3 forward = Vec3(stance[0].x, stance[0].y, 0.0);
  forward = glm::length(forward) > 1e-12 ? glm::normalize(forward) : Vec3(1, 0, 0);
  const Vec3 up(0, 0, 1);
  return Mat3(forward, glm::cross(up, forward), up);
}

messages::DirectionSign reaching_sign(const Vec3& to, JointName proximal, JointName joint,
                                      const Rational& duration, actors::BodyPort& port) {
  const auto chain = actors::body_path(port.rooting(), proximal, joint);
  const double full = actors::chain_length(port, chain);
  const double minimum = chain.size() > 2 ? actors::min_reach(port, chain) : full;
  // The bend covers the back of the leg (its intermediate joint's MOVE realises it).
  const messages::Surface back{{proximal, joint}, Rational(1, 2), Rational(1, 2)};
  messages::DirectionSign d;
  d.duration = duration;
  d.direction = direction_to(to, full, minimum, back);
  d.proximal_joint = proximal;
  d.kind = messages::DescriptionKind::position;
  return d;
}

}  // namespace labansim::progression
