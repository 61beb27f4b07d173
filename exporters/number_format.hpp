#pragma once
// Deterministic number text for every output format (docs/outputs.md, "Numbers"): fixed
// precision, correctly rounded (std::to_chars), trailing zeros dropped, never "-0", and
// exact rationals as "n/d" (messages::to_string).
#include <string>

#include "messages/rational.hpp"

namespace labansim::exporters {

/// Appends `value` rounded to `decimals` places ("0.5", "-1.25", "3"). A value that rounds to
/// zero is written "0". The value must be finite (a non-finite one is written "0" in release
/// builds and asserts in debug builds: outputs never hold NaN).
void append_number(std::string& out, double value, int decimals);
std::string number_text(double value, int decimals);

}  // namespace labansim::exporters
