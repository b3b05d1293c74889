#pragma once
// bifurcation.csv of `wheelset bifurcation` and the paper's Fig. 6: one row per speed of a
// sweep (docs/stability.md): direction (up/down), speed [m/s], max |y| [m], flange contact
// fraction [-], hunting (0/1), number of Poincare section points, max |Y/Q| [-],
// max |SumY| [N], wheel lift and derailment (0/1).

#include <string>
#include <vector>

#include "wheelset/analysis/bifurcation.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

// What a row holds (the attractor statistics of one swept speed).
struct SweepRow {
  bool down = false;               // from the sweep down (from a hunting state)
  double speed = 0.0;              // [m/s]
  // max |y|, flange-contact fraction, max |Y/Q|, max |SumY| and wheel lift (the rest unset)
  SafetyEnvelope envelope;
  bool hunting = false;
  long long section_points = 0;    // in poincare.csv at this speed and direction
  bool derailed = false;
};

// forced: the sweep's system has a GPE (its section is stroboscopic, docs/model.md §10).
void write_bifurcation_csv(const std::string& path, const std::vector<SweepPoint>& sweep, bool forced);
Table bifurcation_table(const std::vector<SweepPoint>& sweep, bool forced);  // the file's rows in memory (table.hpp)
std::vector<SweepRow> read_bifurcation_csv(const std::string& path);

}  // namespace wheelset::results
