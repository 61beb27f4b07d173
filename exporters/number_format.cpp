#include "exporters/number_format.hpp"

#include <cassert>
#include <charconv>
#include <cmath>
#include <system_error>

namespace labansim::exporters {

void append_number(std::string& out, double value, int decimals) {
  assert(std::isfinite(value));
  if (!std::isfinite(value)) value = 0;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  assert(r.ec == std::errc());
  char* end = r.ptr;
  // Drop trailing zeros of the fraction, then a bare point.
  bool has_point = false;
  for (char* p = buf; p != end; ++p) has_point = has_point || *p == '.';
  if (has_point) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  const char* begin = buf;
  // "-0" (a small negative rounded to zero) is written "0".
  if (end - begin == 2 && begin[0] == '-' && begin[1] == '0') ++begin;
  out.append(begin, static_cast<std::size_t>(end - begin));
}

std::string number_text(double value, int decimals) {
  std::string s;
  append_number(s, value, decimals);
  return s;
}

}  // namespace labansim::exporters
