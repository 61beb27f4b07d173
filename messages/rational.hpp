#pragma once
// Exact time (§2.3: "All instructions express time in terms of a rational number of time
// units") with arithmetic that reports overflow instead of wrapping or crashing.
#include <cstdint>
#include <optional>

#include <boost/rational.hpp>

namespace labansim::messages {

/// A rational number of time units, or a fraction (of a distance, of a full turn). Always
/// normalised by boost (gcd 1, positive denominator).
using Rational = boost::rational<std::int64_t>;

/// Our choice (the paper is silent): a number written in a score may have a numerator and a
/// denominator of at most this magnitude once reduced (10^9). Sums of such numbers are
/// computed exactly and checked against the int64 range.
inline constexpr std::int64_t kLiteralBound = 1'000'000'000;

/// True when both |numerator| and denominator are at most kLiteralBound.
bool within_literal_bound(const Rational& r);

/// n/d reduced, or nullopt when d == 0 or the reduced parts do not fit in int64.
std::optional<Rational> make_rational(__int128 numerator, __int128 denominator);

/// a + b, a - b, a * b exactly; nullopt when the exact result does not fit in int64.
std::optional<Rational> checked_add(const Rational& a, const Rational& b);
std::optional<Rational> checked_sub(const Rational& a, const Rational& b);
std::optional<Rational> checked_mul(const Rational& a, const Rational& b);

/// The nearest double (for geometry: fractions of a duration, seconds).
inline double to_double(const Rational& r) { return boost::rational_cast<double>(r); }

/// Exact three-way comparison (-1, 0, 1) without overflow.
int compare(const Rational& a, const Rational& b);

}  // namespace labansim::messages
