// What governs a sign besides its column: the bent/stretched signs below arm signs (LINTEL's
// lbent) and the presigns (the head's 'C', the chest's hold and area 9, a limb) below the next
// sign of their column (docs/frontends.md "LED scores").
#include <algorithm>

#include "frontends/led_compile.hpp"

namespace labansim::frontends::led {

void Compiler::find_volumes() {
  // LINTEL's lbent: a Volm sign (items 1..4) modifies the next direction sign above it that
  // overlaps it across and whose extent meets the Volm's height above its top.
  for (int v : order_) {
    const LedSymbol& s = symbol(v);
    if (s.menu != LedMenu::volm || s.item < 1 || s.item > 4) continue;
    const auto [first, last] = window(s.y, s.y2() + s.height);
    for (std::size_t i = first; i < last; ++i) {
      const int k = order_[i];
      const LedSymbol& d = symbol(k);
      if (d.menu != LedMenu::dirn || d.staff != s.staff || d.y < s.y) continue;
      const int a = d.column < 0 ? -d.column : d.column;
      if (a < 4 || a > 6 || notes_[static_cast<std::size_t>(k)].volume != 0) continue;
      if (overlap(s.x, s.x2(), d.x, d.x2()) > 0 && overlap(s.y2(), s.y2() + s.height, d.y, d.y2()) > 0) {
        notes_[static_cast<std::size_t>(k)].volume = s.item;
        notes_[static_cast<std::size_t>(v)].used = true;
        break;
      }
    }
  }
}

void Compiler::find_presigns() {
  for (int p : order_) {
    const LedSymbol& s = symbol(p);
    if (notes_[static_cast<std::size_t>(p)].used) continue;
    Presign kind = Presign::none;
    int top = s.y2();
    int partner = -1;
    if (s.menu == LedMenu::keys && s.item == 8) kind = Presign::head;
    if (s.menu == LedMenu::limb) kind = Presign::limb;
    if (s.menu == LedMenu::volm && s.item == 7) {
      // LINTEL's chest: a body hold sign with an area 9 sign in the same column.
      const auto [first, last] = window(s.y - kLedStep, s.y2() + kLedStep);
      for (std::size_t i = first; i < last; ++i) {
        const int a = order_[i];
        const LedSymbol& q = symbol(a);
        if (q.menu == LedMenu::area && q.item == 9 && q.staff == s.staff && q.column == s.column &&
            !notes_[static_cast<std::size_t>(a)].used &&
            overlap(s.y - kLedStep, s.y2() + kLedStep, q.y, q.y2()) > 0) {
          partner = a;
          kind = Presign::chest;
          top = std::max(top, q.y2());
          break;
        }
      }
    }
    if (kind == Presign::none) continue;
    const auto [first, last] = window(s.y, top + 2 * kLedStep);
    for (std::size_t i = first; i < last; ++i) {
      const int k = order_[i];
      const LedSymbol& g = symbol(k);
      if ((g.menu != LedMenu::dirn && g.menu != LedMenu::rotn) || g.staff != s.staff ||
          g.column != s.column || g.y < s.y || g.y > top + 2 * kLedStep)
        continue;
      auto& n = notes_[static_cast<std::size_t>(k)];
      if (n.presign != Presign::none || n.used) continue;
      n.presign = kind;
      n.presign_symbol = p;
      if (kind != Presign::limb) {
        notes_[static_cast<std::size_t>(p)].used = true;
        if (partner >= 0) notes_[static_cast<std::size_t>(partner)].used = true;
      }
      break;
    }
  }
}

}  // namespace labansim::frontends::led
