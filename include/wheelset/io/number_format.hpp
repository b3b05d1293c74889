#pragma once
// The one number format of the result files: the shortest decimal text that reads back to
// the same double (std::to_chars), and nan, inf, -inf for non-finite values, so that a
// value that went wrong stays visible instead of turning into a plausible 0.

#include <optional>
#include <string>
#include <string_view>

namespace wheelset::io {

// The most characters a number takes: shortest round trip of any double ("-2.2250738585072014e-308").
inline constexpr int number_chars = 32;
// Writes v into [first, last) (at least number_chars long) and returns the end; -0 keeps
// its sign, every NaN is written as "nan", infinities as "inf" and "-inf".
char* write_number(char* first, char* last, double v) noexcept;
// The same appended to out.
void append_number(std::string& out, double v);
std::string format_number(double v);

// Reads what append_number writes (any decimal or exponent form, nan, inf, -inf); nullopt
// if text is not one number as a whole.
std::optional<double> parse_number(std::string_view text);

}  // namespace wheelset::io
