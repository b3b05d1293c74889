#include "wheelset/io/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace wheelset::io {

namespace {

// The shortest round trip of a short decimal a = n / 1e9 < 1e6 (n >= 1 whole; the
// times of an output grid, the constant loads), without to_chars, whose general search is
// the writer's largest cost: n = a * 1e9 rounded is the candidate, and a is that decimal
// exactly when n / 1e9 (both exact in a double, the division correctly rounded) gives a
// back. A decimal of at most 15 significant digits is then the shortest text: two such
// decimals never round to the same double (their spacing, 1e-14 of the decade, is more than
// a double's, 2.2e-15), so no shorter one reads back as a. Writes the fixed form to_chars
// chooses when it is not longer than the exponent form (a tie goes to fixed) and returns the
// end; nullptr when to_chars would choose the exponent form. Out of line, so that the test
// of write_number, which most numbers fail, stays a few instructions.
[[gnu::noinline]] char* write_short_decimal(char* out, long long n) noexcept {
  long long m = n;  // n without its trailing zeros: the significant digits
  int zeros = 0;
  while (m % 10 == 0) {  // n >= 1 (a > 0 and n / 1e9 = a)
    m /= 10;
    ++zeros;
  }
  char digits[16] = {};
  const int s = static_cast<int>(std::to_chars(digits, digits + sizeof digits, m).ptr - digits);
  const int e = s + zeros - 10;  // decimal exponent of the leading digit: a in [10^e, 10^(e+1))
  const int fixed_chars = e >= 0 ? e + 1 + (s > e + 1 ? s - e : 0) : 1 - e + s;
  const int exponent_chars = s + (s > 1 ? 1 : 0) + 4;  // d[.ddd]e-0d: |e| <= 9
  if (fixed_chars > exponent_chars) return nullptr;
  if (e >= 0) {
    const int whole = e + 1;
    for (int i = 0; i < whole; ++i) *out++ = i < s ? digits[i] : '0';
    if (s > whole) {
      *out++ = '.';
      for (int i = whole; i < s; ++i) *out++ = digits[i];
    }
    return out;
  }
  *out++ = '0';
  *out++ = '.';
  for (int i = 1; i < -e; ++i) *out++ = '0';
  for (int i = 0; i < s; ++i) *out++ = digits[i];
  return out;
}

}  // namespace

char* write_number(char* first, char* last, double v) noexcept {
  if (std::isnan(v)) {  // to_chars would write "-nan" for a NaN with the sign bit set
    for (char c : {'n', 'a', 'n'}) *first++ = c;
    return first;
  }
  // Exact zeros are common (the flange force outside contact, every output of a run at
  // rest) and to_chars is not cheap for them either; "0" and "-0" are its text.
  if (v == 0.0) {
    if (std::signbit(v)) *first++ = '-';
    *first++ = '0';
    return first;
  }
  char* out = first;
  if (std::signbit(v)) *out++ = '-';
  const double a = std::fabs(v);
  const double scaled = a * 1e9;
  if (scaled < 1e15) {  // a short decimal when n / 1e9 gives a back (write_short_decimal)
    const auto n = static_cast<long long>(scaled + 0.5);
    if (static_cast<double>(n) / 1e9 == a)
      if (char* end = write_short_decimal(out, n)) return end;
  }
  return std::to_chars(first, last, v).ptr;
}

void append_number(std::string& out, double v) {
  char buf[number_chars];
  out.append(buf, write_number(buf, buf + sizeof buf, v));
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

std::optional<double> parse_number(std::string_view text) {
  if (text.empty()) return std::nullopt;
  // from_chars takes no leading '+', which other tools (and users) do write
  if (text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  // out of range (1e999, 1e-999) is still a number: strtod's inf and 0 are what it means
  if (ec == std::errc::result_out_of_range && end == text.data() + text.size())
    return std::strtod(std::string(text).c_str(), nullptr);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace wheelset::io
