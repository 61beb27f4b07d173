#pragma once
// Exact time (§2.3: "All instructions express time in terms of a rational number of time
// units") with arithmetic that reports overflow instead of wrapping or crashing.
#include <cstdint>
#include <optional>

#include <boost/rational.hpp>

// boost 1.74's rational<int64_t>, faster with the same values (docs/performance.md, "Fifth
// round"). Explicit specialisations of its members, seen by every translation unit (this header
// is the only one that includes boost/rational.hpp), so every comparison and sum of Rationals
// uses them. tests/messages/rational_test.cpp checks them against their definitions.
namespace labansim::messages::detail {

/// gcd(|a|, |b|) by Stein's binary algorithm (shifts and subtractions; boost's gcd divides, and
/// a 64-bit division takes tens of cycles): the same number. gcd(0, 0) = 0. Each step takes the
/// trailing zeros of the difference v - u (those of |v - u|) while it finds the smaller of the
/// two, with no branch on which is larger (docs/performance.md "Seventh round").
constexpr std::int64_t binary_gcd(std::int64_t a, std::int64_t b) {
  std::uint64_t u = a < 0 ? 0 - static_cast<std::uint64_t>(a) : static_cast<std::uint64_t>(a);
  std::uint64_t v = b < 0 ? 0 - static_cast<std::uint64_t>(b) : static_cast<std::uint64_t>(b);
  if (u == 0) return static_cast<std::int64_t>(v);
  if (v == 0) return static_cast<std::int64_t>(u);
  const int zu = __builtin_ctzll(u);
  int zv = __builtin_ctzll(v);
  const int shift = zu < zv ? zu : zv;
  u >>= zu;
  for (;;) {
    v >>= zv;  // u and v odd
    const std::uint64_t d = v - u;
    if (d == 0) break;
    zv = __builtin_ctzll(d);
    const std::uint64_t smaller = v < u ? v : u;
    v = v < u ? u - v : d;
    u = smaller;
  }
  return static_cast<std::int64_t>(u << shift);
}

}  // namespace labansim::messages::detail

namespace boost {

/// a < b exactly by the products of int64 parts in 128 bits (denominators are positive),
/// instead of boost's continued-fraction expansion (a division per step).
template <>
constexpr bool rational<std::int64_t>::operator<(const rational<std::int64_t>& r) const {
  return static_cast<__int128>(num) * r.den < static_cast<__int128>(r.num) * den;
}

/// boost's own sum (Mladenov's algorithm: g = gcd(den, r.den), the numerator's gcd with g),
/// without the gcds that are 1 or known: either denominator 1, or the same denominator. The
/// operations that remain are boost's, in its order; the gcds by binary_gcd.
template <>
constexpr rational<std::int64_t>& rational<std::int64_t>::operator+=(
    const rational<std::int64_t>& r) {
  const std::int64_t r_num = r.num, r_den = r.den;
  if (r_den == 1) {
    num = num + r_num * den;  // g = 1
  } else if (den == 1) {
    num = num * r_den + r_num;  // g = 1
    den = r_den;
  } else if (den == r_den) {
    num = num + r_num;  // g = den: den / g = 1, r_den / g = 1
    const std::int64_t g = labansim::messages::detail::binary_gcd(num, r_den);
    num /= g;
    den = r_den / g;
  } else {
    std::int64_t g = labansim::messages::detail::binary_gcd(den, r_den);
    den /= g;
    num = num * (r_den / g) + r_num * den;
    g = labansim::messages::detail::binary_gcd(num, g);
    num /= g;
    den *= r_den / g;
  }
  return *this;
}

/// The same for a difference.
template <>
constexpr rational<std::int64_t>& rational<std::int64_t>::operator-=(
    const rational<std::int64_t>& r) {
  const std::int64_t r_num = r.num, r_den = r.den;
  if (r_den == 1) {
    num = num - r_num * den;
  } else if (den == 1) {
    num = num * r_den - r_num;
    den = r_den;
  } else if (den == r_den) {
    num = num - r_num;
    const std::int64_t g = labansim::messages::detail::binary_gcd(num, r_den);
    num /= g;
    den = r_den / g;
  } else {
    std::int64_t g = labansim::messages::detail::binary_gcd(den, r_den);
    den /= g;
    num = num * (r_den / g) - r_num * den;
    g = labansim::messages::detail::binary_gcd(num, g);
    num /= g;
    den *= r_den / g;
  }
  return *this;
}

}  // namespace boost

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

/// to_double(a / b) without building the quotient: when a.num * b.den and a.den * b.num are
/// exact in a double (at most 2^53), their IEEE quotient is the correctly rounded a / b, which
/// is what the reduced quotient's parts (exact too, being smaller) give. b must not be zero.
inline double quotient_to_double(const Rational& a, const Rational& b) {
  constexpr __int128 kExact = __int128{1} << 53;
  __int128 n = static_cast<__int128>(a.numerator()) * b.denominator();
  __int128 d = static_cast<__int128>(a.denominator()) * b.numerator();
  if (d < 0) {
    n = -n;
    d = -d;
  }
  if (d == 0 || d > kExact || n > kExact || n < -kExact) return to_double(a / b);
  return static_cast<double>(static_cast<std::int64_t>(n)) /
         static_cast<double>(static_cast<std::int64_t>(d));
}

/// Exact three-way comparison (-1, 0, 1) without overflow.
int compare(const Rational& a, const Rational& b);

}  // namespace labansim::messages
