// Contact bows and releases (Misc 1, 2, 3) between the hands and bodies of the figures: what
// LINTEL's holds are made of (docs/frontends.md "LED scores", "Holds").
#include "frontends/led_compile.hpp"

#include <algorithm>

namespace labansim::frontends::led {
namespace {

using messages::Surface;

/// A place on a figure's body that a bow's end names.
struct Place {
  int figure = 0;
  Surface surface;
  int symbol = -1;
};

/// LINTEL's lbows: the signs at a bow's end (Limb 4 left hand, 9 right hand; Area 1 and 2
/// front, 5 back), our surfaces: the palm (the hands' clap, examples/hand_clap.score) and
/// the middle of the chest's front or back (§2.2.1's chest runs shoulder to shoulder).
std::optional<Surface> surface_of(const LedSymbol& s) {
  if (s.menu == LedMenu::limb && (s.item == 4 || s.item == 9)) {
    const bool left = s.item == 4;
    return Surface{{left ? JointName::left_wrist : JointName::right_wrist,
                    left ? JointName::left_end_of_hand : JointName::right_end_of_hand},
                   Rational(1, 2), Rational(1, 4)};
  }
  if (s.menu == LedMenu::area && (s.item == 1 || s.item == 2 || s.item == 5)) {
    return Surface{{JointName::right_shoulder, JointName::left_shoulder}, Rational(1, 2),
                   s.item == 5 ? Rational(1, 2) : Rational(0)};
  }
  return std::nullopt;
}

messages::Contact contact(const std::string& person, const Surface& place,
                          messages::RelationKind kind, bool maintain) {
  messages::Contact c;
  c.object = messages::HumanObject{person, place};
  c.relation.kind = kind;
  if (maintain) c.relation.modifiers.push_back(messages::ContactModifier::maintain);
  return c;
}

}  // namespace

namespace {

/// A contact made by a bow and not yet released.
struct Held {
  Place a, b;
  Rational since;
};

/// The place a bow's end at `x` names: the first hand or body sign there not yet used.
std::optional<Place> end_place(Compiler& c, int x, const LedSymbol& bow) {
  const auto [first, last] = c.window(bow.y, bow.y2() + kLedStep);
  for (std::size_t i = first; i < last; ++i) {
    const int k = c.order_[i];
    const LedSymbol& s = c.symbol(k);
    if (c.notes_[static_cast<std::size_t>(k)].used) continue;
    if (overlap(x - kLedStep / 2, x + kLedStep / 2, s.x, s.x2()) <= 0 ||
        overlap(bow.y, bow.y2() + kLedStep, s.y, s.y2()) <= 0)
      continue;
    if (auto surface = surface_of(s)) return Place{s.staff, *surface, k};
  }
  return std::nullopt;
}

/// The contact sign between two places, kept in the first figure's contact program.
void sign_contact(Compiler& c, const Rational& at, const Place& a, const Place& b,
                  messages::RelationKind kind, bool maintain) {
  messages::ContactSign sign;
  sign.time = at;
  auto& fa = c.figures_[static_cast<std::size_t>(a.figure)].program;
  sign.contacts.push_back(contact(fa.name, a.surface, kind, maintain));
  sign.contacts.push_back(
      contact(c.figures_[static_cast<std::size_t>(b.figure)].program.name, b.surface, kind, maintain));
  fa.contacts.signs.push_back(std::move(sign));
}

/// A bow with a place at each end: their contact, `touch maintain` (LINTEL's lbows).
std::optional<Held> bow(Compiler& c, int k) {
  const LedSymbol& s = c.symbol(k);
  const auto a = end_place(c, s.x, s);
  if (!a) return std::nullopt;
  c.notes_[static_cast<std::size_t>(a->symbol)].used = true;  // not the other end's sign too
  const auto b = end_place(c, s.x2(), s);
  if (!b) {
    c.notes_[static_cast<std::size_t>(a->symbol)].used = false;
    return std::nullopt;
  }
  c.notes_[static_cast<std::size_t>(b->symbol)].used = true;
  c.notes_[static_cast<std::size_t>(k)].used = true;
  // LINTEL's 'held' sign (Volm 1 on the bow) belongs to the hold.
  for (int v : c.overlapping(LedMenu::volm, s.x, s.x2(), s.y - kLedStep, s.y2())) {
    if (c.symbol(v).item == 1 && !c.notes_[static_cast<std::size_t>(v)].used) {
      c.notes_[static_cast<std::size_t>(v)].used = true;
      break;
    }
  }
  const Rational at = c.start_of(s);
  sign_contact(c, at, *a, *b, messages::RelationKind::touch, true);
  return Held{*a, *b, at};
}

}  // namespace

void Compiler::compile_contacts() {
  std::vector<Held> held;
  for (int k : order_) {
    const LedSymbol& s = symbol(k);
    if (s.menu != LedMenu::misc) continue;
    if (s.item == 1) {
      if (auto h = bow(*this, k)) held.push_back(*h);
      continue;
    }
    if (s.item != 2 && s.item != 3) continue;
    // LINTEL's lrelease: a release ends the holds of its figure (a sign naming the same two
    // places without `maintain` ends the maintenance, docs/contacts.md).
    const Rational at = start_of(s);
    const auto released = [&](const Held& h) {
      return at > h.since && (h.a.figure == s.staff || h.b.figure == s.staff);
    };
    for (const Held& h : held) {
      if (!released(h)) continue;
      sign_contact(*this, at, h.a, h.b, messages::RelationKind::relate, false);
      notes_[static_cast<std::size_t>(k)].used = true;
    }
    held.erase(std::remove_if(held.begin(), held.end(), released), held.end());
  }
}

}  // namespace labansim::frontends::led
