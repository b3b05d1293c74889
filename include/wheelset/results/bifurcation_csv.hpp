#pragma once
// bifurcation.csv of `wheelset bifurcation` and the paper's Fig. 6: one row per speed of a
// sweep (docs/stability.md): direction (up/down), speed [m/s], max |y| [m], flange contact
// fraction [-], hunting (0/1), number of Poincare section points, max |Y/Q| [-],
// max |SumY| [N], wheel lift and derailment (0/1).

#include <string>
#include <vector>

#include "wheelset/analysis/bifurcation.hpp"

namespace wheelset::io {

// What a row holds (the attractor statistics of one swept speed).
struct SweepRow {
  bool down = false;               // from the sweep down (from a hunting state)
  double speed = 0.0;              // [m/s]
  double max_abs_y = 0.0;          // [m]
  double flange_fraction = 0.0;    // [-]
  bool hunting = false;
  long long section_points = 0;    // in poincare.csv at this speed and direction
  double max_YQ = 0.0;             // [-]
  double max_SumY = 0.0;           // [N]
  bool lift = false, derailed = false;
};

// forced: the sweep's system has a GPE (its section is stroboscopic, docs/model.md §10).
void write_bifurcation_csv(const std::string& path, const std::vector<SweepPoint>& sweep, bool forced);
std::vector<SweepRow> read_bifurcation_csv(const std::string& path);

}  // namespace wheelset::io
