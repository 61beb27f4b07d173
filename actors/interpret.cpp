#include "actors/interpret.hpp"

#include "support/overloaded.hpp"

#include <cmath>

#include "actors/body_geometry.hpp"
#include "actors/direction_vector.hpp"

namespace labansim::actors {
namespace {

using body::JointName;
using body::Vec3;

Interpretation refuse(std::string why) {
  Interpretation out;
  out.refused = std::move(why);
  return out;
}

/// The environment common to every kind; nullopt (and `why`) when the cross is degenerate.
std::optional<Environment> environment(const messages::OptionalBox<messages::PlacementModifier>& p,
                                       JointName joint, JointName fixed_end, ProcessorCross& cross,
                                       BodyPort& port, const InterpretOptions& o, std::string& why,
                                       body::Frame& frame) {
  const auto ref = cross_for(p, cross, fixed_end, port, o.convention, &why);
  if (!ref) return std::nullopt;
  const auto f = port.resolve(*ref);
  if (!f) return std::nullopt;
  frame = *f;
  Environment env;
  env.cross = *ref;
  env.fixed_end = fixed_end;
  env.augmented_scope_joint = fixed_end;
  env.current_position = body::from_room_point(frame, port.position(joint));
  return env;
}

Vec3 signed_axis(const Vec3& axis, messages::RevolutionSense sense) {
  // Right-hand rule: counterclockwise seen from the axis' tip is positive.
  return sense == messages::RevolutionSense::counterclockwise ? axis : -axis;
}

/// §4.1.3 registers for a surface that is to face a room direction.
std::optional<FacingRegisters> facing_registers(const messages::Surface& area,
                                                const Vec3& goal_room, Environment env,
                                                const body::Frame& frame, JointName joint,
                                                const Rational& duration, BodyPort& port,
                                                std::string& why) {
  const SurfacePoint sp = surface_point(port, area);
  if (sp.segment == body::SegmentName::room) {
    why = "the facing surface has no body part";
    return std::nullopt;
  }
  const JointName moved = port.segment(sp.segment).distal;
  if (!port.rooting().is_proximal_to(env.fixed_end, moved)) {
    why = std::string("the surface's segment does not turn from ") +
          std::string(body::name(env.fixed_end));
    return std::nullopt;
  }
  FacingRegisters r;
  r.joint = joint;
  r.env = std::move(env);
  r.duration = r.duration_remaining = duration;
  r.segment = sp.segment;
  const body::Mat3 c = port.cross(sp.segment);
  r.action.area = glm::transpose(c) * sp.normal;
  r.action.goal = body::from_room_direction(frame, glm::normalize(goal_room));
  const auto axis = facing_axis(r.action.area, glm::transpose(c) * glm::normalize(goal_room));
  r.action.axis = axis.value_or(Vec3(0, 0, 1));
  return r;
}

Interpretation interpret_revolution(const messages::RevolutionSign& s, JointName joint,
                                    ProcessorCross& cross, BodyPort& port,
                                    const InterpretOptions& o) {
  if (!port.rooting().is_proximal_to(s.proximal_joint, joint))
    return refuse("the proximal joint is not toward the root from the processor's joint");
  std::string why;
  body::Frame frame;
  auto env = environment(s.modifier, joint, s.proximal_joint, cross, port, o, why, frame);
  if (!env) return refuse(why);
  Vec3 axis;
  if (const auto* d = std::get_if<messages::DirectionDescription>(&s.axis)) {
    const auto r = resolve_direction(*d, o.convention, std::nullopt);
    if (!r.unit) return refuse("the revolution axis names no direction");
    axis = *r.unit;
  } else {
    const auto& seg = std::get<messages::Segment>(s.axis);
    const Vec3 v = port.position(seg.distal) - port.position(seg.proximal);
    if (glm::length(v) < 1e-9) return refuse("the revolution axis segment has no length");
    axis = body::from_room_direction(frame, glm::normalize(v));
  }
  axis = signed_axis(axis, s.amount.sign);
  const double angle = 2 * body::kPi * boost::rational_cast<double>(s.amount.magnitude);
  Interpretation out;
  if (s.amount.origin == messages::RevolutionOrigin::current) {
    RevolutionRegisters r;
    r.joint = joint;
    r.env = *env;
    r.duration = r.duration_remaining = s.duration;
    r.axis = axis;
    r.change_remaining = angle;
    r.revolution_modifier = s.kind;
    out.registers.push_back(r);
    return out;
  }
  // §4.1.2: stance or absolute -> a facing sign of the part's front toward the direction
  // `amount` away from the stance's (or the room's) front about the axis.
  const Vec3 axis_room = body::to_room_direction(frame, axis);
  const Vec3 front = s.amount.origin == messages::RevolutionOrigin::stance
                         ? Vec3(port.cross(body::SegmentName::whole_body)[0])
                         : Vec3(1, 0, 0);
  const Vec3 goal = body::rotation_about(axis_room, angle) * front;
  const messages::Surface area{{s.proximal_joint, joint}, Rational{1, 2}, Rational{0}};
  auto f = facing_registers(area, goal, *env, frame, joint, s.duration, port, why);
  if (!f) return refuse(why);
  f->facing_modifier = s.kind;
  out.registers.push_back(*f);
  out.notes.push_back("revolution from stance/absolute interpreted as a facing of the front");
  return out;
}

Interpretation interpret_facing(const messages::FacingSign& s, JointName joint,
                                ProcessorCross& cross, BodyPort& port, const InterpretOptions& o) {
  std::string why;
  body::Frame frame;
  // §4.1.3: "Since a fixed end is not provided in the facing sign, the joint processor itself
  // is used."
  auto env = environment(s.modifier, joint, joint, cross, port, o, why, frame);
  if (!env) return refuse(why);
  const SurfacePoint sp = surface_point(port, s.area);
  const auto r =
      resolve_direction(s.direction, o.convention, body::from_room_direction(frame, sp.normal));
  if (!r.unit) return refuse("the facing names no direction");
  auto f = facing_registers(s.area, body::to_room_direction(frame, *r.unit), *env, frame, joint,
                            s.duration, port, why);
  if (!f) return refuse(why);
  Interpretation out;
  out.registers.push_back(*f);
  return out;
}

Interpretation interpret_shape(const messages::ShapeDescription& s, JointName joint,
                               ProcessorCross& cross, BodyPort& port, const InterpretOptions& o) {
  if (!port.rooting().is_proximal_to(s.proximal_joint, joint))
    return refuse("the proximal joint is not toward the root from the processor's joint");
  std::string why;
  body::Frame frame;
  auto env = environment(s.modifier, joint, s.proximal_joint, cross, port, o, why, frame);
  if (!env) return refuse(why);
  ShapeRegisters r;
  r.joint = joint;
  r.env = *env;
  r.duration = r.duration_remaining = s.duration;
  r.action.kind = s.kind;
  if (s.path.size() < 2) return refuse("a shape needs at least two points");
  const Vec3 p0(s.path[0].x, s.path[0].y, s.path[0].z);
  for (const auto& v : s.path) r.action.configuration.points.push_back(Vec3(v.x, v.y, v.z) - p0);
  if (o.shape_paths == ShapePaths::cubic)
    r.action.configuration.points = catmull_rom(r.action.configuration.points);
  const double length = r.action.configuration.length();
  if (length < 1e-12) return refuse("the shape's path has no length");
  if (s.kind == messages::DescriptionKind::position) {
    // §4.2.1: "The arc length of the shape can be compared to the total body length between
    // the joint processor and the fixed end ... so that the distances involved are easily
    // scaled."
    const double scale =
        chain_length(port, body_path(port.rooting(), s.proximal_joint, joint)) / length;
    for (auto& p : r.action.configuration.points) p *= scale;
  } else {
    for (auto& p : r.action.configuration.points) p += env->current_position;
  }
  Interpretation out;
  out.registers.push_back(r);
  return out;
}

}  // namespace

std::optional<Vec3> facing_axis(const Vec3& area, const Vec3& goal, const Vec3& segment_z,
                                const Vec3& segment_x) {
  const Vec3 a = glm::normalize(area), g = glm::normalize(goal);
  const Vec3 c = glm::cross(a, g);
  if (glm::length(c) > 1e-9) return glm::normalize(c);
  if (glm::dot(a, g) > 0) return std::nullopt;  // "the joint has achieved the facing goal"
  for (const Vec3& preferred : {segment_z, segment_x}) {
    const Vec3 p = preferred - glm::dot(preferred, a) * a;
    if (glm::length(p) > 1e-9) return glm::normalize(p);
  }
  return body::any_perpendicular(a);
}

Interpretation interpret(const messages::Instruction& instruction, JointName joint,
                         ProcessorCross& cross, BodyPort& port, const InterpretOptions& options) {
  return std::visit(Overloaded{[&](const messages::DirectionSign& s) {
                                 return interpret_direction(s, joint, cross, port, options);
                               },
                               [&](const messages::RevolutionSign& s) {
                                 return interpret_revolution(s, joint, cross, port, options);
                               },
                               [&](const messages::FacingSign& s) {
                                 return interpret_facing(s, joint, cross, port, options);
                               },
                               [&](const messages::ShapeDescription& s) {
                                 return interpret_shape(s, joint, cross, port, options);
                               },
                               [](const messages::NullInstruction&) { return Interpretation{}; }},
                    instruction);
}

}  // namespace labansim::actors
