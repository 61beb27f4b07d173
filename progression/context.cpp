#include "progression/context.hpp"

#include <algorithm>

#include "progression/shape_positions.hpp"

namespace labansim::progression {

using body::JointName;
using messages::to_double;

namespace {

const Rational kZero(0);
constexpr JointName kAnkles[] = {JointName::left_ankle, JointName::right_ankle};

Vec3 flat(const Vec3& v) { return {v.x, v.y, 0.0}; }

JointName agent_joint(const messages::Agent& a) {
  const auto* j = std::get_if<JointName>(&a);
  return j ? *j : JointName::center_of_gravity;
}

// An instruction of a support joint made of revolution signs only.
bool turns_only(const messages::ProgressionInstruction& pi) {
  if (!std::holds_alternative<JointName>(pi.agent)) return false;
  bool any = false;
  for (const auto& sub : pi.action.substreams) {
    for (const auto& i : sub.instructions) {
      if (!std::holds_alternative<messages::RevolutionSign>(i)) return false;
      any = true;
    }
  }
  return any;
}

// Chosen (the paper is silent): an instruction of revolution signs only for a support joint whose
// foot the plan made without such instructions has in the air at its start (a freed foot, or
// one in a swing) is a gesture of the lifted leg, not a support: it is left out of the plan
// (registers) and passed on to the joint's processor (docs/progression.md, "Revolution of a
// lifted foot").
messages::ProgressionStream without_lifted_turns(const messages::ProgressionStream& stream,
                                                 const Rational& preparation) {
  messages::ProgressionStream base = stream;
  std::erase_if(base.instructions, turns_only);
  const Plan p0 = plan_progression(base, {kAnkles[0], kAnkles[1]}, kZero, preparation);
  messages::ProgressionStream out = stream;
  std::erase_if(out.instructions, [&](const messages::ProgressionInstruction& pi) {
    if (!turns_only(pi)) return false;
    const JointName j = std::get<JointName>(pi.agent);
    return std::any_of(p0.swings.begin(), p0.swings.end(), [&](const Swing& s) {
      return s.joint == j && s.lift <= pi.start && (!s.land || pi.start < *s.land);
    });
  });
  return out;
}

// The landing time of the step's swing (not a jump's, not a freed foot's) of `joint` in the
// air at t, if any.
std::optional<Rational> step_swing_at(const Plan& plan, JointName joint, const Rational& t) {
  for (const auto& s : plan.swings) {
    if (s.joint == joint && s.kind != Between::jump && s.land && s.lift <= t && t < s.swing_end)
      return s.swing_end;
  }
  return std::nullopt;
}

// The direction signs in plan order.
std::vector<const messages::DirectionSign*> signs_of(const messages::ProgressionStream& stream,
                                                     const Plan& plan) {
  std::vector<const messages::DirectionSign*> out;
  for (const auto& sg : plan.signs) {
    const messages::DirectionSign* found = nullptr;
    for (const auto& pi : stream.instructions) {
      if (agent_joint(pi.agent) != sg.joint || pi.action.substreams.empty()) continue;
      Rational t = pi.start;
      for (const auto& i : pi.action.substreams.front().instructions) {
        if (t == sg.start && std::holds_alternative<messages::DirectionSign>(i))
          found = &std::get<messages::DirectionSign>(i);
        t += messages::duration_of(i);
      }
    }
    out.push_back(found);
  }
  return out;
}

// The revolutions of the support joints and the hips: every substream (a revolution beside the
// support sign, a concurrency, pivots too).
void read_joint_turns(ProgressionContext& c) {
  for (const auto& pi : c.stream.instructions) {
    const auto* joint = std::get_if<JointName>(&pi.agent);
    if (!joint) continue;
    for (const auto& sub : pi.action.substreams) {
      Rational t = pi.start;
      for (const auto& i : sub.instructions) {
        if (*joint == JointName::center_hip && std::holds_alternative<messages::FacingSign>(i))
          c.hip_twists.push_back({&i, t});  // the twist that faces the hips (hip_twist.hpp)
        if (const auto* r = std::get_if<messages::RevolutionSign>(&i)) {
          if (*joint == JointName::center_hip) {
            c.hip_twists.push_back({&i, t});  // §4.2.1 (hip_twist.hpp)
          } else if (const auto sw = step_swing_at(c.plan, *joint, t)) {
            // A revolution of a foot in a step's swing turns the foot as it swings to its
            // planned landing (steps.hpp; chosen: about the vertical through the ankle,
            // `current`, `stance` and `absolute` all read as current; what is left of it at the
            // landing is not done).
            const double sense = r->amount.sign == messages::RevolutionSense::clockwise ? -1 : 1;
            c.swing_turns.push_back(
                {*joint, t, std::min(t + r->duration, *sw),
                 sense * to_double(r->amount.magnitude) * 2 * body::kPi *
                     to_double(std::min(Rational(1), (*sw - t) / r->duration))});
          } else if (lifted_at(c.plan, *joint, t)) {
            // A revolution of a lifted foot turns the foot (a leg gesture): passed on to its
            // processor; only a supporting foot pivots the body (turns.hpp).
            c.passed_on.push_back({pi.agent, i, {*joint, t, i}});
          } else {
            c.pivots.push_back({r, t, *joint});
          }
        }
        t += messages::duration_of(i);
      }
    }
  }
}

// The whole body's instructions: every substream (a turn beside a shape path is written as a
// second one: turns.hpp).
std::vector<TimedInstruction> whole_body_of(const messages::ProgressionStream& stream) {
  std::vector<TimedInstruction> out;
  for (const auto& pi : stream.instructions) {
    if (!std::holds_alternative<messages::WholeBody>(pi.agent) || pi.action.substreams.empty())
      continue;
    for (const auto& sub : pi.action.substreams) {
      Rational t = pi.start;
      for (const auto& i : sub.instructions) {
        out.push_back({&i, t});
        t += messages::duration_of(i);
      }
    }
  }
  return out;
}

}  // namespace

Figure measure_figure(actors::BodyPort& port, const ProgressionOptions& options) {
  Figure f;
  f.measured = true;
  const Leg left = leg_of(JointName::left_ankle);
  f.leg_length = port.position(left.hip).z;
  f.reach = port.segment(left.thigh).distance + port.segment(left.shank).distance;
  f.step_length = options.step_fraction * f.leg_length;
  double far = -1e300;  // the toe sphere: the foot's farthest from the ankle (toe_pivot)
  for (const auto& sp : port.segment(left.foot).surface) {
    if (sp.origin.z > far) {
      far = sp.origin.z;
      f.toe_radius = sp.radius;
    }
  }
  return f;
}

ProgressionContext::ProgressionContext(const messages::ProgressionStream& s,
                                       const ProgressionOptions& o)
    : stream(s), options(o), kneels(kneel_signs(s)) {
  // The plan starts when the feet stop standing by the position shapes (shape_positions.hpp).
  plan = plan_progression(without_kneels(without_lifted_turns(stream, options.preparation), kneels),
                          {kAnkles[0], kAnkles[1]}, standing_until(stream), options.preparation);
  passed_on = progression::passed_on(stream, {kAnkles[0], kAnkles[1]});
  // §6.1 "introduce revolution signs to the support joints": not for a turn that a step takes
  // (turns.hpp): the processor pivots the supporting foot and turns the landing itself.
  std::erase_if(passed_on, [&](const PassedOn& p) {
    if (!std::holds_alternative<messages::WholeBody>(p.agent) ||
        !std::holds_alternative<messages::RevolutionSign>(p.original))
      return false;
    const Rational from = p.dispatch.start;
    const Rational to = from + messages::duration_of(p.original);
    return stepping_during(plan, from, to, from, to) > Rational(0) ||
           flying_during(plan, from, to, from, to) > Rational(0);
  });
  signs = signs_of(stream, plan);
  read_joint_turns(*this);
  whole_body = whole_body_of(stream);
}

const messages::DirectionSign* ProgressionContext::sign_at(std::size_t k) const {
  return k < signs.size() ? signs[k] : nullptr;
}

double ProgressionContext::seconds(const Rational& r) const {
  return to_double(r * options.seconds_per_unit);
}

Vec3 ProgressionContext::displacement_of(const messages::DirectionSign& d,
                                         actors::BodyPort& port) const {
  // The direction is read in the stance (the whole body's cross of axes).
  const messages::CoordinateTriple* t = std::get_if<messages::CoordinateTriple>(&d.direction);
  double factor = 1;
  if (!t) {
    const auto& m = std::get<messages::ModifiedCoordinateTriple>(d.direction);
    if (m.head) t = &*m.head;
    for (const auto& mod : m.tail) {
      const auto* b = std::get_if<messages::BendStretch>(&mod);
      if (!b) continue;
      const double deg = to_double(b->kind.degree);
      const bool shorter = b->kind.kind == messages::BendStretchKind::bend ||
                           b->kind.kind == messages::BendStretchKind::fold;
      factor *= shorter ? 1 - deg / 2 : 1 + deg / 2;  // chosen: a full bend halves the step
    }
  }
  if (!t) return Vec3(0.0);
  Vec3 local(0.0);
  if (t->sagittal == messages::Sagittal::forward) local.x = 1;
  if (t->sagittal == messages::Sagittal::backward) local.x = -1;
  if (t->horizontal == messages::Horizontal::left) local.y = 1;
  if (t->horizontal == messages::Horizontal::right) local.y = -1;
  if (glm::length(local) < 1e-12) return Vec3(0.0);
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  // The sagittal part a step length, the side part a side step's (side_steps.hpp).
  local = glm::normalize(local);
  local.x *= figure.step_length;
  local.y *= options.side_fraction * figure.leg_length;
  return flat(stance * local) * factor;
}

}  // namespace labansim::progression
