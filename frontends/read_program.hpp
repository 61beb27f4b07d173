#pragma once
// The one entry point of the front ends: any supported file -> messages::Program, the format
// picked by the file's extension or, failing that, by its content (docs/frontends.md).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "messages/program.hpp"
#include "support/result.hpp"

namespace labansim::frontends {

/// The notations labansim reads.
enum class Format : std::uint8_t {
  score,    // labansim's score language (notation/, docs/language.md)
  gesture,  // Microsoft LabanotationSuite gesture JSON
  led,      // LED `.lbn` Labanotation scores (LINTEL's input)
};
std::string_view format_name(Format f);

/// `.score`, `.json` and `.lbn` name their format; any other name is decided by the text: a
/// first non-blank character `{` is a gesture, a first symbol line of an LED menu (`Stav`,
/// `Bars`, `Dirn`, ...) an LED score, anything else the score language.
Format format_of(std::string_view path, std::string_view text);

/// The largest file any reader accepts (a larger one is refused with its position).
inline constexpr std::size_t kMaxFileBytes = std::size_t{8} << 20;

struct ReadOptions {
  /// LED: beats per minute; nullopt: LINTEL's lintel.ini, 124.
  std::optional<messages::Rational> bpm;
  /// Larger texts are refused.
  std::size_t max_bytes = kMaxFileBytes;
};

/// A program read from a file, and what the front end did not compile (or changed), and why.
struct Reading {
  Format format = Format::score;
  messages::Program program;
  Diagnostics warnings{100'000};
};

/// Reads `text` (the contents of `path`, which names it in diagnostics). On success the
/// program passes notation::validate; on failure every error found, each with its position.
Result<Reading> read_program(std::string_view path, std::string_view text,
                             const ReadOptions& options = {});

/// Warnings rendered as diagnostics are (file:line:col, message, caret), marked `warning:`.
std::string render_warnings(const Diagnostics& warnings, std::string_view source);

}  // namespace labansim::frontends
