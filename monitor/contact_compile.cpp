#include "monitor/contact_compile.hpp"

#include <algorithm>
#include <limits>

#include "actors/body_geometry.hpp"

namespace labansim::monitor {

using messages::BlockKind;
using messages::ContactModifier;
using messages::Rational;
using messages::RelationKind;

Tolerance tolerance_of(BlockKind kind) {
  switch (kind) {
    case BlockKind::touch:
    case BlockKind::support:
      return {0.0, 0.0};
    case BlockKind::near:
      return {0.02, 0.05};
    case BlockKind::relate:
      return {0.0, 10.0};
  }
  return {};
}

namespace {

bool has(const messages::Relation& r, ContactModifier m) {
  return std::find(r.modifiers.begin(), r.modifiers.end(), m) != r.modifiers.end();
}

BlockKind block_kind(RelationKind k) {
  switch (k) {
    case RelationKind::relate:
      return BlockKind::relate;
    case RelationKind::near:
      return BlockKind::near;
    case RelationKind::support:
      return BlockKind::support;
    default:
      return BlockKind::touch;
  }
}

std::optional<std::size_t> figure_index(const messages::Program& p, const std::string& name) {
  for (std::size_t i = 0; i < p.figures.size(); ++i) {
    if (p.figures[i].name == name) return i;
  }
  return std::nullopt;
}

// The same two things (a person's body part, or an object) for the cancellation of §2.2.4.
bool same_thing(const messages::ContactObject& a, const messages::ContactObject& b) {
  const auto* ha = std::get_if<messages::HumanObject>(&a);
  const auto* hb = std::get_if<messages::HumanObject>(&b);
  if (ha && hb) return ha->person == hb->person && ha->place.body_part == hb->place.body_part;
  const auto* oa = std::get_if<messages::AuxiliaryObject>(&a);
  const auto* ob = std::get_if<messages::AuxiliaryObject>(&b);
  if (oa && ob) {
    return oa->description == ob->description ||
           (messages::is_floor_name(oa->description) && messages::is_floor_name(ob->description));
  }
  return false;
}
bool same_pair(const messages::Contact& a1, const messages::Contact& a2,
               const messages::Contact& b1, const messages::Contact& b2) {
  return (same_thing(a1.object, b1.object) && same_thing(a2.object, b2.object)) ||
         (same_thing(a1.object, b2.object) && same_thing(a2.object, b1.object));
}

body::SegmentName segment_of(const messages::VirtualContact& v) {
  return std::get<messages::VirtualContact::BodySource>(v.source).which;
}

// §5.2.1: the delegates of the active places (a generated instruction when none is found).
void assign_delegates(CompiledBlock& cb, const messages::Program& program,
                      std::vector<body::BodyDataBase>& bodies) {
  auto& b = cb.block;
  auto choose = [&](std::size_t f, const messages::VirtualContact& v,
                    std::optional<TimedDirection>& sign, std::optional<body::JointName>& delegate,
                    Rational& interval) {
    const auto& rooting = bodies[f].rooting();
    const auto timeline = direction_timeline(program.figures[f], rooting);
    sign = choose_delegate(timeline, rooting, segment_of(v), b.at);
    delegate = sign ? sign->processor : distal_joint(rooting, segment_of(v));
    interval = sign ? b.at - sign->start : Rational(0);
  };
  choose(*cb.figure_1, b.place_1, cb.sign_1, b.delegate_1, b.duration_interval_1);
  if (b.role == messages::ContactBlock::Role::active && cb.figure_2)
    choose(*cb.figure_2, b.place_2, cb.sign_2, b.delegate_2, b.duration_interval_2);
}

}  // namespace

messages::VirtualContact body_contact(body::BodyDataBase& db, std::size_t figure,
                                      const messages::Surface& surface, bool sliding) {
  actors::DirectBodyPort port(db);
  const actors::SurfacePoint sp = actors::surface_point(port, surface);
  messages::VirtualContact vc;
  const body::SegmentName seg =
      sp.segment == body::SegmentName::room
          ? *body::segment_between(surface.body_part.proximal, surface.body_part.distal)
          : sp.segment;
  const body::Segment& s = db.segment(seg);
  const body::Mat3 cross = db.cross(seg);
  const body::Vec3 origin = db.position(body::anatomical_ends(seg).proximal);
  const body::Vec3 local_bone = glm::transpose(cross) * (sp.point - origin);
  // The radius of the segment's sphere nearest the bone point (our choice: docs/contacts.md).
  double radius = 0;
  std::optional<std::size_t> sphere;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.surface.size(); ++i) {
    const double d = glm::length(s.surface[i].origin - local_bone);
    if (d < best) {
      best = d;
      radius = s.surface[i].radius;
      sphere = i;
    }
  }
  vc.source = messages::VirtualContact::BodySource{figure, seg, sphere};
  vc.location = sliding ? messages::VirtualContact::Location::sliding
                        : messages::VirtualContact::Location::fixed;
  vc.direction = glm::transpose(cross) * sp.normal;
  vc.point = glm::transpose(cross) * (sp.point + radius * sp.normal - origin);
  return vc;
}

namespace {

// Contact 1 of a sign: the first person whose relation is not passive (§5.2.1: always
// active); nullopt when there is none.
std::optional<std::size_t> first_active(const messages::ContactSign& sign) {
  for (std::size_t i = 0; i < sign.contacts.size(); ++i) {
    const auto& c = sign.contacts[i];
    if (std::holds_alternative<messages::HumanObject>(c.object) &&
        c.relation.kind != RelationKind::passive)
      return i;
  }
  return std::nullopt;
}

// §2.2.4: a maintained contact lasts until a later sign for the same pair without "maintain"
// cancels it, else to the score's end.
Rational maintained_until(const messages::ContactSign& sign, const messages::Contact& c1,
                          const messages::Contact& c2,
                          const std::vector<const messages::ContactSign*>& signs,
                          const Rational& score_end) {
  for (const messages::ContactSign* later : signs) {
    if (!(later->time > sign.time)) continue;
    bool cancels = false;
    for (const auto& x : later->contacts)
      for (const auto& y : later->contacts)
        if (&x != &y && same_pair(c1, c2, x, y) && !has(x.relation, ContactModifier::maintain) &&
            !has(y.relation, ContactModifier::maintain))
          cancels = true;
    if (cancels) return later->time;
  }
  return score_end;
}

// The block of contacts 1 and 2 of a sign, before its places: kind, tolerance, timing.
CompiledBlock block_of(std::uint32_t sign_id, const messages::ContactSign& sign,
                       const messages::Contact& c1, const messages::Contact& c2,
                       const std::vector<const messages::ContactSign*>& signs,
                       const Rational& score_end) {
  auto mods = [&](ContactModifier m) { return has(c1.relation, m) || has(c2.relation, m); };
  CompiledBlock base;
  base.maintain = mods(ContactModifier::maintain);
  base.slide = mods(ContactModifier::slide);
  auto& b = base.block;
  b.sign = sign_id;
  b.kind = block_kind(c1.relation.kind);
  const Tolerance t = tolerance_of(b.kind);
  b.lower_limit = t.lower;
  b.upper_limit = t.upper;
  if (b.kind == BlockKind::support) b.weight = 0.0;
  b.at = sign.time;
  b.duration_remaining = sign.time;
  if (mods(ContactModifier::in_passing)) {
    b.until = b.at;
  } else if (base.maintain) {
    b.until = maintained_until(sign, c1, c2, signs, score_end);
    if (*b.until < b.at) b.until = b.at;
  }
  return base;
}

// Surround separates a place into three blocks, at a quarter, half and three quarters of its
// surface (docs/contacts.md).
void surround(std::vector<messages::Surface>& which) {
  const messages::Surface s = which.front();
  which.clear();
  for (const Rational d : {Rational(1, 4), Rational(1, 2), Rational(3, 4)}) {
    messages::Surface x = s;
    x.displacement = d;
    which.push_back(x);
  }
}

std::string place_name(const std::string& person, const messages::VirtualContact& place) {
  return person + " " +
         std::string(body::name(std::get<messages::VirtualContact::BodySource>(place.source).which));
}

}  // namespace

std::vector<CompiledBlock> compile_contacts(const messages::Program& program,
                                            std::vector<body::BodyDataBase>& bodies,
                                            const std::vector<AuxiliaryObject>& objects,
                                            const Rational& score_end) {
  std::vector<const messages::ContactSign*> signs;
  for (const auto& f : program.figures) {
    for (const auto& s : f.contacts.signs) signs.push_back(&s);
  }
  std::stable_sort(signs.begin(), signs.end(),
                   [](const auto* a, const auto* b) { return a->time < b->time; });
  std::vector<CompiledBlock> out;
  std::uint32_t sign_id = 0;
  for (const messages::ContactSign* sign : signs) {
    ++sign_id;
    const auto first = first_active(*sign);
    if (!first) continue;
    const messages::Contact& c1 = sign->contacts[*first];
    for (std::size_t k = 0; k < sign->contacts.size(); ++k) {
      if (k == *first) continue;
      const messages::Contact& c2 = sign->contacts[k];
      CompiledBlock base = block_of(sign_id, *sign, c1, c2, signs, score_end);
      // The places.
      const auto& h1 = std::get<messages::HumanObject>(c1.object);
      const auto f1 = figure_index(program, h1.person);
      if (!f1) continue;
      base.figure_1 = f1;
      std::vector<messages::Surface> surfaces_1{h1.place};
      const auto* h2 = std::get_if<messages::HumanObject>(&c2.object);
      std::vector<messages::Surface> surfaces_2;
      if (h2) surfaces_2.push_back(h2->place);
      if (has(c1.relation, ContactModifier::surround) ||
          has(c2.relation, ContactModifier::surround))
        surround((has(c1.relation, ContactModifier::surround) || !h2) ? surfaces_1 : surfaces_2);
      std::optional<std::size_t> f2;
      std::optional<std::size_t> object;
      if (h2) {
        f2 = figure_index(program, h2->person);
        if (!f2) continue;
      } else {
        object = find_object(objects, std::get<messages::AuxiliaryObject>(c2.object).description);
        if (!object) continue;
      }
      base.figure_2 = f2;
      base.block.role = (h2 && c2.relation.kind != RelationKind::passive)
                            ? messages::ContactBlock::Role::active
                            : messages::ContactBlock::Role::passive;
      for (const auto& s1 : surfaces_1) {
        for (std::size_t j = 0; j < std::max<std::size_t>(1, surfaces_2.size()); ++j) {
          CompiledBlock cb = base;
          cb.block.place_1 = body_contact(bodies[*f1], *f1, s1, cb.slide);
          cb.name_1 = place_name(h1.person, cb.block.place_1);
          if (h2) {
            cb.block.place_2 = body_contact(bodies[*f2], *f2, surfaces_2[j], cb.slide);
            cb.surface_2 = bodies[*f2].segment(segment_of(cb.block.place_2)).surface;
            cb.name_2 = place_name(h2->person, cb.block.place_2);
          } else {
            cb.block.place_2.source = messages::VirtualContact::ObjectSource{*object};
            cb.block.place_2.location = cb.slide ? messages::VirtualContact::Location::sliding
                                                 : messages::VirtualContact::Location::fixed;
            cb.name_2 = objects[*object].name;
          }
          cb.block.id = static_cast<std::uint32_t>(out.size() + 1);
          assign_delegates(cb, program, bodies);
          out.push_back(std::move(cb));
        }
      }
    }
  }
  return out;
}

}  // namespace labansim::monitor
