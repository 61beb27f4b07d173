// The validator, part 2: instructions and their parts (durations, proximal joints, fractions,
// surfaces, placement modifiers, direction modifiers).
#include <algorithm>
#include <cmath>

#include "notation/printer.hpp"
#include "notation/validator_impl.hpp"
#include "notation/words.hpp"

namespace labansim::notation::detail {
namespace {

bool positive(const m::Rational& r) { return r.numerator() > 0; }

template <class T>
bool listed_before(const std::vector<T>& v, std::size_t q) {
  return std::find(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(q), v[q]) !=
         v.begin() + static_cast<std::ptrdiff_t>(q);
}

}  // namespace

void Validator::fraction(const m::Rational& r, const std::string& path, std::string_view message) {
  if (r.numerator() < 0 || r.numerator() > r.denominator()) {
    report(path, std::string(message), "a fraction from 0 to 1", print(r));
  }
}

void Validator::proximal(body::JointName proximal, const std::string& path,
                         std::optional<body::JointName> distal, const body::Rooting* rooting) {
  if (!distal || !rooting) return;
  if (proximal == *distal) {
    report(path, "a joint is not its own proximal joint",
           "a joint between " + quoted_joint(*distal) + " and the root", quoted_joint(proximal));
    return;
  }
  // §2.1: the proximal joint is "the joint from which movement is effected", on the path from
  // the distal joint toward the root in force (§3: any joint may be the root).
  if (!rooting->is_proximal_to(proximal, *distal)) {
    report(path, "the proximal joint does not lie between the joint and the root",
           "a joint on the path from " + quoted_joint(*distal) + " to the root " +
               quoted_joint(rooting->root()),
           quoted_joint(proximal));
  }
}

void Validator::instruction(const m::Instruction& i, const std::string& path,
                            std::optional<body::JointName> distal, const body::Rooting* rooting) {
  const auto d = m::duration_of(i);
  if (!positive(d)) {
    if (std::holds_alternative<m::NullInstruction>(i)) {
      // Our choice: a rest of no time is a notational slip, so null needs > 0 as well.
      report(path + "/duration", "a null instruction lasts a positive time", "a duration > 0",
             print(d));
    } else {
      report(path + "/duration", "an instruction lasts a positive time", "a duration > 0",
             print(d));
    }
  }
  if (const auto* ds = std::get_if<m::DirectionSign>(&i)) {
    proximal(ds->proximal_joint, path + "/proximal", distal, rooting);
    direction(ds->direction, path + "/direction");
    direction_sign(*ds, path);
  } else if (const auto* r = std::get_if<m::RevolutionSign>(&i)) {
    proximal(r->proximal_joint, path + "/proximal", distal, rooting);
    if (const auto* seg = std::get_if<m::Segment>(&r->axis)) {
      if (seg->proximal == seg->distal) {
        report(path + "/axis/distal", "an axis segment needs two different joints",
               "a joint other than " + quoted_joint(seg->proximal), quoted_joint(seg->distal));
      }
    } else {
      direction(std::get<m::DirectionDescription>(r->axis), path + "/axis");
    }
    if (r->amount.magnitude.numerator() < 0) {
      report(path + "/magnitude", "the number of revolutions cannot be negative",
             "a number >= 0 (the sign says clockwise or counterclockwise)",
             print(r->amount.magnitude));
    }
    if (r->modifier) placement(*r->modifier, path + "/placement");
  } else if (const auto* f = std::get_if<m::FacingSign>(&i)) {
    surface(f->area, path);
    direction(f->direction, path + "/direction");
    if (f->modifier) placement(*f->modifier, path + "/placement");
  } else if (const auto* s = std::get_if<m::ShapeDescription>(&i)) {
    proximal(s->proximal_joint, path + "/proximal", distal, rooting);
    // Our choice: one point traces no shape, so a path has at least two.
    if (s->path.size() < 2) {
      report(path + "/path", "a shape's path needs at least two points", "two or more vectors",
             std::to_string(s->path.size()));
    }
    for (const auto& v : s->path) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        report(path + "/path", "a shape vector is not finite", "finite coordinates");
        break;
      }
    }
    if (s->modifier) placement(*s->modifier, path + "/placement");
  }
}

void Validator::direction_sign(const m::DirectionSign& d, const std::string& path) {
  const auto& mods = d.modifiers;
  if (mods.placement) placement(*mods.placement, path + "/placement");
  m::Rational deviation_total{0};
  for (std::size_t n = 0; n < mods.deviations.size(); ++n) {
    const auto& dev = mods.deviations[n];
    const std::string dp = path_index(path, "deviation", n);
    if (!positive(dev.duration)) {
      report(dp + "/duration", "a deviation lasts a positive time", "a duration > 0",
             print(dev.duration));
    }
    direction(dev.direction, dp + "/direction");
    // §2.2.1: "Several deviations may occur in sequence during the execution of a direction
    // sign": together they fit in it.
    const auto sum = m::checked_add(deviation_total, dev.duration);
    if (!sum) {
      report(dp, "the deviations' total time overflows", "a total that fits in 64 bits");
      break;
    }
    deviation_total = *sum;
    if (m::compare(deviation_total, d.duration) > 0 && positive(d.duration)) {
      report(dp, "the deviations last longer than their direction sign",
             "a total of at most " + print(d.duration), print(deviation_total));
      break;
    }
  }
  for (std::size_t n = 0; n < mods.inclusions.size(); ++n) {
    const auto& inc = mods.inclusions[n];
    const std::string ip = path_index(path, "inclusion", n);
    if (inc.delay.numerator() < 0 || m::compare(inc.delay, d.duration) >= 0) {
      report(ip + "/delay", "an inclusion begins outside its direction sign",
             "a delay from 0 up to (not including) " + print(d.duration), print(inc.delay));
    }
    if (inc.part_list.empty()) {
      report(ip, "an inclusion names no joint", "at least one joint in its part list");
    }
    for (std::size_t q = 0; q < inc.part_list.size(); ++q) {
      if (listed_before(inc.part_list, q)) {
        report(path_index(ip, "part", q), "a joint is listed twice", "each joint once",
               quoted_joint(inc.part_list[q]));
      }
    }
  }
  for (std::size_t n = 0; n < mods.intermediate_joints.size(); ++n) {
    const auto& ij = mods.intermediate_joints[n];
    const std::string ip = path_index(path, "intermediate", n);
    if (ij.delay.numerator() < 0 || m::compare(ij.delay, d.duration) >= 0) {
      report(ip + "/delay", "intermediate joints begin outside their direction sign",
             "a delay from 0 up to (not including) " + print(d.duration), print(ij.delay));
    }
    const std::vector<m::JointOrSurface>* parts = nullptr;
    if (const auto* l = std::get_if<m::Leading>(&ij.kind)) parts = &l->parts;
    if (const auto* f = std::get_if<m::Following>(&ij.kind)) parts = &f->parts;
    if (const auto* g = std::get_if<m::Guidance>(&ij.kind)) surface(g->surface, ip);
    if (!parts) continue;
    if (parts->empty()) {
      report(ip, "leading or following names no joint or surface", "at least one part");
    }
    for (std::size_t q = 0; q < parts->size(); ++q) {
      const std::string pp = path_index(ip, "part", q);
      if (listed_before(*parts, q)) {
        const auto* j = std::get_if<body::JointName>(&(*parts)[q]);
        report(pp, "a part is listed twice", "each joint or surface once",
               j ? quoted_joint(*j) : std::string("a surface"));
      }
      if (const auto* s = std::get_if<m::Surface>(&(*parts)[q])) surface(*s, pp);
    }
  }
}

void Validator::direction(const m::DirectionDescription& d, const std::string& path) {
  const auto* mct = std::get_if<m::ModifiedCoordinateTriple>(&d);
  if (!mct) return;
  for (std::size_t q = 0; q < mct->tail.size(); ++q) {
    const std::string mp = path_index(path, "mod", q);
    if (const auto* a = std::get_if<m::AngularModifier>(&mct->tail[q])) {
      fraction(a->amount, mp + "/amount", "the amount of an angular modifier lies in [0, 1]");
    } else {
      const auto& b = std::get<m::BendStretch>(mct->tail[q]);
      fraction(b.kind.degree, mp + "/degree", "the degree of a bend or stretch lies in [0, 1]");
      surface(b.direction, mp);
    }
  }
}

void Validator::surface(const m::Surface& s, const std::string& owner) {
  const std::string path = owner + "/surface";
  const auto& seg = s.body_part;
  if (seg.proximal == body::JointName::center_of_gravity ||
      seg.distal == body::JointName::center_of_gravity) {
    report(path, "the center of gravity bounds no body part", "joints of Figure 3.1");
  } else if (seg.proximal == seg.distal) {
    report(path + "/distal", "a body part needs two different joints",
           "a joint other than " + quoted_joint(seg.proximal), quoted_joint(seg.distal));
  }
  fraction(s.displacement, path + "/displacement", "the displacement of a surface lies in [0, 1]");
  fraction(s.point, path + "/point", "the point of a surface lies in [0, 1] (of a full turn)");
}

void Validator::placement(const m::PlacementModifier& p, const std::string& path) {
  if (const auto* in = std::get_if<m::InternalOrigin>(&p.origin)) {
    if (const auto* s = std::get_if<m::Surface>(&in->locus)) surface(*s, path + "/origin");
  } else if (const auto* d = std::get_if<m::DirectionDescription>(
                 &std::get<m::ExternalOrigin>(p.origin).locus)) {
    direction(*d, path + "/origin");
  }
  const auto& o = p.orientation;
  const std::array<const std::optional<m::OrientationDesc>*, 3> axes = {&o.right_left, &o.low_high,
                                                                        &o.backward_forward};
  constexpr std::array<std::string_view, 3> kPath = {"right_left", "low_high", "backward_forward"};
  int given = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!*axes[i]) continue;
    ++given;
    const std::string ap = path + '/' + std::string(kPath[i]);
    const auto& desc = **axes[i];
    if (const auto* s = std::get_if<m::SpaceOrientation>(&desc)) {
      direction(s->from, ap + "/from");
      direction(s->to, ap + "/to");
      if (s->from == s->to) {
        report(ap + "/to", "the two points of a space orientation must differ",
               "a second, different direction");
      }
    } else if (const auto* b = std::get_if<m::BodyOrientation>(&desc)) {
      if (b->from == b->to) {
        report(ap + "/to", "the two joints of a body orientation must differ",
               "a joint other than " + quoted_joint(b->from), quoted_joint(b->to));
      }
    } else if (const auto* pp = std::get_if<m::PerpendicularOrientation>(&desc)) {
      surface(pp->surface, ap);
    }
  }
  // §2.2.1: "Only two of these axes need be specified; the third is the perpendicular".
  if (given < 2) {
    report(path, "a placement modifier orients at least two axes",
           "two or three of right-left, low-high, backward-forward", std::to_string(given));
  }
}

void Validator::progression_shapes(const m::ProgressionStream& p, const std::string& path) {
  struct Timed {
    std::size_t k, n, i;
    m::Rational start, end;
  };
  std::vector<Timed> positions, supports;  // whole-body position shapes; the ankles' signs
  for (std::size_t k = 0; k < p.instructions.size(); ++k) {
    const auto& pi = p.instructions[k];
    const auto* joint = std::get_if<body::JointName>(&pi.agent);
    const bool ankle =
        joint && (*joint == body::JointName::left_ankle || *joint == body::JointName::right_ankle);
    for (std::size_t n = 0; n < pi.action.substreams.size(); ++n) {
      std::optional<m::Rational> t = pi.start;
      const auto& sub = pi.action.substreams[n];
      for (std::size_t i = 0; i < sub.instructions.size() && t; ++i) {
        const auto& in = sub.instructions[i];
        const auto end = m::checked_add(*t, m::duration_of(in));
        const std::string ip =
            path_index(path_index(path_index(path, "progression", k), "sub", n), "i", i);
        const auto* shape = std::get_if<m::ShapeDescription>(&in);
        // Chosen (§6.1 is silent on it): a support joint's place is given by the whole body's
        // shape of the position kind; a shape of an ankle in the progression stream is refused.
        if (shape && ankle) {
          report(ip, "a support joint has no shape description in the progression stream",
                 "a direction, revolution or facing sign, or a shape of 'whole body' "
                 "(docs/progression.md, \"Shapes of the position kind\")",
                 quoted_joint(*joint));
        }
        if (shape && !joint && shape->kind == m::DescriptionKind::position) {
          // The left ankle's place, then the right ankle's, both on the floor.
          // Then, optionally, the left and the right foot's directions (turn-out; chosen).
          if (shape->path.size() != 2 && shape->path.size() != 4) {
            report(ip + "/path", "a whole-body shape of the position kind names two places",
                   "the left ankle's place, then the right ankle's (then, for turned feet, the "
                   "left and the right foot's directions)",
                   std::to_string(shape->path.size()) + " points");
          } else if (!(std::abs(shape->path[0].z - shape->path[1].z) <= 1e-9)) {
            report(ip + "/path", "the two places of a position shape are on the floor",
                   "equal z for the left and the right ankle");
          }
          for (std::size_t d = 2; d < shape->path.size() && shape->path.size() == 4; ++d) {
            const auto& v = shape->path[d];
            const double turn = std::atan2(v.y, v.x);
            if (!(std::abs(v.z) <= 1e-9) || !(std::hypot(v.x, v.y) > 1e-9) ||
                !(std::abs(turn) <= std::acos(0.0) + 1e-12)) {
              report(ip + "/path",
                     "a foot's direction in a position shape is horizontal, at most 90 degrees "
                     "from forward",
                     "z = 0 and x >= 0 (not zero: turned at most 90 degrees from forward)",
                     d == 2 ? "the left foot's direction" : "the right foot's direction");
              break;
            }
          }
          if (end) positions.push_back({k, n, i, *t, *end});
        }
        if (ankle && end && std::holds_alternative<m::DirectionSign>(in))
          supports.push_back({k, n, i, *t, *end});
        t = end;
      }
    }
  }
  for (const auto& s : positions) {
    for (const auto& d : supports) {
      if (m::compare(d.start, s.end) >= 0 || m::compare(s.start, d.end) >= 0) continue;
      report(path_index(path_index(path_index(path, "progression", s.k), "sub", s.n), "i", s.i),
             "a whole-body shape of the position kind overlaps a support sign",
             "no direction sign of an ankle from " + print(s.start) + " to " + print(s.end),
             "one from " + print(d.start) + " to " + print(d.end));
      break;
    }
  }
}

}  // namespace labansim::notation::detail
