#include "messages/rational.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numeric>
#include <random>

namespace labansim::messages {
namespace {

TEST(Rational, CheckedArithmeticIsExact) {
  EXPECT_EQ(*checked_add(Rational(1, 2), Rational(1, 3)), Rational(5, 6));
  EXPECT_EQ(*checked_sub(Rational(1, 2), Rational(1, 3)), Rational(1, 6));
  EXPECT_EQ(*checked_mul(Rational(2, 3), Rational(3, 4)), Rational(1, 2));
}

TEST(Rational, OverflowIsReportedNotWrapped) {
  const auto big = Rational(std::numeric_limits<std::int64_t>::max());
  EXPECT_FALSE(checked_add(big, Rational(1)));
  EXPECT_FALSE(checked_mul(big, Rational(2)));
  const auto tiny = Rational(1, 999999937);
  const auto tiny2 = Rational(1, 999999929);
  const auto sum = checked_add(tiny, tiny2);
  ASSERT_TRUE(sum);
  EXPECT_FALSE(checked_add(*sum, Rational(1, 999999893)));
}

TEST(Rational, ComparisonIsExactAtTheEdges) {
  const auto a = Rational(std::numeric_limits<std::int64_t>::max() - 1,
                          std::numeric_limits<std::int64_t>::max());
  const auto b = Rational(std::numeric_limits<std::int64_t>::max() - 2,
                          std::numeric_limits<std::int64_t>::max() - 1);
  EXPECT_EQ(compare(a, b), 1);
  EXPECT_EQ(compare(b, a), -1);
  EXPECT_EQ(compare(a, a), 0);
}

TEST(Rational, LiteralBound) {
  EXPECT_TRUE(within_literal_bound(Rational(kLiteralBound, kLiteralBound - 1)));
  EXPECT_FALSE(within_literal_bound(Rational(kLiteralBound + 1)));
  EXPECT_FALSE(make_rational(1, 0));
}

// Random rationals of every size that time takes: cycle counts over frame rates, durations,
// and parts up to 2^40 (so that sums and products of two need 128 bits).
Rational random_rational(std::mt19937_64& rng) {
  const int bits = std::uniform_int_distribution<int>(1, 40)(rng);
  const std::int64_t top = std::int64_t{1} << bits;
  std::uniform_int_distribution<std::int64_t> n(-top, top), d(1, top);
  switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
    case 0:
      return Rational(n(rng));  // an integer
    case 1:
      return Rational(n(rng) % 1000, 250);  // a multiple of a frame interval
    default:
      return Rational(n(rng), d(rng));
  }
}

// The specialised operators (messages/rational.hpp) against their definitions: the sign of the
// exact difference, and the sum or difference reduced by make_rational (128-bit parts, its own
// gcd); quotient_to_double against the reduced quotient's double.
TEST(Rational, BinaryGcdIsTheGcd) {
  // The sums' gcd (detail::binary_gcd) against std::gcd: signs, zeros, powers of two, the
  // time denominators of a score (multiples of 1/250) and random 62-bit parts.
  using detail::binary_gcd;
  EXPECT_EQ(binary_gcd(0, 0), 0);
  EXPECT_EQ(binary_gcd(0, -250), 250);
  EXPECT_EQ(binary_gcd(-12, 0), 12);
  EXPECT_EQ(binary_gcd(-12, -18), 6);
  EXPECT_EQ(binary_gcd(1024, 96), 32);
  EXPECT_EQ(binary_gcd(997, 250), 1);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int64_t> small(-5000, 5000),
      big(-(std::int64_t{1} << 62), std::int64_t{1} << 62);
  for (int i = 0; i < 100000; ++i) {
    const std::int64_t a = i % 2 == 0 ? small(rng) : big(rng);
    const std::int64_t b = i % 3 == 0 ? 250 * small(rng) : (i % 3 == 1 ? small(rng) : big(rng));
    ASSERT_EQ(binary_gcd(a, b), std::gcd(a, b)) << a << " " << b;
  }
}

TEST(Rational, SumsOnTheTimeGridAreExact) {
  // The cycles' sums (detail::add_to skips the divisions by a gcd of 1): every multiple of
  // 1/250 in [-8, 8], reduced, plus and minus the steps and delays a score uses, against the
  // exact 128-bit sum reduced by make_rational.
  const Rational steps[] = {Rational(1, 250), Rational(3, 250), Rational(1, 50), Rational(1, 2),
                            Rational(7, 5),   Rational(2),      Rational(1, 3),  Rational(5, 12)};
  int checked = 0;
  for (int k = -2000; k <= 2000; ++k) {
    const Rational a(k, 250);
    for (const Rational& b : steps) {
      const __int128 n1 = a.numerator(), d1 = a.denominator();
      const __int128 n2 = b.numerator(), d2 = b.denominator();
      Rational sum = a, difference = a;
      sum += b;
      difference -= b;
      ASSERT_EQ(sum, *make_rational(n1 * d2 + n2 * d1, d1 * d2)) << k << " + " << b;
      ASSERT_EQ(difference, *make_rational(n1 * d2 - n2 * d1, d1 * d2)) << k << " - " << b;
      // Reduced: the parts are the reference's, not only an equal value.
      ASSERT_EQ(std::gcd(sum.numerator(), sum.denominator()),
                sum.numerator() == 0 ? sum.denominator() : 1);
      checked += 2;
    }
  }
  EXPECT_EQ(checked, 4001 * 8 * 2);
}

TEST(Rational, SpecialisedOperatorsAreTheirDefinitions) {
  std::mt19937_64 rng(7);
  int sums = 0;
  for (int step = 0; step < 200000; ++step) {
    const Rational a = random_rational(rng);
    const Rational b =
        step % 5 == 0 ? Rational(a.numerator() + 1, a.denominator()) : random_rational(rng);
    using i128 = __int128;
    const i128 l = static_cast<i128>(a.numerator()) * b.denominator();
    const i128 r = static_cast<i128>(b.numerator()) * a.denominator();
    ASSERT_EQ(a < b, l < r) << step;
    ASSERT_EQ(a > b, l > r) << step;
    ASSERT_EQ(a <= b, l <= r) << step;
    ASSERT_EQ(std::min(a, b) == a, l <= r) << step;
    const i128 den = static_cast<i128>(a.denominator()) * b.denominator();
    if (const auto sum = make_rational(l + r, den);
        sum && within_literal_bound(a) && within_literal_bound(b)) {
      Rational s = a;
      s += b;
      ASSERT_EQ(s, *sum) << step;
      ASSERT_EQ(a + b, *sum) << step;
      ++sums;
    }
    if (const auto diff = make_rational(l - r, den);
        diff && within_literal_bound(a) && within_literal_bound(b)) {
      ASSERT_EQ(a - b, *diff) << step;
    }
    if (b.numerator() != 0) {
      const auto q = make_rational(static_cast<i128>(a.numerator()) * b.denominator(),
                                   static_cast<i128>(a.denominator()) * b.numerator());
      if (q) {
        const double expected =
            static_cast<double>(q->numerator()) / static_cast<double>(q->denominator());
        ASSERT_EQ(quotient_to_double(a, b), expected) << step;
      }
    }
  }
  EXPECT_GT(sums, 50000);  // many sums were compared
  // The fast paths: integer operands, one integer, equal denominators.
  EXPECT_EQ(Rational(3) + Rational(4), Rational(7));
  EXPECT_EQ(Rational(3) - Rational(1, 4), Rational(11, 4));
  EXPECT_EQ(Rational(1, 4) + Rational(3), Rational(13, 4));
  EXPECT_EQ(Rational(1, 6) + Rational(1, 6), Rational(1, 3));
  EXPECT_EQ(Rational(1, 6) - Rational(1, 6), Rational(0));
  EXPECT_EQ(Rational(5, 6) + Rational(1, 6), Rational(1));
  EXPECT_EQ(Rational(-1, 250) + Rational(1, 250), Rational(0));
  EXPECT_EQ(Rational(0) - Rational(1, 250), Rational(-1, 250));
  EXPECT_EQ(quotient_to_double(Rational(1, 250), Rational(3)), 1.0 / 750.0);
  EXPECT_EQ(quotient_to_double(Rational(-1, 3), Rational(-2, 3)), 0.5);
}

}  // namespace
}  // namespace labansim::messages
