#pragma once
// Quantities and ranges as the front ends take them (the CLI's options, the Python module's
// strings): a quantity by the scenario file's rule (units/units.hpp: a bare number is SI, a
// unit must fit the kind, an angle needs its unit), "A:B:n" and "A:B:step" ranges. Bad input
// throws std::invalid_argument with a message that starts with the option's name.

#include <string>
#include <vector>

namespace wheelset::input {

// A finite quantity of `kind`: "<option>: '<text>': <why>" if it is not one.
double parse_option_quantity(const std::string& text, const char* kind, const std::string& option);

// "A:B:n": n equally spaced values from A to B (n = 1: A alone), 1 <= n <= 100000, B > A.
std::vector<double> parse_count_range(const std::string& text, const char* kind, const std::string& option);

// "A:B:step": A, A + step, ... up to B (included within 1e-9 of a step), at most 100000 values.
std::vector<double> parse_step_range(const std::string& text, const char* kind, const std::string& option);

// Every value > 0 (speeds), else "<option>: every value must be > 0".
void require_positive(const std::vector<double>& v, const std::string& option);

}  // namespace wheelset::input
