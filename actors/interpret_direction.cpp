// §4.1.1 interpretation of a direction sign: destination, environment, deviations, and the
// bends of inclusions and intermediate-joints modifiers (docs/execution.md, "Direction signs").
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "actors/body_geometry.hpp"
#include "actors/direction_vector.hpp"
#include "actors/interpret.hpp"

namespace labansim::actors {
namespace {

using body::JointName;
using body::Vec3;

struct Context {
  const messages::DirectionSign& sign;
  JointName joint;
  BodyPort& port;
  const InterpretOptions& o;
  body::Frame frame;
  std::vector<JointName> chain;  // fixed end ... joint
  double full = 0;               // the chain's straight length
  Vec3 travel_room{0.0};         // the direction of travel (room, unit or zero)
};

double degree_fraction(messages::Degree d, double greater, double normal, double lesser) {
  return d == messages::Degree::greater ? greater : d == messages::Degree::lesser ? lesser : normal;
}

/// A bend of the segment from `location` to `distal` toward the room direction `toward`.
Bend make_bend(Context& c, JointName location, JointName distal, const Vec3& toward, Rational begin,
               Rational duration, std::optional<Rational> achieve, BendRole role) {
  Bend b;
  b.location = location;
  b.distal = distal;
  const auto seg = body::segment_between(location, distal);
  const body::SegmentName ref =
      seg ? c.port.segment(*seg).reference : body::SegmentName::whole_body;
  b.surface = body::LocalVector{ref, glm::transpose(c.port.cross(ref)) * toward};
  b.begin = begin;
  b.duration = duration;
  b.achieve = achieve;
  b.role = role;
  return b;
}

void position_destination(Context& c, DirectionRegisters& r, const ResolvedDirection& d,
                          Interpretation& out) {
  const Vec3 current = r.env.current_position;
  const bool nil_head =
      std::holds_alternative<messages::ModifiedCoordinateTriple>(c.sign.direction) &&
      !std::get<messages::ModifiedCoordinateTriple>(c.sign.direction).head;
  const double minimum = min_reach(c.port, c.chain);
  const double start = nil_head ? glm::length(current) : c.full;
  const double distance = radial_distance(d.radial, c.full, minimum, start);
  PositionDestination p;
  p.to = d.unit ? *d.unit * distance : Vec3(0.0);
  const bool zero = glm::length(current) < 1e-9 || glm::length(p.to) < 1e-9;
  p.arc = zero ? 0.0 : body::angle_between(current, p.to);
  constexpr double eps = 1e-9;
  if (p.arc < eps) {
    p.path = PathKind::straight;  // §4.2.1: Δ = 0 -> straight (NVLI)
  } else if (p.arc <= body::kPi / 2 + eps) {
    p.path = PathKind::radial;  // §4.2.1: 0° < Δ <= 90° -> radial (NVRI)
  } else if (p.arc < body::kPi - 1e-6) {
    // §4.2.1: 90° <= Δ < 180° -> straight, a slight deviation, bends of intermediate joints.
    p.path = PathKind::straight;
    const Vec3 chord = glm::normalize(p.to - current);
    Vec3 out_dir = (current + p.to) / 2.0;
    out_dir -= glm::dot(out_dir, chord) * chord;
    out_dir =
        glm::length(out_dir) > 1e-9 ? glm::normalize(out_dir) : body::any_perpendicular(chord);
    // "(depending on joints and position)", our reading (docs/execution.md): the slight bump,
    // or more when the chord passes nearer the fixed end than the chain can fold (its minimum
    // reach, from the intermediate joints' stop functions): then the path's middle is lifted
    // onto that distance.
    const Vec3 mid = (current + p.to) / 2.0;
    const double along = glm::dot(mid, chord), across = std::max(0.0, glm::dot(mid, out_dir));
    const double needed = std::sqrt(std::max(0.0, minimum * minimum - along * along)) - across;
    p.deviation_peak = out_dir * std::max(c.o.straight_path_deviation * c.full, needed);
    r.modifiers.deviation.pieces.push_back({Rational{0}, c.sign.duration, p.deviation_peak});
    for (std::size_t i = 1; i + 1 < c.chain.size(); ++i)
      r.modifiers.bends.push_back(make_bend(c, c.chain[i], c.chain[i + 1], Vec3(0.0), Rational{0},
                                            c.sign.duration, std::nullopt, BendRole::intermediate));
  } else {
    // Δ = 180° (the paper leaves it out): radial, through the cross's forward direction (or
    // its up when the joint lies along forward). Our choice, docs/execution.md.
    p.path = PathKind::radial;
    const Vec3 u = glm::normalize(current);
    for (const Vec3& via : {Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0)}) {
      const Vec3 a = glm::cross(u, via);
      if (glm::length(a) > 1e-6) {
        p.axis = glm::normalize(a);
        break;
      }
    }
    out.notes.push_back("arc of 180°: radial path through the cross's forward direction");
  }
  // Radial modifiers bend the intermediate joints toward the covered surface.
  for (const auto& rc : d.radial) {
    if (c.chain.size() < 3) {
      out.notes.push_back("a radial modifier on a one-segment chain changes nothing");
      continue;
    }
    const SurfacePoint sp = surface_point(c.port, rc.surface);
    const bool cover =
        rc.kind == messages::BendStretchKind::bend || rc.kind == messages::BendStretchKind::fold;
    for (std::size_t i = 1; i + 1 < c.chain.size(); ++i)
      r.modifiers.bends.push_back(make_bend(c, c.chain[i], c.chain[i + 1],
                                            cover ? sp.normal : -sp.normal, Rational{0},
                                            c.sign.duration, std::nullopt, BendRole::intermediate));
  }
  c.travel_room = glm::length(p.to - current) > 1e-9
                      ? body::to_room_direction(c.frame, glm::normalize(p.to - current))
                      : Vec3(0.0);
  r.goal = p;
}

void movement_destination(Context& c, DirectionRegisters& r, const ResolvedDirection& d) {
  MovementDestination m;
  m.from = r.env.current_position;
  if (!d.unit) {
    m.hold = true;  // §4.2.2: no direction -> a hold
  } else {
    double magnitude = std::min(c.o.movement_rate * boost::rational_cast<double>(c.sign.duration),
                                c.o.max_movement * c.full);
    // §4.2.2 "an appropriate modification of the default by a bend or stretch indication".
    for (const auto& rc : d.radial) {
      const bool shorter =
          rc.kind == messages::BendStretchKind::bend || rc.kind == messages::BendStretchKind::fold;
      magnitude *= shorter ? 1 - rc.degree / 2 : 1 + rc.degree / 2;
    }
    m.toward = *d.unit * magnitude;
    c.travel_room = body::to_room_direction(c.frame, *d.unit);
  }
  r.goal = m;
}

void deviations(Context& c, DirectionRegisters& r) {
  Rational t{0};
  for (const auto& dv : c.sign.modifiers.deviations) {
    const auto u = resolve_direction(dv.direction, c.o.convention, std::nullopt).unit;
    const double k = degree_fraction(dv.degree, c.o.deviation_greater, c.o.deviation_normal,
                                     c.o.deviation_lesser);
    if (u) r.modifiers.deviation.pieces.push_back({t, dv.duration, *u * (k * c.full)});
    t += dv.duration;
  }
}

void inclusions(Context& c, DirectionRegisters& r, Interpretation& out) {
  const auto& rooting = c.port.rooting();
  for (const auto& inc : c.sign.modifiers.inclusions) {
    const Rational achieve = inc.degree == messages::Degree::greater  ? c.o.inclusion_greater
                             : inc.degree == messages::Degree::lesser ? c.o.inclusion_lesser
                                                                      : c.o.inclusion_normal;
    for (JointName j : inc.part_list) {
      if (std::find(c.chain.begin() + 1, c.chain.end(), j) != c.chain.end()) {
        out.notes.push_back(std::string(body::name(j)) +
                            " is between the fixed end and the joint: the MOVE bends it");
        continue;
      }
      const auto parent = rooting.parent(j);
      if (!parent) {
        out.notes.push_back(std::string(body::name(j)) + " is the root: nothing bends it");
        continue;
      }
      // Including joint J moves J: the joint toward the root from it bends toward the travel.
      r.modifiers.bends.push_back(make_bend(c, *parent, j, c.travel_room, inc.delay,
                                            c.sign.duration - inc.delay, achieve,
                                            BendRole::inclusion));
      // The augmented scope joint: the nearest joint toward the root common to both.
      const auto path = body_path(rooting, r.env.augmented_scope_joint, *parent);
      JointName top = r.env.augmented_scope_joint;
      for (JointName k : path)
        if (rooting.depth(k) < rooting.depth(top)) top = k;
      r.env.augmented_scope_joint = top;
    }
  }
}

/// A small bend toward `toward` over the first half of [begin, begin + w], cancelled over the
/// second half (§4.1.1: "small bending movements followed by bends in the opposite sense").
void bend_and_cancel(Context& c, DirectionRegisters& r, JointName location, JointName distal,
                     const Vec3& toward, Rational begin, Rational w, Rational achieve) {
  r.modifiers.bends.push_back(
      make_bend(c, location, distal, toward, begin, w / 2, achieve, BendRole::succession));
  r.modifiers.bends.push_back(make_bend(c, location, distal, toward, begin + w / 2, w / 2,
                                        Rational{0}, BendRole::succession));
}

// A surface's point leads (or follows) by its place along its segment (our choice, the paper
// is silent; docs/execution.md): the bend that makes a point foremost in the travel tilts the
// segment's far end toward the travel when the point lies in the far half (as a joint at the
// end does), the near end when it lies in the near half, by (2u - 1) of the succession bend for
// the point at u of the segment from its articulation. A point at the middle gets no bend.
struct SurfaceBend {
  JointName location;
  JointName distal;
  double sign;
  Rational achieve;
};

std::optional<SurfaceBend> surface_bend(Context& c, const messages::Surface& surface) {
  const SurfacePoint sp = surface_point(c.port, surface);
  if (sp.segment == body::SegmentName::room) return std::nullopt;
  const JointName j = c.port.segment(sp.segment).distal;
  const auto p = c.port.rooting().parent(j);
  if (!p) return std::nullopt;
  const Vec3 a = c.port.position(*p), b = c.port.position(j);
  const double length = glm::length(b - a);
  const double u =
      length > 1e-12 ? std::clamp(glm::dot(sp.point - a, b - a) / (length * length), 0.0, 1.0) : 1;
  // The size in 1/1024 steps: a bend fraction is a Rational register (docs/execution.md).
  const auto steps = static_cast<std::int64_t>(std::llround(std::abs(2 * u - 1) * 1024));
  if (steps == 0) return std::nullopt;
  return SurfaceBend{*p, j, u > 0.5 ? 1.0 : -1.0, c.o.succession_bend * Rational{steps, 1024}};
}

// A register the processor generated, with its delay after the direction sign's start.
struct Generated {
  Registers registers;
  Rational delay;
};

void intermediate_joints(Context& c, DirectionRegisters& r, Interpretation& out,
                         std::vector<Generated>& generated) {
  const auto& rooting = c.port.rooting();
  for (const auto& ij : c.sign.modifiers.intermediate_joints) {
    const Rational w = c.sign.duration - ij.delay;
    const auto* lead = std::get_if<messages::Leading>(&ij.kind);
    const auto* follow = std::get_if<messages::Following>(&ij.kind);
    if (lead || follow) {
      // Leading: the part goes first; following: it trails (against the travel).
      const double sense = lead ? 1.0 : -1.0;
      for (const auto& part : lead ? lead->parts : follow->parts) {
        if (const auto* j = std::get_if<JointName>(&part)) {
          if (const auto p = rooting.parent(*j))
            bend_and_cancel(c, r, *p, *j, sense * c.travel_room, ij.delay, w, c.o.succession_bend);
          continue;
        }
        const auto b = surface_bend(c, std::get<messages::Surface>(part));
        if (!b) {
          out.notes.push_back(
              "a surface at the middle of its segment leads or follows by its "
              "facing, not by a bend: nothing bent");
          continue;
        }
        bend_and_cancel(c, r, b->location, b->distal, sense * b->sign * c.travel_room, ij.delay, w,
                        b->achieve);
      }
    } else if (std::holds_alternative<messages::Outward>(ij.kind) ||
               std::holds_alternative<messages::Inward>(ij.kind)) {
      const bool outward = std::holds_alternative<messages::Outward>(ij.kind);
      const auto& dir = outward ? std::get<messages::Outward>(ij.kind).direction
                                : std::get<messages::Inward>(ij.kind).direction;
      Vec3 toward = c.travel_room;
      if (dir)
        if (const auto u = unit_direction(*dir, c.o.convention))
          toward = body::to_room_direction(c.frame, *u);
      const std::size_t n = c.chain.size() - 1;  // bending joints: chain[0 .. n-1]
      if (n == 0) continue;
      const Rational slot = w / static_cast<std::int64_t>(n);
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = outward ? k : n - 1 - k;
        bend_and_cancel(c, r, c.chain[i], c.chain[i + 1], toward,
                        ij.delay + slot * static_cast<std::int64_t>(k), slot, c.o.succession_bend);
      }
    } else {
      // §4.1.1 guidance: "a facing sign is generated ... to orient the surface toward the
      // direction of travel during an initial fraction of the direction sign".
      const auto& g = std::get<messages::Guidance>(ij.kind);
      if (glm::length(c.travel_room) < 1e-9) {
        out.notes.push_back("guidance without a direction of travel: no facing generated");
        continue;
      }
      if (w <= Rational{0}) {
        out.notes.push_back("guidance delayed past the end of the direction sign: no facing");
        continue;
      }
      const Rational duration = c.o.guidance_fraction * w;
      // Built directly: the direction of travel is a vector, not a coordinate triple.
      FacingRegisters fg;
      const SurfacePoint sp = surface_point(c.port, g.surface);
      fg.joint = c.joint;
      fg.env = r.env;
      fg.env.fixed_end = c.joint;
      fg.env.augmented_scope_joint = c.joint;
      fg.duration = fg.duration_remaining = duration;
      fg.segment = sp.segment;
      const body::Mat3 sc = c.port.cross(sp.segment);
      fg.action.area = glm::transpose(sc) * sp.normal;
      fg.action.goal = body::from_room_direction(c.frame, c.travel_room);
      fg.action.axis =
          facing_axis(fg.action.area, glm::transpose(sc) * c.travel_room).value_or(Vec3(0, 0, 1));
      generated.push_back({fg, ij.delay});
    }
  }
}

}  // namespace

Interpretation interpret_direction(const messages::DirectionSign& sign, JointName joint,
                                   ProcessorCross& cross, BodyPort& port,
                                   const InterpretOptions& o) {
  Interpretation out;
  if (!port.rooting().is_proximal_to(sign.proximal_joint, joint)) {
    out.refused = "the proximal joint is not toward the root from the processor's joint";
    return out;
  }
  std::string why;
  const auto ref =
      cross_for(sign.modifiers.placement, cross, sign.proximal_joint, port, o.convention, &why);
  const auto frame = ref ? port.resolve(*ref) : std::nullopt;
  if (!frame) {
    out.refused = why.empty() ? "degenerate cross of axes" : why;
    return out;
  }
  Context c{sign, joint, port, o, *frame, body_path(port.rooting(), sign.proximal_joint, joint)};
  c.full = chain_length(port, c.chain);
  DirectionRegisters r;
  r.joint = joint;
  r.env.cross = *ref;
  r.env.fixed_end = r.env.augmented_scope_joint = sign.proximal_joint;
  r.env.current_position = body::from_room_point(*frame, port.position(joint));
  r.duration = r.duration_remaining = sign.duration;
  const auto d = resolve_direction(sign.direction, o.convention, r.env.current_position);
  if (sign.kind == messages::DescriptionKind::position)
    position_destination(c, r, d, out);
  else
    movement_destination(c, r, d);
  deviations(c, r);
  inclusions(c, r, out);
  std::vector<Generated> generated;
  intermediate_joints(c, r, out, generated);
  // §4.1.1: this path is now the current one, for a later `line of direction tangent`.
  record_path_tangent(r, *frame, cross);
  out.registers.push_back(std::move(r));
  if (!generated.empty()) out.delays.push_back(Rational{0});
  for (auto& g : generated) {
    out.registers.push_back(std::move(g.registers));
    out.delays.push_back(g.delay);
  }
  return out;
}

}  // namespace labansim::actors
