#include "frontends/led_compile.hpp"

#include <algorithm>
#include <numeric>

#include "frontends/led_reader.hpp"

namespace labansim::frontends::led {
namespace {

using messages::Horizontal;
using messages::Level;
using messages::Sagittal;

constexpr int kWholeBody = 255;

JointName sided(bool left, JointName l, JointName r) { return left ? l : r; }

std::string item_name(const LedSymbol& s) {
  return std::string(menu_name(s.menu)) + " " + std::to_string(s.item);
}

/// The bend of a Volm item (LINTEL: 1 relaxed, 3 bent; 2 straight and 4 stretched leave the
/// arm straight). Our degrees (docs/frontends.md): bent 1/2, relaxed 1/4.
std::optional<Rational> bend_of(int volume) {
  if (volume == 3) return Rational(1, 2);
  if (volume == 1) return Rational(1, 4);
  return std::nullopt;
}

}  // namespace

std::optional<messages::CoordinateTriple> dirn_triple(int item, LedLevel level) {
  if (item < 1 || item > 11 || level == LedLevel::blank) return std::nullopt;
  static constexpr std::pair<Horizontal, Sagittal> kItems[12] = {
      {Horizontal::place, Sagittal::place},     // (none)
      {Horizontal::place, Sagittal::forward},   // 1 forward (right side)
      {Horizontal::right, Sagittal::forward},   // 2 right diagonal forward
      {Horizontal::right, Sagittal::place},     // 3 right side
      {Horizontal::right, Sagittal::backward},  // 4 right diagonal back
      {Horizontal::place, Sagittal::backward},  // 5 back (right side)
      {Horizontal::place, Sagittal::backward},  // 6 back (left side)
      {Horizontal::left, Sagittal::backward},   // 7 left diagonal back
      {Horizontal::left, Sagittal::place},      // 8 left side
      {Horizontal::left, Sagittal::forward},    // 9 left diagonal forward
      {Horizontal::place, Sagittal::forward},   // 10 forward (left side)
      {Horizontal::place, Sagittal::place},     // 11 place
  };
  const auto [h, s] = kItems[item];
  const Level l = level == LedLevel::low ? Level::low
                  : level == LedLevel::middle ? Level::middle : Level::high;
  return messages::CoordinateTriple{h, l, s};
}

bool StreamBuilder::add(const Rational& start, messages::Instruction instruction) {
  if (start < end_) return false;
  if (start > end_) substream_.instructions.push_back(messages::NullInstruction{start - end_});
  end_ = start + messages::duration_of(instruction);
  substream_.instructions.push_back(std::move(instruction));
  return true;
}

Compiler::Compiler(const LedScore& score, std::string_view file, const Rational& seconds_per_pixel,
                   Diagnostics& warnings)
    : score_(score), file_(file), seconds_per_pixel_(seconds_per_pixel), warnings_(warnings) {
  notes_.resize(score.symbols.size());
  order_.resize(score.symbols.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int a, int b) { return symbol(a).y < symbol(b).y; });
  for (int k : order_) {
    order_y_.push_back(symbol(k).y);
    if (symbol(k).menu != LedMenu::stav) tallest_ = std::max(tallest_, symbol(k).height);
  }
  figures_.resize(score.staves.size());
  for (std::size_t i = 0; i < figures_.size(); ++i) {
    figures_[i].program.name = "staff_" + std::to_string(i + 1);
  }
}

Rational Compiler::start_of(const LedSymbol& s) const {
  if (in_start(s)) return Rational(0);
  return Rational(s.y - score_.start_y);
}

Rational Compiler::duration_of(const LedSymbol& s) const {
  if (in_start(s)) return Rational(score_.double_bar_y - score_.start_y);
  return Rational(s.height);
}

void Compiler::skip(int k, const std::string& reason) {
  const LedSymbol& s = symbol(k);
  Diagnostic d;
  d.file = file_;
  d.position = SourcePosition{s.line, 1};
  d.message = "not compiled: " + item_name(s) + " (column " + std::to_string(s.column) +
              " of staff " + std::to_string(s.staff + 1) + "): " + reason;
  warnings_.add(std::move(d));
  notes_[static_cast<std::size_t>(k)].used = true;
  notes_[static_cast<std::size_t>(k)].listed = true;
}

std::vector<bool> Compiler::compiled() const {
  std::vector<bool> out;
  for (const auto& n : notes_) out.push_back(n.used && !n.listed);
  return out;
}

void Compiler::note(int k, const std::string& what) {
  const LedSymbol& s = symbol(k);
  Diagnostic d;
  d.file = file_;
  d.position = SourcePosition{s.line, 1};
  d.message = item_name(s) + ": " + what;
  warnings_.add(std::move(d));
}

bool Compiler::progress(Figure& f, std::optional<JointName> agent, const Rational& start,
                        messages::Instruction instruction) {
  const int key = agent ? static_cast<int>(*agent) : kWholeBody;
  auto it = f.agent_end.find(key);
  if (it != f.agent_end.end() && start < it->second) return false;
  f.agent_end[key] = start + messages::duration_of(instruction);
  messages::ProgressionInstruction p;
  if (agent) {
    p.agent = *agent;
  } else {
    p.agent = messages::WholeBody{};
  }
  p.start = start;
  messages::Substream one;
  one.instructions.push_back(std::move(instruction));
  p.action.substreams.push_back(std::move(one));
  f.program.progression.instructions.push_back(std::move(p));
  return true;
}

std::pair<std::size_t, std::size_t> Compiler::window(int y1, int y2) const {
  const auto first = std::lower_bound(order_y_.begin(), order_y_.end(), y1 - tallest_);
  const auto last = std::upper_bound(order_y_.begin(), order_y_.end(), y2);
  return {static_cast<std::size_t>(first - order_y_.begin()),
          static_cast<std::size_t>(last - order_y_.begin())};
}

std::vector<int> Compiler::overlapping(LedMenu menu, int x1, int x2, int y1, int y2) const {
  std::vector<int> out;
  const auto [first, last] = window(y1, y2);
  for (std::size_t i = first; i < last; ++i) {
    const int k = order_[i];
    const LedSymbol& s = symbol(k);
    if (s.menu == menu && overlap(x1, x2, s.x, s.x2()) > 0 && overlap(y1, y2, s.y, s.y2()) > 0)
      out.push_back(k);
  }
  return out;
}

void Compiler::compile_direction(int k) {
  const LedSymbol& s = symbol(k);
  const SymbolNotes& n = notes_[static_cast<std::size_t>(k)];
  Figure& f = figures_[static_cast<std::size_t>(s.staff)];
  if (s.item < 1 || s.item > 11) return skip(k, "a direction item is 1 to 11");
  if (s.level == LedLevel::blank) return skip(k, "a direction sign needs a level (L, M or H)");
  if (duration_of(s) <= 0) return skip(k, "a sign of height 0 has no duration");
  auto t = *dirn_triple(s.item, s.level);
  const bool left = s.column < 0;
  const int a = left ? -s.column : s.column;
  if (n.presign == Presign::limb) {
    return skip(k, "governed by the limb presign on line " +
                       std::to_string(symbol(n.presign_symbol).line) +
                       ": LINTEL reads limb presigns only for holds");
  }
  if (n.presign == Presign::head || n.presign == Presign::chest) {
    // LINTEL's head ('C' presign) and chest (hold + area 9): the part tilts toward the
    // direction; place is upright.
    if (t.horizontal == Horizontal::place && t.sagittal == Sagittal::place) t.level = Level::high;
    const bool head = n.presign == Presign::head;
    return compile_limb(f, k, t, head ? JointName::head : JointName::center_shoulder,
                        head ? JointName::center_shoulder : JointName::upper_rim_of_pelvis,
                        head ? "head" : "chest");
  }
  if (a == 1) return compile_support(f, k, t);
  if (a == 2) return skip(k, "a direction sign in column 2 (LINTEL's turn and tap column) means nothing");
  if (a == 3) {
    if (t.horizontal == Horizontal::place && t.sagittal == Sagittal::place && t.level != Level::low)
      return skip(k, "a leg gesture 'place' above low has no direction");
    return compile_limb(f, k, t, sided(left, JointName::left_ankle, JointName::right_ankle),
                        sided(left, JointName::left_hip, JointName::right_hip), "leg");
  }
  if (a <= 6) {
    if (t.horizontal == Horizontal::place && t.sagittal == Sagittal::place && t.level == Level::middle)
      return skip(k, "an arm's 'place middle' has no direction");
    return compile_limb(f, k, t, sided(left, JointName::left_wrist, JointName::right_wrist),
                        sided(left, JointName::left_shoulder, JointName::right_shoulder), "arm");
  }
  skip(k, "column 7 holds no body part");
}

void Compiler::compile_support(Figure& f, int k, const messages::CoordinateTriple& t) {
  const LedSymbol& s = symbol(k);
  if (in_start(s)) {
    return skip(k, "a support sign of the starting position: the figure starts standing on "
                   "both feet");
  }
  const bool left = s.column < 0;
  messages::DirectionSign d;
  d.duration = duration_of(s);
  d.direction = t;
  d.proximal_joint = sided(left, JointName::left_hip, JointName::right_hip);
  d.kind = messages::DescriptionKind::movement;
  if (!progress(f, sided(left, JointName::left_ankle, JointName::right_ankle), start_of(s), d)) {
    return skip(k, "it overlaps the previous support or turn of the same foot");
  }
  notes_[static_cast<std::size_t>(k)].used = true;
}

void Compiler::compile_limb(Figure& f, int k, const messages::CoordinateTriple& t, JointName joint,
                            JointName proximal, const char* part) {
  const LedSymbol& s = symbol(k);
  const SymbolNotes& n = notes_[static_cast<std::size_t>(k)];
  messages::DirectionSign d;
  d.duration = duration_of(s);
  d.proximal_joint = proximal;
  d.kind = messages::DescriptionKind::position;
  d.direction = t;
  const auto bend = bend_of(n.volume);
  if (bend && std::string_view(part) == "arm") {
    // The inside of the elbow is covered: the upper arm's front, its surface's point 0, which is
    // the elbow's flexion direction (docs/language.md, radial modifiers; docs/body.md).
    const bool left = s.column < 0;
    messages::ModifiedCoordinateTriple m;
    m.head = t;
    m.tail.push_back(messages::BendStretch{
        {messages::BendStretchKind::bend, *bend},
        messages::Surface{{sided(left, JointName::left_shoulder, JointName::right_shoulder),
                           sided(left, JointName::left_wrist, JointName::right_wrist)},
                          Rational(1, 2), Rational(0)}});
    d.direction = m;
  }
  if (!f.streams[joint].add(start_of(s), d)) {
    return skip(k, std::string("it overlaps the previous sign of the same ") + part);
  }
  notes_[static_cast<std::size_t>(k)].used = true;
}

void Compiler::compile_remaining(int k) {
  const LedSymbol& s = symbol(k);
  switch (s.menu) {
    case LedMenu::keys:
      if (s.item == 8) return skip(k, "a head presign ('C') governs no direction or turn sign just above it");
      if (!s.text.empty()) return skip(k, "a key sign with text '" + s.text + "' (a bar number: layout)");
      return skip(k, "LINTEL reads only the head presign among the key signs");
    case LedMenu::area:
      return skip(k, "an area sign that is part of no contact bow and no chest presign");
    case LedMenu::misc:
      if (s.item == 1) return skip(k, "a contact bow needs a hand (Limb 4, 9) or body (Area 1, 2, 5) sign at each end");
      if (s.item == 2 || s.item == 3) return skip(k, "a release with no contact of its figure before it");
      return skip(k, "taps and the other miscellaneous signs are not compiled");
    case LedMenu::limb:
      return skip(k, "a limb presign: LINTEL reads limb signs only for holds (hands at a contact bow)");
    case LedMenu::volm:
      if (s.item >= 1 && s.item <= 4)
        return skip(k, "a relaxed, straight, bent or stretched sign modifies no arm direction sign just above it");
      if (s.item == 7) {
        // A hold sign alone: the part keeps its place, which it does with no instruction (a
        // joint processor with none moves nothing, and no other moves it relative to its
        // parent). With an area 9 sign it is the chest presign (led_presigns.cpp).
        notes_[static_cast<std::size_t>(k)].used = true;
        return;
      }
      return skip(k, "space holds and coordinate signs are not compiled");
    case LedMenu::ways: return skip(k, "path signs are not compiled");
    default: return skip(k, "not a sign labansim compiles");
  }
}

messages::Program Compiler::run() {
  find_volumes();
  find_pins();
  compile_contacts();
  find_presigns();
  for (int k : order_) {
    const LedSymbol& s = symbol(k);
    if (s.menu == LedMenu::stav || s.menu == LedMenu::bars) {  // the staves and the time
      notes_[static_cast<std::size_t>(k)].used = true;
      continue;
    }
    if (notes_[static_cast<std::size_t>(k)].used) continue;
    switch (s.menu) {
      case LedMenu::dirn: compile_direction(k); break;
      case LedMenu::rotn: compile_turn(k); break;
      case LedMenu::face: compile_facing(k); break;
      case LedMenu::pins: compile_pin(k); break;
      default: compile_remaining(k); break;
    }
  }
  for (int k : score_.unused_staff_lines) {
    skip(k, "a staff line left over when the staff lines are taken in threes");
  }
  // Never silently dropped: whatever no rule took is listed.
  for (int k : order_) {
    if (!notes_[static_cast<std::size_t>(k)].used) skip(k, "no rule of the LED front end reads it");
  }
  messages::Program program;
  program.settings.seconds_per_time_unit = seconds_per_pixel_;
  program.settings.convention = messages::CoordinateConvention::sphere;
  for (auto& f : figures_) {
    for (auto& [joint, builder] : f.streams) {
      if (!builder.empty()) {
        f.program.streams.push_back(messages::JointStream{joint, std::move(builder).stream()});
      }
    }
    program.figures.push_back(std::move(f.program));
  }
  return program;
}

}  // namespace labansim::frontends::led

namespace labansim::frontends {

Result<messages::Program> read_led(std::string_view text, std::string_view file,
                                   const ReadOptions& options, Diagnostics& warnings) {
  auto score = parse_led(text, file);
  if (!score) return failure(std::move(score).error());
  const messages::Rational bpm = options.bpm.value_or(messages::Rational(kLintelBeatsPerMinute));
  if (bpm <= 0 || bpm > 10000) {
    Diagnostics d;
    Diagnostic e;
    e.file = std::string(file);
    e.message = "the tempo must be between 0 and 10000 beats per minute";
    d.add(std::move(e));
    return failure(std::move(d));
  }
  // LINTEL: 23 pixels a beat; one time unit is one pixel.
  const messages::Rational seconds_per_pixel = messages::Rational(60) / (bpm * kPixelsPerBeat);
  return led::Compiler(score.value(), file, seconds_per_pixel, warnings).run();
}

}  // namespace labansim::frontends
