#include "support/diagnostic.hpp"

#include <algorithm>

namespace labansim {

void Diagnostics::add(Diagnostic d) {
  if (items_.size() >= limit_) {
    ++dropped_;
    return;
  }
  items_.push_back(std::move(d));
}

void Diagnostics::append(const Diagnostics& other) {
  for (const auto& d : other.items()) add(d);
  dropped_ += other.dropped();
}

SourcePosition position_of_offset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  SourcePosition p{1, 1};
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

namespace {

std::string_view line_of(std::string_view text, int line) {
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) {
    const auto nl = text.find('\n', start);
    if (nl == std::string_view::npos) return {};
    start = nl + 1;
  }
  const auto end = text.find('\n', start);
  return text.substr(start, end == std::string_view::npos ? text.size() - start : end - start);
}

bool continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

/// The part of a source line a diagnostic shows: the whole line when it has at most `width`
/// bytes, else `width` bytes around the column, marked "..." where cut (never inside a UTF-8
/// character); `caret` is the column's byte offset in `text` (docs/cli.md "Input files").
struct Excerpt {
  std::string text;
  std::size_t caret = 0;
};

Excerpt excerpt_of(std::string_view line, int column, std::size_t width = 120) {
  const std::size_t at = column > 0 ? static_cast<std::size_t>(column - 1) : 0;
  if (line.size() <= width) return {std::string(line), at};
  std::size_t start = at > width / 2 ? at - width / 2 : 0;
  start = std::min(start, line.size() > width ? line.size() - width : 0);
  std::size_t end = std::min(line.size(), start + width);
  while (start > 0 && start < line.size() && continuation(line[start])) ++start;
  while (end < line.size() && end > start && continuation(line[end])) --end;
  Excerpt e;
  if (start > 0) e.text = "...";
  e.text += line.substr(start, end - start);
  e.caret = at >= start ? e.text.size() - (end - start) + (at - start) : 0;
  if (end < line.size()) e.text += "...";
  return e;
}

}  // namespace

std::string render(const Diagnostic& d, std::string_view source) {
  std::string out = d.file;
  if (d.position.line > 0) {
    out += ':' + std::to_string(d.position.line) + ':' + std::to_string(d.position.column);
  }
  out += ": error: " + d.message;
  if (!d.path.empty()) out += " at " + d.path;
  if (!d.expected.empty() || !d.found.empty()) {
    out += " (";
    if (!d.expected.empty()) out += "expected " + d.expected;
    if (!d.expected.empty() && !d.found.empty()) out += ", ";
    if (!d.found.empty()) out += "found " + d.found;
    out += ")";
  }
  out += '\n';
  if (!source.empty() && d.position.line > 0) {
    const Excerpt shown = excerpt_of(line_of(source, d.position.line), d.position.column);
    out += "  " + shown.text + '\n';
    std::string caret = "  ";
    for (std::size_t c = 0; c < shown.caret && c < shown.text.size(); ++c) {
      caret += shown.text[c] == '\t' ? '\t' : ' ';
    }
    out += caret + "^\n";
  }
  return out;
}

std::string Diagnostics::render(std::string_view source) const {
  std::string out;
  for (const auto& d : items_) out += labansim::render(d, source);
  if (dropped_ > 0) {
    out += "... and " + std::to_string(dropped_) + " more error(s) not shown\n";
  }
  return out;
}

}  // namespace labansim
