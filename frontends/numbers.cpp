#include "frontends/numbers.hpp"

#include <cmath>

namespace labansim::frontends {

std::optional<messages::Rational> parse_decimal(std::string_view text) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
    negative = text[i] == '-';
    ++i;
  }
  __int128 numerator = 0;
  __int128 denominator = 1;
  std::size_t digits = 0;
  constexpr __int128 kLimit = __int128{1} << 100;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
    numerator = numerator * 10 + (text[i] - '0');
    if (numerator > kLimit) return std::nullopt;
  }
  if (i < text.size() && text[i] == '.') {
    ++i;
    std::size_t fraction = 0;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++fraction) {
      numerator = numerator * 10 + (text[i] - '0');
      denominator *= 10;
      if (numerator > kLimit || denominator > kLimit) return std::nullopt;
    }
    if (fraction == 0) return std::nullopt;
    digits += fraction;
  }
  if (digits == 0) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool down = false;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
      down = text[i] == '-';
      ++i;
    }
    int exponent = 0;
    std::size_t exponent_digits = 0;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++exponent_digits) {
      exponent = exponent * 10 + (text[i] - '0');
      if (exponent > 18) return std::nullopt;
    }
    if (exponent_digits == 0) return std::nullopt;
    for (int k = 0; k < exponent; ++k) {
      (down ? denominator : numerator) *= 10;
      if (numerator > kLimit || denominator > kLimit) return std::nullopt;
    }
  }
  if (i != text.size()) return std::nullopt;
  auto r = messages::make_rational(negative ? -numerator : numerator, denominator);
  if (!r || !messages::within_literal_bound(*r)) return std::nullopt;
  return r;
}

messages::Rational nearest_rational(double value, std::int64_t denominator) {
  const auto n = static_cast<std::int64_t>(std::llround(value * static_cast<double>(denominator)));
  return messages::Rational(n, denominator);
}

}  // namespace labansim::frontends
