#include "messages/rational.hpp"

#include <limits>

namespace labansim::messages {
namespace {

using i128 = __int128;

i128 abs128(i128 v) { return v < 0 ? -v : v; }

i128 gcd128(i128 a, i128 b) {
  a = abs128(a);
  b = abs128(b);
  while (b != 0) {
    const i128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

constexpr i128 kMax = std::numeric_limits<std::int64_t>::max();

}  // namespace

bool within_literal_bound(const Rational& r) {
  const auto n = r.numerator();
  return n <= kLiteralBound && n >= -kLiteralBound && r.denominator() <= kLiteralBound;
}

std::optional<Rational> make_rational(i128 numerator, i128 denominator) {
  if (denominator == 0) return std::nullopt;
  // Each part of a product of two int64 fits in i128; sums of two such products may not, so
  // callers keep their operands to int64 parts (see checked_add).
  if (denominator < 0) {
    numerator = -numerator;
    denominator = -denominator;
  }
  const i128 g = gcd128(numerator, denominator);
  if (g > 1) {
    numerator /= g;
    denominator /= g;
  }
  // Excluding INT64_MIN keeps negation and boost's own arithmetic safe.
  if (abs128(numerator) > kMax || denominator > kMax) return std::nullopt;
  return Rational(static_cast<std::int64_t>(numerator), static_cast<std::int64_t>(denominator));
}

std::optional<Rational> checked_add(const Rational& a, const Rational& b) {
  // |n_a * d_b| < 2^126, so the sum of two such products fits in i128.
  const i128 n = static_cast<i128>(a.numerator()) * b.denominator() +
                 static_cast<i128>(b.numerator()) * a.denominator();
  const i128 d = static_cast<i128>(a.denominator()) * b.denominator();
  return make_rational(n, d);
}

std::optional<Rational> checked_sub(const Rational& a, const Rational& b) {
  const i128 n = static_cast<i128>(a.numerator()) * b.denominator() -
                 static_cast<i128>(b.numerator()) * a.denominator();
  const i128 d = static_cast<i128>(a.denominator()) * b.denominator();
  return make_rational(n, d);
}

std::optional<Rational> checked_mul(const Rational& a, const Rational& b) {
  const i128 n = static_cast<i128>(a.numerator()) * b.numerator();
  const i128 d = static_cast<i128>(a.denominator()) * b.denominator();
  return make_rational(n, d);
}

int compare(const Rational& a, const Rational& b) {
  const i128 l = static_cast<i128>(a.numerator()) * b.denominator();
  const i128 r = static_cast<i128>(b.numerator()) * a.denominator();
  return l < r ? -1 : (l > r ? 1 : 0);
}

std::string to_string(const Rational& r) {
  std::string s = std::to_string(r.numerator());
  if (r.denominator() != 1) {
    s += '/';
    s += std::to_string(r.denominator());
  }
  return s;
}

}  // namespace labansim::messages
