#include "actors/cross_of_axes.hpp"

#include "support/overloaded.hpp"

#include "actors/body_geometry.hpp"
#include "actors/direction_vector.hpp"

namespace labansim::actors {
namespace {

body::Direction stance_forward() {
  return body::FixedDirection{body::LocalVector{body::SegmentName::whole_body, {1, 0, 0}}};
}
body::Direction gravity_up() { return body::FixedDirection{body::AbsoluteVector{{0, 0, 1}}}; }

body::Vec3 room_point_of(const messages::DirectionDescription& d,
                         messages::CoordinateConvention convention) {
  const auto r = resolve_direction(d, convention, std::nullopt);
  return r.unit.value_or(body::Vec3(0.0));  // 1 m from the room origin (our choice)
}

body::Direction direction_of(const messages::OrientationDesc& o, BodyPort& port,
                             messages::CoordinateConvention convention,
                             const std::optional<body::Vec3>& path_tangent) {
  return std::visit(
      Overloaded{[&](const messages::SpaceOrientation& s) -> body::Direction {
                   return body::FixedDirection{body::AbsoluteVector{
                       room_point_of(s.to, convention) - room_point_of(s.from, convention)}};
                 },
                 [](const messages::BodyOrientation& b) -> body::Direction {
                   return body::BodyDirection{b.from, b.to};
                 },
                 [&](const messages::PerpendicularOrientation& p) -> body::Direction {
                   const SurfacePoint sp = surface_point(port, p.surface);
                   const body::Vec3 local = glm::transpose(port.cross(sp.segment)) * sp.normal;
                   return body::FixedDirection{body::LocalVector{sp.segment, local}};
                 },
                 [&](const messages::LineOfDirection& l) -> body::Direction {
                   // §4.1.1 `tangent: (real; real)`: the current path's tangent in the floor, fixed
                   // at interpretation; without a path yet (or no flag), the stance's line.
                   if (l.tangent && path_tangent)
                     return body::TangentDirection{path_tangent->x, path_tangent->y};
                   return stance_forward();
                 }},
      o);
}

}  // namespace

body::Reference default_cross(body::JointName fixed_end) {
  body::Reference r;
  r.origin = fixed_end;
  r.up = gravity_up();
  r.forward = stance_forward();
  return r;
}

ProcessorCross initial_cross(body::JointName fixed_end) {
  return ProcessorCross{default_cross(fixed_end), true};
}

body::Vec3 end_tangent(const DirectionRegisters& r) {
  if (const auto* p = std::get_if<PositionDestination>(&r.goal)) {
    const body::Vec3& from = r.env.current_position;
    if (p->path == PathKind::straight) return p->to - from;
    // NVRI's rotation (interpolation.cpp): about from x to, or the given axis when opposed.
    const body::Vec3 c = glm::cross(from, p->to);
    if (glm::length(c) > 1e-9 * glm::length(from) * glm::length(p->to))
      return glm::cross(glm::normalize(c), p->to);
    if (p->axis && glm::dot(from, p->to) < 0) return glm::cross(*p->axis, p->to);
    return body::Vec3(0.0);
  }
  const auto& m = std::get<MovementDestination>(r.goal);
  return m.hold ? body::Vec3(0.0) : m.toward;
}

void record_path_tangent(const DirectionRegisters& r, const body::Frame& frame,
                         ProcessorCross& cross) {
  body::Vec3 t = body::to_room_direction(frame, end_tangent(r));
  t.z = 0;  // "given as a vector in the plane of the floor"
  if (glm::length(t) > 1e-9) cross.path_tangent = glm::normalize(t);
}

std::optional<body::Reference> cross_from_placement(const messages::PlacementModifier& p,
                                                    body::JointName fixed_end, BodyPort& port,
                                                    messages::CoordinateConvention convention,
                                                    std::string* why,
                                                    const std::optional<body::Vec3>& path_tangent) {
  body::Reference r;
  std::visit(
      Overloaded{
          [&](const messages::InternalOrigin& o) {
            std::visit(Overloaded{[&](body::JointName j) { r.origin = j; },
                                  [&](const messages::Surface& s) {
                                    const SurfacePoint sp = surface_point(port, s);
                                    r.origin = body::LocalVector{sp.segment, {0, 0, sp.along}};
                                  },
                                  [&](const messages::WholeBody&) { r.origin = fixed_end; }},
                       o.locus);
          },
          [&](const messages::ExternalOrigin& o) {
            std::visit(
                Overloaded{[&](const messages::DirectionDescription& d) {
                             r.origin = body::AbsoluteVector{room_point_of(d, convention)};
                           },
                           [&](const messages::WholeRoom&) { r.origin = body::AbsoluteVector{}; }},
                o.locus);
          }},
      p.origin);
  const auto& axes = p.orientation;
  int given = 0;
  if (axes.right_left)
    r.left = direction_of(*axes.right_left, port, convention, path_tangent), ++given;
  if (axes.low_high) r.up = direction_of(*axes.low_high, port, convention, path_tangent), ++given;
  if (axes.backward_forward)
    r.forward = direction_of(*axes.backward_forward, port, convention, path_tangent), ++given;
  if (given < 2 && !r.up) r.up = gravity_up(), ++given;
  if (given < 2 && !r.forward) r.forward = stance_forward();
  if (!port.resolve(r)) {
    if (why) *why = "the placement modifier's axes are degenerate (two independent axes needed)";
    return std::nullopt;
  }
  return r;
}

std::optional<body::Reference> cross_for(const messages::OptionalBox<messages::PlacementModifier>& p,
                                         ProcessorCross& current, body::JointName fixed_end,
                                         BodyPort& port, messages::CoordinateConvention convention,
                                         std::string* why) {
  if (p) {
    auto r = cross_from_placement(*p, fixed_end, port, convention, why, current.path_tangent);
    if (r) {
      current.reference = *r;
      current.is_default = false;
    }
    return r;
  }
  if (current.is_default) current.reference = default_cross(fixed_end);
  if (!port.resolve(current.reference)) {
    if (why) *why = "the processor's cross of axes is degenerate";
    return std::nullopt;
  }
  return current.reference;
}

}  // namespace labansim::actors
