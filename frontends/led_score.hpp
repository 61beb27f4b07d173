#pragma once
// An LED `.lbn` score as LINTEL reads it (docs/frontends.md "LED scores"): one symbol a line,
// `MENU ITEM X Y STEP WIDTH HEIGHT LEVEL [text] [# comment]`; staves of three staff lines; each
// symbol's staff and column; the start of the movement at the double bar.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "support/result.hpp"

namespace labansim::frontends {

/// LED's twelve symbol menus, by their four-letter names.
enum class LedMenu : std::uint8_t {
  stav, bars, keys, dirn, rotn, area, misc, pins, face, limb, volm, ways
};
std::string_view menu_name(LedMenu m);

/// LEVEL: `L` low, `M` middle, `H` high, `B` blank (no level).
enum class LedLevel : std::uint8_t { low, middle, high, blank };

/// LINTEL's spacing of columns and symbols, pixels (`STEP`).
inline constexpr int kLedStep = 12;
/// LINTEL's pixels per beat (`lbn_ppb`).
inline constexpr int kPixelsPerBeat = 23;

struct LedSymbol {
  LedMenu menu = LedMenu::stav;
  int item = 0;
  /// Left side and bottom (y grows up the page, forward in time), drawing step, size: pixels.
  int x = 0, y = 0, step = 0, width = 0, height = 0;
  LedLevel level = LedLevel::blank;
  /// Free text after the level (a bar number's digits), comments excluded.
  std::string text;
  /// 1-based line of the file.
  int line = 0;
  /// The staff it belongs to (the nearest centre line) and its column there, as LINTEL's
  /// `lcolx`: (x + width/2 - centre) / 12, pushed one away from the centre; right positive.
  int staff = -1;
  int column = 0;

  int x2() const { return x + width; }
  int y2() const { return y + height; }
  int middle() const { return x + width / 2; }
};

/// Three staff lines: the centre one divides left and right.
struct LedStaff {
  int left = 0, centre = 0, right = 0;
  /// The symbol indices of the three lines.
  int lines[3] = {0, 0, 0};
};

struct LedScore {
  /// In file order.
  std::vector<LedSymbol> symbols;
  /// Left to right.
  std::vector<LedStaff> staves;
  /// LINTEL's `ystart`: the movement's time origin (the double bar's y - 2), pixels.
  int start_y = 0;
  /// The double bar's y: symbols below it are the starting position.
  int double_bar_y = 0;
  /// Stav lines left over when grouped in threes (listed in warnings).
  std::vector<int> unused_staff_lines;
};

/// Parses `text`: every malformed line is an error with its line:col (an unknown menu, a
/// missing or malformed field); a score with no staff or no start is an error.
Result<LedScore> parse_led(std::string_view text, std::string_view file);

/// True for menus whose symbols must stand in a staff column (|column| < 8): direction,
/// turn, volume, area, limb and path signs. Bars, staff lines, keys (bar numbers), facing signs,
/// pins and the miscellaneous signs (contact bows between staves) may stand anywhere, as LINTEL
/// reads them.
bool needs_column(LedMenu m);

}  // namespace labansim::frontends
