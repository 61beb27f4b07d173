// The validator, kneeling (docs/language.md, rule on knee agents; docs/progression.md,
// "Kneeling"): a knee as an agent of the progression block is a kneel on that knee. Accepted is
// exactly what the progression processor does: direction signs `place low place` of kind
// movement without modifiers, one substream, no overlap with any ankle's instruction or with the
// other knee's.
#include "notation/printer.hpp"
#include "notation/validator_impl.hpp"

#include <optional>

namespace labansim::notation::detail {

namespace {

bool is_knee(body::JointName j) {
  return j == body::JointName::left_knee || j == body::JointName::right_knee;
}
bool is_ankle(body::JointName j) {
  return j == body::JointName::left_ankle || j == body::JointName::right_ankle;
}
bool in_place_low(const m::DirectionDescription& d) {
  const auto* t = std::get_if<m::CoordinateTriple>(&d);
  return t && t->horizontal == m::Horizontal::place && t->level == m::Level::low &&
         t->sagittal == m::Sagittal::place;
}

struct KneelInterval {
  body::JointName joint;
  m::Rational start, end;
  std::size_t k;
};

body::JointName ankle_of(body::JointName knee) {
  return knee == body::JointName::left_knee ? body::JointName::left_ankle
                                            : body::JointName::right_ankle;
}

// A kneel's instructions: one substream of `place low place` direction signs of kind movement,
// without modifiers.
void check_kneel_signs(Validator& v, const m::ProgressionInstruction& pi, const std::string& pp) {
  if (pi.action.substreams.size() != 1) {
    v.report(pp, "a kneel has one substream", "the knee's direction signs one after the other",
             std::to_string(pi.action.substreams.size()) + " substreams");
    return;
  }
  const auto& sub = pi.action.substreams.front();
  for (std::size_t i = 0; i < sub.instructions.size(); ++i) {
    const std::string ip = path_index(path_index(pp, "sub", 0), "i", i);
    const auto* ds = std::get_if<m::DirectionSign>(&sub.instructions[i]);
    if (!ds) {
      v.report(ip, "a knee in the progression block kneels: only direction signs",
               "direction <duration> place low place proximal <hip> movement");
      continue;
    }
    if (!in_place_low(ds->direction)) {
      v.report(ip + "/direction", "a kneel is written 'place low place'",
               "the direction 'place low place' (kneeling in place)");
    }
    if (ds->kind != m::DescriptionKind::movement) {
      v.report(ip, "a kneel is a direction sign of kind movement", "'movement'", "'position'");
    }
    if (!(ds->modifiers == m::DirectionModifiers{})) {
      v.report(ip, "a kneel takes no modifiers", "no placement, deviation or inclusion");
    }
  }
}

// A knee is down from its kneel's start until the end of its ankle's first instruction at or
// after the kneel's end (the rise), or for good.
struct Down {
  std::optional<m::Rational> rise_start, rise_end;
};
std::vector<Down> downs_of(const std::vector<KneelInterval>& knees,
                           const std::vector<KneelInterval>& ankles) {
  std::vector<Down> downs;
  for (const auto& a : knees) {
    Down d;
    for (const auto& b : ankles) {
      if (b.joint != ankle_of(a.joint) || m::compare(b.start, a.end) < 0) continue;
      if (!d.rise_start || m::compare(b.start, *d.rise_start) < 0) {
        d.rise_start = b.start;
        d.rise_end = b.end;
      }
    }
    downs.push_back(d);
  }
  return downs;
}

// Kneels are done on one knee while the other foot stands, or on both knees at once (same
// start and duration, rising on both feet at once).
void check_other_knee(Validator& v, const std::vector<KneelInterval>& knees,
                      const std::vector<Down>& downs, std::size_t x, const std::string& pp) {
  const auto& a = knees[x];
  for (std::size_t y = 0; y < knees.size(); ++y) {
    const auto& b = knees[y];
    if (b.joint == a.joint || b.k >= a.k) continue;
    if (a.start == b.start && a.end == b.end) {
      if (downs[x].rise_start != downs[y].rise_start || downs[x].rise_end != downs[y].rise_end)
        v.report(pp, "a kneel on both knees rises on both feet at once",
                 "the two ankles' instructions after it with the same start and duration");
      continue;
    }
    const bool a_in_b = m::compare(b.start, a.start) <= 0 &&
                        (!downs[y].rise_end || m::compare(a.start, *downs[y].rise_end) < 0);
    const bool b_in_a = m::compare(a.start, b.start) <= 0 &&
                        (!downs[x].rise_end || m::compare(b.start, *downs[x].rise_end) < 0);
    if (a_in_b || b_in_a) {
      v.report(pp + "/start", "a kneel while the other knee is down is not done",
               "both knees at once (the same start and duration), or one knee after the other "
               "has risen",
               print(a.start));
    }
  }
}

// No ankle's instruction overlaps a kneel, and none begins while its knee is down but the rise.
void check_ankles(Validator& v, const std::vector<KneelInterval>& knees,
                  const std::vector<KneelInterval>& ankles, const std::vector<Down>& downs,
                  std::size_t x, const std::string& path) {
  const auto& a = knees[x];
  const std::string pp = path_index(path, "progression", a.k);
  for (const auto& b : ankles) {
    if (m::compare(a.start, b.end) < 0 && m::compare(b.start, a.end) < 0) {
      v.report(pp + "/start", "a kneel overlaps an instruction of an ankle",
               "a kneel while both feet stay: a start at or after " + print(b.end) +
                   " or an end at or before " + print(b.start),
               print(a.start));
      continue;
    }
    bool rise = false;
    for (std::size_t z = 0; z < knees.size(); ++z)
      rise = rise || (ankle_of(knees[z].joint) == b.joint && downs[z].rise_start == b.start);
    if (!rise && m::compare(a.start, b.start) <= 0 &&
        (!downs[x].rise_end || m::compare(b.start, *downs[x].rise_end) < 0)) {
      v.report(path_index(path, "progression", b.k) + "/start",
               "an ankle's instruction while a knee is down is not done",
               "the kneeling leg's rise first: a start at or after " +
                   (downs[x].rise_end ? print(*downs[x].rise_end) : std::string("its rise")),
               print(b.start));
    }
  }
}

}  // namespace

void Validator::kneels(const m::ProgressionStream& p, const std::string& path) {
  std::vector<KneelInterval> knees, ankles;
  for (std::size_t k = 0; k < p.instructions.size(); ++k) {
    const auto& pi = p.instructions[k];
    const auto* j = std::get_if<body::JointName>(&pi.agent);
    if (!j || (!is_knee(*j) && !is_ankle(*j))) continue;
    m::Rational length{0};
    bool sums = true;
    for (std::size_t n = 0; n < pi.action.substreams.size(); ++n) {
      const auto total = m::total_duration(pi.action.substreams[n]);
      if (!total) sums = false;
      if (n == 0 && total) length = *total;
    }
    const auto end = sums ? m::checked_add(pi.start, length) : std::nullopt;
    if (!end) continue;  // reported by progression()
    (is_knee(*j) ? knees : ankles).push_back({*j, pi.start, *end, k});
    if (is_knee(*j)) check_kneel_signs(*this, pi, path_index(path, "progression", k));
  }
  const std::vector<Down> downs = downs_of(knees, ankles);
  for (std::size_t x = 0; x < knees.size(); ++x) {
    check_other_knee(*this, knees, downs, x, path_index(path, "progression", knees[x].k));
    check_ankles(*this, knees, ankles, downs, x, path);
  }
}

}  // namespace labansim::notation::detail
