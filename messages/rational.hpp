#pragma once
// Exact time (§2.3: "All instructions express time in terms of a rational number of time
// units") with arithmetic that reports overflow instead of wrapping or crashing.
#include <cstdint>
#include <optional>
#include <string>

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

}  // namespace boost

namespace labansim::messages::detail {

/// boost's sum or difference (Mladenov's algorithm) of n1/d1 and sign * n2/d2 in lowest terms,
/// into n1/d1: g = gcd(d1, d2), n = n1 (d2 / g) + sign n2 (d1 / g), then n and d by gcd(n, g).
/// The gcds that are 1 or known are not computed (either denominator 1, or both the same),
/// and no division by a gcd of 1 is made (a 64-bit division takes tens of cycles; in a
/// score's cycles the second gcd is almost always 1): the same numbers, boost's operations in
/// its order otherwise; the gcds by binary_gcd.
template <int kSign>
constexpr void add_to(std::int64_t& num, std::int64_t& den, std::int64_t r_num,
                      std::int64_t r_den) {
  if (r_den == 1) {
    num = num + kSign * r_num * den;  // g = 1
  } else if (den == 1) {
    num = num * r_den + kSign * r_num;  // g = 1
    den = r_den;
  } else if (den == r_den) {
    num = num + kSign * r_num;  // g = den: den / g = 1, r_den / g = 1
    const std::int64_t g = binary_gcd(num, r_den);
    if (g != 1) {
      num /= g;
      den = r_den / g;
    }
  } else {
    const std::int64_t g = binary_gcd(den, r_den);
    std::int64_t r_part = r_den;  // r_den / g
    if (g != 1) {
      den = den == g ? 1 : den / g;
      r_part = r_den / g;
    }
    num = num * r_part + kSign * r_num * den;
    const std::int64_t g2 = g == 1 ? 1 : binary_gcd(num, g);
    if (g2 != 1) {
      num /= g2;
      den *= r_den / g2;
    } else {
      den *= r_den;
    }
  }
}

}  // namespace labansim::messages::detail

namespace boost {

/// boost's own sum, with the same numbers (labansim::messages::detail::add_to).
template <>
constexpr rational<std::int64_t>& rational<std::int64_t>::operator+=(
    const rational<std::int64_t>& r) {
  labansim::messages::detail::add_to<1>(num, den, r.num, r.den);
  return *this;
}

/// The same for a difference.
template <>
constexpr rational<std::int64_t>& rational<std::int64_t>::operator-=(
    const rational<std::int64_t>& r) {
  labansim::messages::detail::add_to<-1>(num, den, r.num, r.den);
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

/// The exact rational as text: "n" when the denominator is 1, else "n/d" (reduced, the
/// denominator positive). The one rational printer of every output and message.
std::string to_string(const Rational& r);

}  // namespace labansim::messages
