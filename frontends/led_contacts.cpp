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

void Compiler::compile_contacts() {
  struct Held {
    Place a, b;
    Rational since;
    bool open = true;
  };
  std::vector<Held> held;
  const auto end_place = [&](int x, const LedSymbol& bow) -> std::optional<Place> {
    const auto [first, last] = window(bow.y, bow.y2() + kLedStep);
    for (std::size_t i = first; i < last; ++i) {
      const int k = order_[i];
      const LedSymbol& s = symbol(k);
      if (notes_[static_cast<std::size_t>(k)].used) continue;
      if (overlap(x - kLedStep / 2, x + kLedStep / 2, s.x, s.x2()) <= 0 ||
          overlap(bow.y, bow.y2() + kLedStep, s.y, s.y2()) <= 0)
        continue;
      if (auto surface = surface_of(s)) return Place{s.staff, *surface, k};
    }
    return std::nullopt;
  };
  for (int k : order_) {
    const LedSymbol& s = symbol(k);
    if (s.menu != LedMenu::misc) continue;
    if (s.item == 1) {
      const auto a = end_place(s.x, s);
      if (!a) continue;
      notes_[static_cast<std::size_t>(a->symbol)].used = true;  // not the other end's sign too
      const auto b = end_place(s.x2(), s);
      if (!b) {
        notes_[static_cast<std::size_t>(a->symbol)].used = false;
        continue;
      }
      notes_[static_cast<std::size_t>(b->symbol)].used = true;
      notes_[static_cast<std::size_t>(k)].used = true;
      // LINTEL's 'held' sign (Volm 1 on the bow) belongs to the hold.
      for (int v : overlapping(LedMenu::volm, s.x, s.x2(), s.y - kLedStep, s.y2())) {
        if (symbol(v).item == 1 && !notes_[static_cast<std::size_t>(v)].used) {
          notes_[static_cast<std::size_t>(v)].used = true;
          break;
        }
      }
      messages::ContactSign sign;
      sign.time = start_of(s);
      const auto& fa = figures_[static_cast<std::size_t>(a->figure)].program.name;
      const auto& fb = figures_[static_cast<std::size_t>(b->figure)].program.name;
      sign.contacts.push_back(contact(fa, a->surface, messages::RelationKind::touch, true));
      sign.contacts.push_back(contact(fb, b->surface, messages::RelationKind::touch, true));
      figures_[static_cast<std::size_t>(a->figure)].program.contacts.signs.push_back(sign);
      held.push_back(Held{*a, *b, sign.time});
    } else if (s.item == 2 || s.item == 3) {
      // LINTEL's lrelease: a release ends the holds of its figure (a sign naming the same two
      // places without `maintain` ends the maintenance, docs/contacts.md).
      const Rational at = start_of(s);
      bool any = false;
      for (auto& h : held) {
        if (!h.open || at <= h.since || (h.a.figure != s.staff && h.b.figure != s.staff)) continue;
        messages::ContactSign sign;
        sign.time = at;
        const auto& fa = figures_[static_cast<std::size_t>(h.a.figure)].program.name;
        const auto& fb = figures_[static_cast<std::size_t>(h.b.figure)].program.name;
        sign.contacts.push_back(contact(fa, h.a.surface, messages::RelationKind::relate, false));
        sign.contacts.push_back(contact(fb, h.b.surface, messages::RelationKind::relate, false));
        figures_[static_cast<std::size_t>(h.a.figure)].program.contacts.signs.push_back(sign);
        h.open = false;
        any = true;
      }
      if (any) notes_[static_cast<std::size_t>(k)].used = true;
      held.erase(std::remove_if(held.begin(), held.end(), [](const Held& h) { return !h.open; }),
                 held.end());
    }
  }
}

}  // namespace labansim::frontends::led
