// The canonical printer (docs/language.md "Canonical form"): one instruction per line,
// modifiers on the lines below it, two spaces per level, no comments.
#include "notation/printer.hpp"

#include <charconv>

#include "notation/lexer.hpp"
#include "notation/words.hpp"

namespace labansim::notation {
namespace {

namespace m = labansim::messages;
using words::word;

class Printer {
 public:
  std::string take() { return std::move(out_); }

  void program(const m::Program& p) {
    const auto& s = p.settings;
    if (s.seconds_per_time_unit) line("seconds per time unit " + print(*s.seconds_per_time_unit));
    if (s.frame_rate) line("frame rate " + print(*s.frame_rate));
    if (s.convention) line("convention " + std::string(word(words::kConvention, *s.convention)));
    bool first = !(s.seconds_per_time_unit || s.frame_rate || s.convention);
    for (const auto& o : p.objects) {
      if (!first && &o == &p.objects.front()) out_ += '\n';
      first = false;
      auto vec = [](const m::Vector& v) {
        return "(" + print_real(v.x) + ", " + print_real(v.y) + ", " + print_real(v.z) + ")";
      };
      if (const auto* bar = std::get_if<m::BarObject>(&o.shape)) {
        line("object " + quote(o.name) + " bar from " + vec(bar->from) + " to " + vec(bar->to) +
             " radius " + print_real(bar->radius));
      } else {
        const auto& box = std::get<m::BoxObject>(o.shape);
        line("object " + quote(o.name) + " box centre " + vec(box.centre) + " size " +
             vec(box.size));
      }
    }
    for (const auto& f : p.figures) {
      if (!first) out_ += '\n';
      first = false;
      figure(f);
    }
  }

 private:
  void line(const std::string& text) {
    out_.append(2 * static_cast<std::size_t>(depth_), ' ');
    out_ += text;
    out_ += '\n';
  }
  void open(const std::string& head) {
    line(head + " {");
    ++depth_;
  }
  void close() {
    --depth_;
    line("}");
  }

  void figure(const m::FigureProgram& f) {
    open("figure " + f.name);
    bool group = false;
    if (f.height) line("height " + print(*f.height)), group = true;
    if (f.mass) line("mass " + print(*f.mass)), group = true;
    if (f.body_file) line("body " + quote(*f.body_file)), group = true;
    if (f.root) line("root " + words::joint_words(*f.root)), group = true;
    if (f.facing) {
      line("facing " + std::string(word(words::kSense, f.facing->sense)) + ' ' +
           print(f.facing->magnitude));
      group = true;
    }
    auto separate = [&] {
      if (group) out_ += '\n';
      group = true;
    };
    for (const auto& js : f.streams) {
      separate();
      open("stream " + words::joint_words(js.joint));
      stream(js.stream);
      close();
    }
    if (!f.progression.instructions.empty()) {
      separate();
      open("progression");
      for (const auto& pi : f.progression.instructions) {
        const std::string agent = std::holds_alternative<m::WholeBody>(pi.agent)
                                      ? "whole body"
                                      : words::joint_words(std::get<m::JointName>(pi.agent));
        open("agent " + agent + " start " + print(pi.start));
        concurrency_body(pi.action);
        close();
      }
      close();
    }
    if (!f.contacts.signs.empty()) {
      separate();
      open("contacts");
      for (const auto& cs : f.contacts.signs) contact_sign(cs);
      close();
    }
    close();
  }

  void stream(const m::Stream& s) {
    bool previous_substream = false;
    for (const auto& e : s.elements) {
      if (const auto* sub = std::get_if<m::Substream>(&e)) {
        if (!sub->instructions.empty() && !previous_substream) {
          for (const auto& i : sub->instructions) instruction(i);
        } else {
          substream_block(*sub);
        }
        previous_substream = true;
      } else {
        open("concurrency");
        concurrency_body(std::get<m::Concurrency>(e));
        close();
        previous_substream = false;
      }
    }
  }

  void substream_block(const m::Substream& sub) {
    open("substream");
    for (const auto& i : sub.instructions) instruction(i);
    close();
  }

  void concurrency_body(const m::Concurrency& c) {
    if (c.substreams.size() == 1 && !c.substreams.front().instructions.empty()) {
      for (const auto& i : c.substreams.front().instructions) instruction(i);
      return;
    }
    for (const auto& sub : c.substreams) substream_block(sub);
  }

  void instruction(const m::Instruction& i) {
    std::visit([&](const auto& x) { print_instruction(x); }, i);
  }

  void print_instruction(const m::DirectionSign& d) {
    line("direction " + print(d.duration) + ' ' + direction(d.direction) + " proximal " +
         words::joint_words(d.proximal_joint) + ' ' +
         std::string(word(words::kDescriptionKind, d.kind)));
    ++depth_;
    const auto& mods = d.modifiers;
    if (mods.placement) placement(*mods.placement);
    for (const auto& dev : mods.deviations) {
      line("deviation " + print(dev.duration) + ' ' + direction(dev.direction) + ' ' +
           std::string(word(words::kDegree, dev.degree)));
    }
    for (const auto& inc : mods.inclusions) {
      std::string parts;
      for (const auto& j : inc.part_list)
        parts += (parts.empty() ? "" : ", ") + words::joint_words(j);
      line("inclusion delay " + print(inc.delay) + " (" + parts + ") " +
           std::string(word(words::kDegree, inc.degree)));
    }
    for (const auto& ij : mods.intermediate_joints) line(intermediate(ij));
    --depth_;
  }

  void print_instruction(const m::RevolutionSign& r) {
    std::string axis;
    if (const auto* seg = std::get_if<m::Segment>(&r.axis)) {
      axis = "segment " + segment(*seg);
    } else {
      axis = direction(std::get<m::DirectionDescription>(r.axis));
    }
    line("revolution " + print(r.duration) + " proximal " + words::joint_words(r.proximal_joint) +
         " axis " + axis + ' ' + std::string(word(words::kSense, r.amount.sign)) + ' ' +
         print(r.amount.magnitude) + " from " +
         std::string(word(words::kRevolutionOrigin, r.amount.origin)) + ' ' +
         std::string(word(words::kRevolutionKind, r.kind)));
    optional_placement(r.modifier);
  }

  void print_instruction(const m::FacingSign& f) {
    line("facing " + print(f.duration) + ' ' + surface(f.area) + " toward " +
         direction(f.direction));
    optional_placement(f.modifier);
  }

  void print_instruction(const m::ShapeDescription& s) {
    std::string path;
    for (const auto& v : s.path) {
      path += (path.empty() ? "(" : ", (") + print_real(v.x) + ", " + print_real(v.y) + ", " +
              print_real(v.z) + ')';
    }
    line("shape " + print(s.duration) + " proximal " + words::joint_words(s.proximal_joint) +
         " path (" + path + ") " + std::string(word(words::kDescriptionKind, s.kind)));
    optional_placement(s.modifier);
  }

  void print_instruction(const m::NullInstruction& n) { line("null " + print(n.duration)); }

  void optional_placement(const m::OptionalBox<m::PlacementModifier>& p) {
    if (!p) return;
    ++depth_;
    placement(*p);
    --depth_;
  }

  void placement(const m::PlacementModifier& p) {
    line("placement origin " + origin(p.origin));
    ++depth_;
    const auto& o = p.orientation;
    const std::array<const std::optional<m::OrientationDesc>*, 3> axes = {
        &o.right_left, &o.low_high, &o.backward_forward};
    for (std::size_t i = 0; i < 3; ++i) {
      if (*axes[i]) line(std::string(words::kAxis[i]) + ' ' + orientation(**axes[i]));
    }
    --depth_;
  }

  std::string origin(const m::Origin& o) {
    if (const auto* in = std::get_if<m::InternalOrigin>(&o)) {
      if (const auto* j = std::get_if<m::JointName>(&in->locus)) return words::joint_words(*j);
      if (const auto* s = std::get_if<m::Surface>(&in->locus)) return surface(*s);
      return "whole body";
    }
    const auto& ex = std::get<m::ExternalOrigin>(o);
    if (const auto* d = std::get_if<m::DirectionDescription>(&ex.locus)) {
      return "external " + direction(*d);
    }
    return "whole room";
  }

  std::string orientation(const m::OrientationDesc& d) {
    if (const auto* s = std::get_if<m::SpaceOrientation>(&d)) {
      return "space from " + direction(s->from) + " to " + direction(s->to);
    }
    if (const auto* b = std::get_if<m::BodyOrientation>(&d)) {
      return "body from " + words::joint_words(b->from) + " to " + words::joint_words(b->to);
    }
    if (const auto* p = std::get_if<m::PerpendicularOrientation>(&d)) {
      return "perpendicular " + surface(p->surface);
    }
    return std::get<m::LineOfDirection>(d).tangent ? "line of direction tangent"
                                                   : "line of direction";
  }

  std::string intermediate(const m::IntermediateJoints& ij) {
    std::string s = "intermediate delay " + print(ij.delay) + ' ';
    auto parts = [&](const std::vector<m::JointOrSurface>& ps) {
      std::string out = "(";
      for (std::size_t i = 0; i < ps.size(); ++i) {
        if (i) out += ", ";
        if (const auto* j = std::get_if<m::JointName>(&ps[i])) {
          out += words::joint_words(*j);
        } else {
          out += surface(std::get<m::Surface>(ps[i]));
        }
      }
      return out + ')';
    };
    auto toward = [&](const std::optional<m::CoordinateTriple>& t) {
      return t ? ' ' + triple(*t) : std::string();
    };
    if (const auto* l = std::get_if<m::Leading>(&ij.kind)) return s + "leading " + parts(l->parts);
    if (const auto* f = std::get_if<m::Following>(&ij.kind)) {
      return s + "following " + parts(f->parts);
    }
    if (const auto* o = std::get_if<m::Outward>(&ij.kind))
      return s + "outward" + toward(o->direction);
    if (const auto* i = std::get_if<m::Inward>(&ij.kind))
      return s + "inward" + toward(i->direction);
    return s + "guidance " + surface(std::get<m::Guidance>(ij.kind).surface);
  }

  void contact_sign(const m::ContactSign& cs) {
    open("contact at " + print(cs.time));
    for (const auto& c : cs.contacts) {
      std::string s;
      if (const auto* h = std::get_if<m::HumanObject>(&c.object)) {
        s = "person " + h->person + ' ' + surface(h->place);
      } else {
        s = "object " + quote(std::get<m::AuxiliaryObject>(c.object).description);
      }
      s += ' ';
      s += word(words::kRelation, c.relation.kind);
      for (auto mod : c.relation.modifiers) {
        s += ' ';
        s += word(words::kContactModifier, mod);
      }
      line(s);
    }
    close();
  }

  static std::string triple(const m::CoordinateTriple& t) {
    std::string s(word(words::kHorizontal, t.horizontal));
    s += ' ';
    s += word(words::kLevel, t.level);
    s += ' ';
    s += word(words::kSagittal, t.sagittal);
    return s;
  }

  static std::string segment(const m::Segment& s) {
    return "from " + words::joint_words(s.proximal) + " to " + words::joint_words(s.distal);
  }

  static std::string surface(const m::Surface& s) {
    return "surface " + segment(s.body_part) + " displacement " + print(s.displacement) +
           " point " + print(s.point);
  }

  static std::string direction(const m::DirectionDescription& d) {
    if (const auto* t = std::get_if<m::CoordinateTriple>(&d)) return triple(*t);
    const auto& mct = std::get<m::ModifiedCoordinateTriple>(d);
    std::string s = "modified " + (mct.head ? triple(*mct.head) : std::string("nil")) + " (";
    for (std::size_t i = 0; i < mct.tail.size(); ++i) {
      if (i) s += ", ";
      if (const auto* a = std::get_if<m::AngularModifier>(&mct.tail[i])) {
        s += "angular " + print(a->amount) + ' ' + triple(a->direction);
      } else {
        const auto& b = std::get<m::BendStretch>(mct.tail[i]);
        s += std::string(word(words::kBendStretch, b.kind.kind)) + ' ' + print(b.kind.degree) +
             ' ' + surface(b.direction);
      }
    }
    return s + ')';
  }

  std::string out_;
  int depth_ = 0;
};

}  // namespace

std::string print(const messages::Rational& r) { return messages::to_string(r); }

std::string print_real(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string print(const messages::Program& program) {
  Printer p;
  p.program(program);
  return p.take();
}

}  // namespace labansim::notation
