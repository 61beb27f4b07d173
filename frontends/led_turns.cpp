// Turn signs with their pins, facing signs and starting pins (docs/frontends.md "LED scores").
#include "frontends/led_compile.hpp"

namespace labansim::frontends::led {
namespace {

messages::RevolutionSign vertical_turn(const Rational& duration, JointName proximal, bool clockwise,
                                       const Rational& turns, messages::RevolutionOrigin origin) {
  messages::RevolutionSign r;
  r.duration = duration;
  r.proximal_joint = proximal;
  r.axis = messages::DirectionDescription{messages::CoordinateTriple{
      messages::Horizontal::place, messages::Level::high, messages::Sagittal::place}};
  r.amount.sign = clockwise ? messages::RevolutionSense::clockwise
                            : messages::RevolutionSense::counterclockwise;
  r.amount.magnitude = turns;
  r.amount.origin = origin;
  r.kind = messages::RevolutionKind::rotate;
  return r;
}

}  // namespace

void Compiler::find_pins() {
  // LINTEL's lgetpin: the pin overlapping the turn sign across, overlapping it most along.
  for (int k : order_) {
    const LedSymbol& s = symbol(k);
    if (s.menu != LedMenu::rotn || (s.item != 1 && s.item != 2)) continue;
    int best = -1, most = 0;
    for (int p : overlapping(LedMenu::pins, s.x, s.x2(), s.y, s.y2())) {
      if (notes_[static_cast<std::size_t>(p)].used) continue;
      const int along = overlap(s.y, s.y2(), symbol(p).y, symbol(p).y2());
      if (along > most) {
        most = along;
        best = p;
      }
    }
    if (best < 0) continue;
    notes_[static_cast<std::size_t>(k)].pin = best;
    notes_[static_cast<std::size_t>(best)].used = true;
  }
}

void Compiler::compile_turn(int k) {
  const LedSymbol& s = symbol(k);
  const SymbolNotes& n = notes_[static_cast<std::size_t>(k)];
  Figure& f = figures_[static_cast<std::size_t>(s.staff)];
  if (s.item != 1 && s.item != 2) {
    return skip(k, "LINTEL reads the turn signs 1 (counterclockwise) and 2 (clockwise) only");
  }
  if (duration_of(s) <= 0) return skip(k, "a sign of height 0 has no duration");
  if (n.presign == Presign::limb) return skip(k, "governed by a limb presign");
  const bool clockwise = s.item == 2;
  if (n.pin < 0) {
    return skip(k, "a turn sign with no pin beside it gives no amount (LINTEL turns 0 degrees)");
  }
  const int p = symbol(n.pin).item;
  if (p < 1 || p > 8) return skip(k, "its pin (item " + std::to_string(p) + ") is not one of the eight directions");
  // LINTEL: clockwise 45 (p - 1) degrees, counterclockwise 45 (9 - p); the forward pin a full
  // turn (LINTEL turns a counterclockwise one clockwise; here it stays counterclockwise).
  const int eighths = p == 1 ? 8 : clockwise ? p - 1 : 9 - p;
  const Rational turns(eighths, 8);
  const Rational start = start_of(s), duration = duration_of(s);
  const auto r = [&](JointName proximal) {
    return vertical_turn(duration, proximal, clockwise, turns, messages::RevolutionOrigin::current);
  };
  if (n.presign == Presign::head || n.presign == Presign::chest) {
    const bool head = n.presign == Presign::head;
    if (!f.streams[head ? JointName::head : JointName::center_shoulder].add(
            start, r(head ? JointName::neck : JointName::upper_rim_of_pelvis))) {
      return skip(k, std::string("it overlaps the previous sign of the ") + (head ? "head" : "chest"));
    }
    notes_[static_cast<std::size_t>(k)].used = true;
    return;
  }
  const int a = s.column < 0 ? -s.column : s.column;
  if (a > 2) {
    return skip(k, "a turn sign outside the support and turn columns (1, 2) with no head or "
                   "chest presign");
  }
  if (in_start(s)) return skip(k, "a turn in the starting position");
  const bool left = s.column < 0;
  // LINTEL's ldopivot: a pivot on the foot of the sign's column (a sign across both support
  // columns has the column of its middle). While that foot has a sign of its own, the whole
  // body turns instead (the feet swivel, docs/progression.md).
  if (progress(f, left ? JointName::left_ankle : JointName::right_ankle, start,
               r(left ? JointName::left_knee : JointName::right_knee))) {
    notes_[static_cast<std::size_t>(k)].used = true;
    return;
  }
  if (!progress(f, std::nullopt, start, r(JointName::center_hip))) {
    return skip(k, "it overlaps the previous turn of the whole body");
  }
  note(k, "the foot has a sign of its own meanwhile: compiled as a turn of the whole body");
  notes_[static_cast<std::size_t>(k)].used = true;
}

void Compiler::starting_facing(Figure& f, int k, int eighths) {
  const LedSymbol& s = symbol(k);
  if (f.facing_line != 0) {
    return skip(k, "the starting facing is given by line " + std::to_string(f.facing_line));
  }
  f.facing_line = s.line;
  notes_[static_cast<std::size_t>(k)].used = true;
  if (eighths % 8 == 0) return;  // the figure starts facing forward
  // Labanotation's starting facing: where the figure faces before anything moves, not a turn
  // in the starting position (which would swivel the standing feet off their spots).
  f.program.facing = messages::StartingFacing{messages::RevolutionSense::clockwise,
                                              Rational(((eighths % 8) + 8) % 8, 8)};
}

void Compiler::compile_facing(int k) {
  const LedSymbol& s = symbol(k);
  if (s.item < 1 || s.item > 8) return skip(k, "a facing item is 1 to 8");
  Figure& f = figures_[static_cast<std::size_t>(s.staff)];
  if (f.facing_line != 0) {
    return skip(k, "the starting facing is given by line " + std::to_string(f.facing_line) +
                       "; a later facing sign states the facing the turns give (LINTEL reads "
                       "the first only, and the two figures' facings for its holds)");
  }
  // LINTEL (lsethold): the figure's first facing sign turns it at the start, 45 degrees
  // clockwise per item after the first.
  starting_facing(f, k, s.item - 1);
}

void Compiler::compile_pin(int k) {
  const LedSymbol& s = symbol(k);
  if (!in_start(s)) return skip(k, "a pin that belongs to no turn sign");
  const int centre = score_.staves[static_cast<std::size_t>(s.staff)].centre;
  if (overlap(s.x, s.x2(), centre - 1, centre + 1) > 0) {
    return skip(k, "a pin under the staff's centre line marks the figure's gender for LINTEL; "
                   "labansim's figures have one body");
  }
  if (s.item < 1 || s.item > 8) return skip(k, "a starting pin is one of the eight directions");
  // LINTEL (lstart): a starting pin turns its figure 45 degrees clockwise per item after the
  // first (here the figure of the nearest staff; LINTEL tells them by the pin's fill).
  starting_facing(figures_[static_cast<std::size_t>(s.staff)], k, s.item - 1);
}

}  // namespace labansim::frontends::led
