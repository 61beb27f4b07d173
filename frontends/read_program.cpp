#include "frontends/read_program.hpp"

#include <array>
#include <cctype>

#include "frontends/gesture_compile.hpp"
#include "frontends/gesture_reader.hpp"
#include "frontends/led_reader.hpp"
#include "notation/score.hpp"
#include "notation/validator.hpp"

namespace labansim::frontends {
namespace {

constexpr std::array<std::string_view, 12> kLedMenus = {
    "Stav", "Bars", "Keys", "Dirn", "Rotn", "Area", "Misc", "Pins", "Face", "Limb", "Volm", "Ways"};

bool ends_with(std::string_view path, std::string_view ext) {
  if (path.size() < ext.size()) return false;
  for (std::size_t i = 0; i < ext.size(); ++i) {
    const char c = path[path.size() - ext.size() + i];
    if (std::tolower(static_cast<unsigned char>(c)) != ext[i]) return false;
  }
  return true;
}

Diagnostics one_error(std::string_view file, SourcePosition at, std::string message) {
  Diagnostics d;
  Diagnostic e;
  e.file = std::string(file);
  e.position = at;
  e.message = std::move(message);
  d.add(std::move(e));
  return d;
}

}  // namespace

std::string_view format_name(Format f) {
  switch (f) {
    case Format::score: return "score";
    case Format::gesture: return "gesture";
    case Format::led: return "led";
  }
  return "score";
}

Format format_of(std::string_view path, std::string_view text) {
  if (ends_with(path, ".score")) return Format::score;
  if (ends_with(path, ".json")) return Format::gesture;
  if (ends_with(path, ".lbn")) return Format::led;
  std::size_t i = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  for (;;) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i < text.size() && text[i] == '#') {  // a comment line (the score's or LED's)
      const auto nl = text.find('\n', i);
      if (nl == std::string_view::npos) return Format::score;
      i = nl + 1;
      continue;
    }
    break;
  }
  if (i < text.size() && text[i] == '{') return Format::gesture;
  const std::string_view word = text.substr(i, 5);
  for (auto m : kLedMenus) {
    if (word.size() == 5 && word.substr(0, 4) == m && (word[4] == ' ' || word[4] == '\t'))
      return Format::led;
  }
  return Format::score;
}

Result<Reading> read_program(std::string_view path, std::string_view text,
                             const ReadOptions& options) {
  if (text.size() > options.max_bytes) {
    return failure(one_error(path, position_of_offset(text, options.max_bytes),
                             "the file is " + std::to_string(text.size()) +
                                 " bytes long, more than the " +
                                 std::to_string(options.max_bytes) +
                                 " bytes a notation file may have; reading stops here"));
  }
  Reading r;
  r.format = format_of(path, text);
  if (r.format == Format::score) {
    auto p = notation::read_score(text, path);
    if (!p) return failure(std::move(p).error());
    r.program = std::move(p).value();
    messages::compact(r.program);
    return r;
  }
  if (r.format == Format::gesture) {
    auto g = read_gesture(text, path, r.warnings);
    if (!g) return failure(std::move(g).error());
    const auto plans = plan_gesture(g.value(), GestureBody::standard());
    r.program = compile_gesture(g.value(), plans, path, text, r.warnings);
  } else {
    auto p = read_led(text, path, options, r.warnings);
    if (!p) return failure(std::move(p).error());
    r.program = std::move(p).value();
  }
  // What a front end makes must be a valid program; anything else is the front end's error.
  notation::ValidateOptions vo;
  vo.file = path;
  auto problems = notation::validate(r.program, vo);
  if (!problems.empty()) {
    Diagnostics out;
    for (auto d : problems.items()) {
      d.message = "the compiled program is not valid (an error of the " +
                  std::string(format_name(r.format)) + " front end): " + d.message;
      out.add(std::move(d));
    }
    return failure(std::move(out));
  }
  messages::compact(r.program);
  return r;
}

std::string render_warnings(const Diagnostics& warnings, std::string_view source) {
  std::string out;
  for (const auto& d : warnings.items()) {
    std::string line = render(d, source);
    const auto at = line.find(": error: ");
    if (at != std::string::npos) line.replace(at, 9, ": warning: ");
    out += line;
  }
  if (warnings.dropped() > 0) {
    out += "... and " + std::to_string(warnings.dropped()) + " more warning(s) not shown\n";
  }
  return out;
}

}  // namespace labansim::frontends
