#pragma once
// Settings of the wear-dynamics loop (docs/wear.md) and the initial out-of-roundness of
// the wheels. The wear material constants k_w, rho, c and n_seg are model parameters.

#include <string>
#include <vector>

#include "wheelset/analysis/run_spec.hpp"

namespace wheelset {

// One harmonic of an initial radius deviation: amplitude * cos(order * sigma - phase).
struct ProfileHarmonic {
  int order = 1;           // harmonic order n >= 1 [-]
  double amplitude = 0.0;  // [m]
  double phase = 0.0;      // [rad]; the first maximum sits at sigma = phase / order
};

// A measured radius deviation around a wheel: points in any angular spacing.
struct MeasuredProfile {
  std::vector<double> angle;      // [rad] in [0, 2*pi), strictly increasing
  std::vector<double> deviation;  // radius deviation [m]
  bool empty() const noexcept { return angle.empty(); }
};

struct WearSettings {
  double distance = 1000e3;        // requested running distance [m]
  double max_depth = 1e-6;         // largest radius loss of any segment per wear step [m]
  int n_rev = 5;                   // revolutions averaged per wear step [-]
  int settle_revolutions = 60;     // revolutions before averaging, first wear step [-]
  int resettle_revolutions = 10;   // the same for later steps (state carried over) [-]
  double output_interval = 0.0;    // distance between profile snapshots [m]; 0: distance/10
  double gpe_angle = 0.0;          // wheel-fixed angle of the left GPE (right: + beta) [rad]
  double radius_offset[2] = {0.0, 0.0};  // uniform initial radius change from r0, L/R [m]
  std::vector<ProfileHarmonic> harmonics[2];  // initial out-of-roundness, L/R
  std::string measured_profile[2];  // the CSV files the measured profiles came from, L/R ("" none)
  MeasuredProfile measured[2];      // their contents, L/R (read by the input layer)
};

// Everything a wear run needs: the dynamics of one run and the loop's settings.
struct WearSpec : RunSpec {
  WearSettings wear;
};

}  // namespace wheelset
