// The validator, part 1: program, figures, streams and concurrencies, the progression stream,
// the contact program.
#include "notation/validator.hpp"

#include <algorithm>
#include <cmath>

#include "notation/printer.hpp"
#include "notation/validator_impl.hpp"
#include "notation/words.hpp"

namespace labansim::notation {
namespace detail {
namespace {

bool is_word(std::string_view s) {
  if (s.empty()) return false;
  auto start = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!start(s.front())) return false;
  return std::all_of(s.begin(), s.end(),
                     [&](char c) { return start(c) || (c >= '0' && c <= '9') || c == '-'; });
}

// The bounds of the score's settings (docs/language.md "Settings"): frames per second as
// `run --rate` allows, and seconds per time unit.
constexpr int kMaxFrameRate = 10'000;
constexpr int kMaxSecondsPerUnit = 3'600;

}  // namespace

std::string quoted_joint(body::JointName j) { return "'" + words::joint_words(j) + "'"; }

std::string path_index(const std::string& path, std::string_view name, std::size_t i) {
  return path + '/' + std::string(name) + std::to_string(i);
}

void Validator::report(const std::string& path, std::string message, std::string expected,
                       std::string found) {
  Diagnostic d{std::string(options_.file), {},  std::move(message), std::move(expected),
               std::move(found),           path};
  if (options_.source_map && !diags_.full()) {
    if (auto p = position_of_path(*options_.source_map, path, options_.text)) {
      d.position = *p;
      d.path.clear();
    }
  }
  diags_.add(std::move(d));
}

void Validator::program(const m::Program& p) {
  const auto& s = p.settings;
  if (s.seconds_per_time_unit && s.seconds_per_time_unit->numerator() <= 0) {
    report("/seconds_per_time_unit", "seconds per time unit must be positive", "a number > 0",
           print(*s.seconds_per_time_unit));
  }
  if (s.frame_rate && s.frame_rate->numerator() <= 0) {
    report("/frame_rate", "the frame rate must be positive", "a number > 0", print(*s.frame_rate));
  }
  // Choice (docs/language.md "Settings"): the settings are bounded as the command line's
  // options are (`run --rate`, `body --height`, `body --mass`); an hour per time unit at most.
  if (s.seconds_per_time_unit && *s.seconds_per_time_unit > m::Rational(kMaxSecondsPerUnit)) {
    report("/seconds_per_time_unit", "seconds per time unit is too large",
           "at most " + std::to_string(kMaxSecondsPerUnit) + " seconds",
           print(*s.seconds_per_time_unit));
  }
  if (s.frame_rate && s.frame_rate->numerator() > 0 &&
      (*s.frame_rate < m::Rational(1, 1000) || *s.frame_rate > m::Rational(kMaxFrameRate))) {
    report("/frame_rate", "the frame rate is out of range",
           "1/1000 to " + std::to_string(kMaxFrameRate) + " frames per second, as --rate",
           print(*s.frame_rate));
  }
  for (std::size_t i = 0; i < p.figures.size(); ++i) {
    const auto& name = p.figures[i].name;
    const std::string path = path_index("", "figure", i);
    if (!is_word(name)) {
      report(path + "/name", "a figure name is a word", "letters, digits, _ and -", name);
    } else if (name.size() > kMaxFigureName) {
      // Choice (docs/language.md): every frame line and every message of the trace names it.
      report(path + "/name", "the figure name is too long",
             "at most " + std::to_string(kMaxFigureName) + " characters",
             std::to_string(name.size()) + " characters");
    }
    if (std::find(figure_names_.begin(), figure_names_.end(), name) != figure_names_.end()) {
      report(path + "/name", "figure '" + name + "' is declared twice", "one figure per name");
    }
    figure_names_.push_back(name);
  }
  objects(p.objects);
  for (std::size_t i = 0; i < p.figures.size(); ++i) {
    figure(p.figures[i], path_index("", "figure", i));
  }
}

void Validator::objects(const std::vector<m::ObjectDeclaration>& objects) {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto& o = objects[i];
    const std::string path = path_index("", "object", i);
    text_field(o.name, path + "/name", "the object name");
    if (m::is_floor_name(o.name)) {
      report(path + "/name", "the floor is always in the room and cannot be declared",
             "another name", "'" + o.name + "'");
    } else if (std::find(object_names_.begin(), object_names_.end(), o.name) !=
               object_names_.end()) {
      report(path + "/name", "object '" + o.name + "' is declared twice", "one object per name");
    }
    object_names_.push_back(o.name);
    auto finite = [](const m::Vector& v) {
      return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    if (const auto* bar = std::get_if<m::BarObject>(&o.shape)) {
      if (!finite(bar->from) || !finite(bar->to) || !std::isfinite(bar->radius)) {
        report(path, "an object's coordinates are not finite", "finite numbers");
      } else if (bar->from == bar->to) {
        report(path + "/to", "the two ends of a bar must differ", "two different points");
      }
      if (!(bar->radius > 0)) {
        report(path + "/radius", "the radius of a bar must be positive", "a number > 0");
      }
    } else {
      const auto& box = std::get<m::BoxObject>(o.shape);
      if (!finite(box.centre) || !finite(box.size)) {
        report(path, "an object's coordinates are not finite", "finite numbers");
      } else if (!(box.size.x > 0 && box.size.y > 0 && box.size.z > 0)) {
        report(path + "/size", "the edge lengths of a box must be positive", "three numbers > 0");
      }
    }
  }
}

void Validator::text_field(std::string_view s, const std::string& path, std::string_view what) {
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      report(path, std::string(what) + " holds a control character", "printable text");
      return;
    }
  }
}

void Validator::figure(const m::FigureProgram& f, const std::string& path) {
  if (f.height && f.height->numerator() <= 0) {
    report(path + "/height", "the height must be positive", "a number of metres > 0",
           print(*f.height));
  } else if (f.height && (*f.height < m::Rational(3, 10) || *f.height > m::Rational(3))) {
    report(path + "/height", "the height is out of range", "0.3 to 3 metres, as body --height",
           print(*f.height));
  }
  if (f.mass && f.mass->numerator() <= 0) {
    report(path + "/mass", "the mass must be positive", "a number of kilograms > 0",
           print(*f.mass));
  } else if (f.mass && (*f.mass < m::Rational(1) || *f.mass > m::Rational(500))) {
    report(path + "/mass", "the mass is out of range", "1 to 500 kilograms, as body --mass",
           print(*f.mass));
  }
  if (f.body_file) text_field(*f.body_file, path, "the body file name");
  if (f.facing && (f.facing->magnitude < m::Rational(0) || f.facing->magnitude > m::Rational(1))) {
    report(path + "/facing", "the starting facing is out of range",
           "a part of a turn from 0 to 1", print(f.facing->magnitude));
  }
  std::optional<body::Rooting> rooting;
  if (f.root && *f.root == body::JointName::center_of_gravity) {
    report(path + "/root", "the root must be a body joint, not the center of gravity",
           "a joint of Figure 3.1", "'center of gravity'");
  } else {
    rooting.emplace(f.root.value_or(body::JointName::center_hip));
  }
  const body::Rooting* r = rooting ? &*rooting : nullptr;

  std::vector<body::JointName> seen;
  for (std::size_t j = 0; j < f.streams.size(); ++j) {
    const auto& js = f.streams[j];
    const std::string sp = path_index(path, "stream", j);
    std::optional<body::JointName> distal = js.joint;
    if (js.joint == body::JointName::center_of_gravity) {
      report(sp + "/joint", "the center of gravity has no joint processor",
             "a joint of Figure 3.1 (the progression processor moves the center of gravity)",
             "'center of gravity'");
      distal.reset();
    }
    if (std::find(seen.begin(), seen.end(), js.joint) != seen.end()) {
      report(sp + "/joint", "a second stream for " + quoted_joint(js.joint),
             "one stream per joint processor");
    }
    seen.push_back(js.joint);
    bool overflow = false;
    for (std::size_t k = 0; k < js.stream.elements.size(); ++k) {
      const std::string ep = path_index(sp, "e", k);
      const auto& e = js.stream.elements[k];
      if (const auto* sub = std::get_if<m::Substream>(&e)) {
        for (std::size_t i = 0; i < sub->instructions.size(); ++i) {
          instruction(sub->instructions[i], path_index(ep, "i", i), distal, r);
        }
        if (!m::total_duration(*sub)) overflow = true;
      } else {
        if (!concurrency(std::get<m::Concurrency>(e), ep, distal, r)) overflow = true;
      }
    }
    if (!overflow && !m::total_duration(js.stream)) overflow = true;
    if (overflow) {
      report(sp, "the stream's total time overflows",
             "a total whose numerator and denominator fit in 64 bits");
    }
  }
  progression(f.progression, path, r);
  contacts(f.contacts, path);
}

std::optional<m::Rational> Validator::concurrency(const m::Concurrency& c, const std::string& path,
                                                  std::optional<body::JointName> distal,
                                                  const body::Rooting* rooting) {
  std::optional<m::Rational> first;
  bool overflow = false;
  for (std::size_t n = 0; n < c.substreams.size(); ++n) {
    const std::string sp = path_index(path, "sub", n);
    const auto& sub = c.substreams[n];
    for (std::size_t i = 0; i < sub.instructions.size(); ++i) {
      instruction(sub.instructions[i], path_index(sp, "i", i), distal, rooting);
    }
    const auto total = m::total_duration(sub);
    if (!total) {
      overflow = true;
      continue;
    }
    if (n == 0) {
      first = total;
    } else if (first && *total != *first) {
      report(sp, "substreams of a concurrency fill different durations",
             "substream 1's duration " + print(*first),
             "substream " + std::to_string(n + 1) + " lasting " + print(*total));
    }
  }
  if (c.substreams.empty()) return m::Rational{0};
  if (overflow) return std::nullopt;
  return first;
}

void Validator::progression(const m::ProgressionStream& p, const std::string& path,
                            const body::Rooting* rooting) {
  struct Interval {
    m::Agent agent;
    m::Rational start;
    m::Rational end;
  };
  std::vector<Interval> done;
  // Per agent, the latest end and the earliest start of the instructions before: an
  // instruction starting at or after the one, or ending by the other, overlaps none of them
  // (the scan below, which names the first it overlaps, is needed only otherwise).
  std::vector<std::pair<m::Agent, std::pair<m::Rational, m::Rational>>> bounds;
  for (std::size_t k = 0; k < p.instructions.size(); ++k) {
    const auto& pi = p.instructions[k];
    const std::string pp = path_index(path, "progression", k);
    std::optional<body::JointName> distal;
    if (const auto* j = std::get_if<body::JointName>(&pi.agent)) {
      distal = *j;
      if (*j == body::JointName::center_of_gravity) {
        report(pp + "/agent", "the center of gravity is not an agent", "a joint or 'whole body'",
               "'center of gravity'");
        distal.reset();
      }
      // §4.2.1 the twist of the center hip over the supports (docs/progression.md, "The twist
      // of the hips between fixed feet"): its proximal joint is not checked (chosen).
      if (*j == body::JointName::center_hip) distal.reset();
    }
    if (pi.start.numerator() < 0) {
      report(pp + "/start", "a start time cannot be negative", "a time >= 0", print(pi.start));
    }
    const auto length = concurrency(pi.action, pp, distal, rooting);
    const auto end = length ? m::checked_add(pi.start, *length) : std::nullopt;
    if (!end) {
      report(pp, "the progression instruction's end time overflows",
             "a time whose numerator and denominator fit in 64 bits");
      continue;
    }
    auto bound = std::find_if(bounds.begin(), bounds.end(),
                              [&](const auto& b) { return b.first == pi.agent; });
    const bool clear = bound == bounds.end() || m::compare(pi.start, bound->second.first) >= 0 ||
                       m::compare(*end, bound->second.second) <= 0;
    if (bound == bounds.end()) {
      bounds.push_back({pi.agent, {*end, pi.start}});
    } else {
      if (m::compare(*end, bound->second.first) > 0) bound->second.first = *end;
      if (m::compare(pi.start, bound->second.second) < 0) bound->second.second = pi.start;
    }
    for (const auto& prev : done) {
      if (clear) break;
      if (prev.agent != pi.agent) continue;
      if (m::compare(pi.start, prev.end) < 0 && m::compare(prev.start, *end) < 0) {
        const std::string who = std::holds_alternative<m::WholeBody>(pi.agent)
                                    ? std::string("'whole body'")
                                    : quoted_joint(std::get<body::JointName>(pi.agent));
        report(pp + "/start", "progression instructions of one agent overlap",
               "a start at or after " + print(prev.end) + ", when the instruction for " + who +
                   " starting at " + print(prev.start) + " ends",
               print(pi.start));
        break;
      }
    }
    done.push_back({pi.agent, pi.start, *end});
  }
  progression_shapes(p, path);  // validate_instructions.cpp
  kneels(p, path);
  progression_agents(p, path);  // validate_progression_agents.cpp
}

void Validator::contacts(const m::ContactProgram& c, const std::string& path) {
  for (std::size_t k = 0; k < c.signs.size(); ++k) {
    const auto& cs = c.signs[k];
    const std::string cp = path_index(path, "contact", k);
    if (cs.time.numerator() < 0) {
      report(cp + "/time", "a contact time cannot be negative", "a time >= 0", print(cs.time));
    }
    const bool active = std::any_of(cs.contacts.begin(), cs.contacts.end(), [](const auto& x) {
      return std::holds_alternative<m::HumanObject>(x.object) &&
             x.relation.kind != m::RelationKind::passive;
    });
    if (cs.contacts.size() >= 2 && !active) {
      report(cp, "a contact sign needs a person who is not passive (§5.2.1: contact 1 is active)",
             "a person with relate, near, touch or support");
    }
    if (cs.contacts.size() < 2) {
      report(cp, "a contact sign relates at least two objects", "two or more (object; relation)",
             std::to_string(cs.contacts.size()));
    }
    for (std::size_t n = 0; n < cs.contacts.size(); ++n) {
      const auto& contact = cs.contacts[n];
      const std::string pp = path_index(cp, "pair", n);
      if (const auto* h = std::get_if<m::HumanObject>(&contact.object)) {
        if (std::find(figure_names_.begin(), figure_names_.end(), h->person) ==
            figure_names_.end()) {
          report(pp + "/person", "contact names a person who is not a figure of this score",
                 "a figure name", "'" + h->person + "'");
        }
        surface(h->place, pp);
      } else {
        const auto& d = std::get<m::AuxiliaryObject>(contact.object).description;
        text_field(d, pp, "the object description");
        if (!m::is_floor_name(d) &&
            std::find(object_names_.begin(), object_names_.end(), d) == object_names_.end()) {
          report(pp, "contact names an object that is not in the room",
                 "\"floor\" or the name of an object declared by the score", "'" + d + "'");
        }
      }
      const auto& mods = contact.relation.modifiers;
      for (std::size_t q = 0; q < mods.size(); ++q) {
        if (std::find(mods.begin(), mods.begin() + static_cast<std::ptrdiff_t>(q), mods[q]) !=
            mods.begin() + static_cast<std::ptrdiff_t>(q)) {
          report(pp, "a contact modifier is given twice", "each modifier at most once",
                 "'" + std::string(words::word(words::kContactModifier, mods[q])) + "'");
        }
      }
    }
  }
}

}  // namespace detail

Diagnostics validate(const messages::Program& program, const ValidateOptions& options) {
  detail::Validator v(options);
  v.program(program);
  return v.take();
}

}  // namespace labansim::notation
