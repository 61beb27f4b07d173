#pragma once
// Semantic checks of a Program (docs/language.md "Validation" lists every message): names,
// proximal joints under the figure's root (§2.1, §3), positive durations, fractions in
// [0, 1], equal substream totals in a concurrency (§2.3), progression overlaps (§6), contact
// persons, duplicate streams.
#include <cstddef>
#include <string_view>

#include "messages/program.hpp"
#include "notation/source_map.hpp"
#include "support/diagnostic.hpp"

namespace labansim::notation {

/// The longest figure name a program may have (docs/language.md "Validation"): every frame
/// line and every message of the trace names the figure. Front ends that make names from
/// their input check it where the name is read.
inline constexpr std::size_t kMaxFigureName = 256;

struct ValidateOptions {
  /// The file name for diagnostics.
  std::string_view file;
  /// When the program came from text: where its parts are, and the text itself, so that each
  /// diagnostic gets a line and column. Without them a diagnostic carries only its path.
  const SourceMap* source_map = nullptr;
  std::string_view text;
  std::size_t max_errors = 50;
};

/// Every semantic error of `program` (empty when it is valid).
Diagnostics validate(const messages::Program& program, const ValidateOptions& options = {});

}  // namespace labansim::notation
