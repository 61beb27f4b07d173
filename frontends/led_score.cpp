#include "frontends/led_score.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

namespace labansim::frontends {
namespace {

constexpr std::array<std::string_view, 12> kMenus = {
    "Stav", "Bars", "Keys", "Dirn", "Rotn", "Area", "Misc", "Pins", "Face", "Limb", "Volm", "Ways"};
constexpr std::array<std::string_view, 6> kFields = {"ITEM", "X", "Y", "STEP", "WIDTH", "HEIGHT"};
constexpr int kLargest = 1'000'000;

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string printable(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return out;
}

class LineParser {
 public:
  LineParser(std::string_view line, int number, std::string_view file, Diagnostics& errors)
      : s_(line), line_(number), file_(file), errors_(errors) {}

  /// The symbol of the line; false (after an error) when it is malformed.
  bool parse(LedSymbol& out) {
    skip();
    const std::size_t word_at = i_;
    while (i_ < s_.size() && !blank(s_[i_]) && s_[i_] != '#') ++i_;
    const std::string_view word = s_.substr(word_at, i_ - word_at);
    std::size_t m = 0;
    while (m < kMenus.size() && kMenus[m] != word) ++m;
    if (m == kMenus.size()) {
      error(word_at, "unknown symbol menu",
            "Stav, Bars, Keys, Dirn, Rotn, Area, Misc, Pins, Face, Limb, Volm or Ways",
            "'" + printable(word.substr(0, 24)) + "'");
      return false;
    }
    out.menu = static_cast<LedMenu>(m);
    out.line = line_;
    int* fields[6] = {&out.item, &out.x, &out.y, &out.step, &out.width, &out.height};
    for (std::size_t f = 0; f < 6; ++f) {
      if (!integer(*fields[f], kFields[f])) return false;
    }
    skip();
    if (at_end()) {
      error(i_, "the line has no LEVEL field", "LEVEL (L, M, H or B)", "the end of the line");
      return false;
    }
    const char l = s_[i_];
    const bool alone = i_ + 1 >= s_.size() || blank(s_[i_ + 1]) || s_[i_ + 1] == '#';
    if (!alone || (l != 'L' && l != 'M' && l != 'H' && l != 'B')) {
      error(i_, "malformed LEVEL field", "L, M, H or B", "'" + token() + "'");
      return false;
    }
    out.level = l == 'L' ? LedLevel::low : l == 'M' ? LedLevel::middle
              : l == 'H' ? LedLevel::high : LedLevel::blank;
    ++i_;
    skip();
    const std::size_t text_at = i_;
    while (i_ < s_.size() && s_[i_] != '#') ++i_;
    std::string_view text = s_.substr(text_at, i_ - text_at);
    while (!text.empty() && blank(text.back())) text.remove_suffix(1);
    out.text = std::string(text);
    if (out.item < 0 || out.width < 0 || out.height < 0) {
      error(word_at, "an item, a width and a height are not negative", {}, {});
      return false;
    }
    return true;
  }

 private:
  void skip() {
    while (i_ < s_.size() && blank(s_[i_])) ++i_;
  }
  bool at_end() const { return i_ >= s_.size() || s_[i_] == '#'; }
  /// The text at the cursor for a diagnostic: up to 24 bytes, any byte that is not printable
  /// ASCII shown as '?'.
  std::string token() const {
    std::size_t j = i_;
    while (j < s_.size() && !blank(s_[j]) && j - i_ < 24) ++j;
    return printable(s_.substr(i_, j - i_));
  }
  bool integer(int& out, std::string_view field) {
    skip();
    if (at_end()) {
      error(i_, "the line has no " + std::string(field) + " field",
            std::string(field) + " (an integer; a symbol line is MENU ITEM X Y STEP WIDTH "
                                 "HEIGHT LEVEL)",
            "the end of the line");
      return false;
    }
    const std::size_t at = i_;
    std::size_t j = i_;
    if (s_[j] == '-') ++j;
    const std::size_t digits = j;
    long long v = 0;
    while (j < s_.size() && s_[j] >= '0' && s_[j] <= '9') {
      v = v * 10 + (s_[j] - '0');
      if (v > kLargest) break;
      ++j;
    }
    const bool ends = j >= s_.size() || blank(s_[j]) || s_[j] == '#';
    if (j == digits || !ends || v > kLargest) {
      error(at, "malformed " + std::string(field) + " field",
            "an integer of at most " + std::to_string(kLargest) + " in magnitude",
            "'" + token() + "'");
      return false;
    }
    out = static_cast<int>(s_[at] == '-' ? -v : v);
    i_ = j;
    return true;
  }
  void error(std::size_t at, std::string message, std::string expected, std::string found) {
    Diagnostic d;
    d.file = std::string(file_);
    d.position = SourcePosition{line_, static_cast<int>(at) + 1};
    d.message = std::move(message);
    d.expected = std::move(expected);
    d.found = std::move(found);
    errors_.add(std::move(d));
  }

  std::string_view s_;
  std::size_t i_ = 0;
  int line_;
  std::string_view file_;
  Diagnostics& errors_;
};

Diagnostics whole_file_error(std::string_view file, std::string message) {
  Diagnostics d;
  Diagnostic e;
  e.file = std::string(file);
  e.position = SourcePosition{1, 1};
  e.message = std::move(message);
  d.add(std::move(e));
  return d;
}

/// LINTEL's `lcolx`: the column of a symbol whose middle is `x` on a staff centred at `centre`.
int column_of(int x, int centre) {
  int c = (x - centre) / kLedStep;
  return x < centre ? c - 1 : c + 1;
}

}  // namespace

std::string_view menu_name(LedMenu m) { return kMenus[static_cast<std::size_t>(m)]; }

bool needs_column(LedMenu m) {
  switch (m) {
    case LedMenu::dirn:
    case LedMenu::rotn:
    case LedMenu::volm:
    case LedMenu::limb:
    case LedMenu::area:
    case LedMenu::ways: return true;
    default: return false;
  }
}

namespace {

/// Every symbol line of `text` (comments and blank lines skipped); errors for the malformed.
void read_lines(std::string_view text, std::string_view file, LedScore& score, Diagnostics& errors) {
  score.symbols.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  int number = 0;
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    ++number;
    std::size_t i = 0;
    while (i < line.size() && blank(line[i])) ++i;
    if (i < line.size() && line[i] != '#') {
      LedSymbol s;
      if (LineParser(line, number, file, errors).parse(s)) score.symbols.push_back(std::move(s));
      if (errors.full()) break;
    }
    if (end == text.size()) break;
    start = end + 1;
  }
}

/// LINTEL's lfindstaff: the staff lines by x, in threes. False when there is no staff.
bool group_staves(LedScore& score) {
  std::vector<int> lines;
  for (std::size_t k = 0; k < score.symbols.size(); ++k) {
    if (score.symbols[k].menu == LedMenu::stav) lines.push_back(static_cast<int>(k));
  }
  if (lines.size() < 3) return false;
  const auto x = [&](int k) { return score.symbols[static_cast<std::size_t>(k)].x; };
  std::stable_sort(lines.begin(), lines.end(), [&](int a, int b) { return x(a) < x(b); });
  std::size_t j = 0;
  for (; j + 3 <= lines.size(); j += 3) {
    LedStaff st;
    for (int q = 0; q < 3; ++q) st.lines[q] = lines[j + static_cast<std::size_t>(q)];
    st.left = x(st.lines[0]);
    st.centre = x(st.lines[1]);
    st.right = x(st.lines[2]);
    score.staves.push_back(st);
  }
  for (; j < lines.size(); ++j) score.unused_staff_lines.push_back(lines[j]);
  return true;
}

/// Each symbol's nearest staff and its column there; errors for those in no column.
void place_symbols(std::string_view file, LedScore& score, Diagnostics& errors) {
  for (auto& s : score.symbols) {
    if (s.menu == LedMenu::stav) continue;
    std::size_t best = 0;
    for (std::size_t k = 1; k < score.staves.size(); ++k) {
      if (std::abs(s.middle() - score.staves[k].centre) < std::abs(s.middle() - score.staves[best].centre))
        best = k;
    }
    s.staff = static_cast<int>(best);
    s.column = column_of(s.middle(), score.staves[best].centre);
    if (needs_column(s.menu) && (s.column <= -8 || s.column >= 8)) {
      Diagnostic d;
      d.file = std::string(file);
      d.position = SourcePosition{s.line, 1};
      d.message = "the symbol stands in no column of any staff (column " +
                  std::to_string(s.column) + " of the nearest staff, centred at x " +
                  std::to_string(score.staves[best].centre) + ")";
      d.expected = "a column from -7 to 7 (12 pixels each from a staff's centre line)";
      d.found = "x " + std::to_string(s.x) + ", width " + std::to_string(s.width);
      errors.add(std::move(d));
    }
  }
}

/// LINTEL's lfindystart: the lowest double bar, else the lowest bar line, else the lowest
/// support sign; the time origin 2 pixels below a bar (3 below a support sign). False when
/// there is none.
bool find_start(LedScore& score) {
  const LedSymbol* double_bar = nullptr;
  const LedSymbol* bar = nullptr;
  const LedSymbol* support = nullptr;
  for (const auto& s : score.symbols) {
    if (s.menu == LedMenu::bars && s.level == LedLevel::low && (!double_bar || s.y < double_bar->y))
      double_bar = &s;
    if (s.menu == LedMenu::bars && (!bar || s.y < bar->y)) bar = &s;
    if (s.menu == LedMenu::dirn && (s.column == 1 || s.column == -1) && (!support || s.y < support->y))
      support = &s;
  }
  if (double_bar || bar) {
    score.double_bar_y = (double_bar ? double_bar : bar)->y;
    score.start_y = score.double_bar_y - 2;
  } else if (support) {
    score.double_bar_y = support->y;
    score.start_y = support->y - 3;
  } else {
    return false;
  }
  return true;
}

}  // namespace

Result<LedScore> parse_led(std::string_view text, std::string_view file) {
  LedScore score;
  Diagnostics errors;
  read_lines(text, file, score, errors);
  if (!errors.empty()) return failure(std::move(errors));
  if (!group_staves(score)) {
    std::size_t lines = 0;
    for (const auto& s : score.symbols) lines += s.menu == LedMenu::stav ? 1 : 0;
    return failure(whole_file_error(
        file, "the score has no staff: a staff is three 'Stav' lines, and the score has " +
                  std::to_string(lines)));
  }
  place_symbols(file, score, errors);
  if (!errors.empty()) return failure(std::move(errors));
  if (!find_start(score)) {
    return failure(whole_file_error(
        file, "the score has no bar line and no support sign, so no start of the movement"));
  }
  return score;
}

}  // namespace labansim::frontends
