#pragma once
// The creep-curve sweep as text, "xi_y=A:B:n" (`wheelset creep --sweep`, the Python
// binding's sweep=): the swept creepage, its first and last value (creepages [-], the spin
// creepage [1/m], each a bare number or with a dimensionless unit) and 2 <= n <= 100000.

#include <string>

#include "wheelset/analysis/creep_curve.hpp"

namespace wheelset::input {

// Throws std::invalid_argument("<option>: ...") naming what is wrong.
CreepSweep parse_creep_sweep(const std::string& text, const std::string& option);

}  // namespace wheelset::input
