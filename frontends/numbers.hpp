#pragma once
// Exact numbers for the front ends: decimals read as rationals, and angles turned into the
// rationals the score language writes (fractions of a turn, of 90 degrees).
#include <optional>
#include <string_view>

#include "messages/rational.hpp"

namespace labansim::frontends {

/// `[-]digits[.digits][(e|E)[+-]digits]` exactly, or nullopt when it is not such a number or
/// its reduced parts exceed messages::kLiteralBound.
std::optional<messages::Rational> parse_decimal(std::string_view text);

/// The rational nearest to `value` with denominator `denominator` (value * denominator rounded),
/// reduced. `value` must be finite and small enough for the bound.
messages::Rational nearest_rational(double value, std::int64_t denominator);

/// Angles are written to 1/1000 degree: a fraction of a turn has denominator 360000, a
/// fraction of a quarter turn (an angular modifier) 90000.
inline constexpr std::int64_t kTurnDenominator = 360'000;
inline constexpr std::int64_t kQuarterDenominator = 90'000;

}  // namespace labansim::frontends
