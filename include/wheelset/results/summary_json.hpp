#pragma once
// summary.json of a run: the results, the run statistics and the full resolved input
// (every parameter in SI units), so that a run can be reproduced from its summary.

#include <string>

#include "wheelset/analysis/simulation.hpp"
#include "wheelset/config/scenario.hpp"

namespace wheelset::io {

std::string summary_json(const Scenario& s, const RunSummary& r);

}  // namespace wheelset::io
