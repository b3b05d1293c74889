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

// When a wheel is due for reprofiling (docs/model.md §15, docs/wear.md "Wheel life"). The
// defaults are of the size railway maintenance uses (the sources are cited in docs/model.md §15).
struct WearLimits {
  bool enabled = true;         // [wear] limits = false runs on to the distance or the validity guard
  double oor = 0.5e-3;         // peak-to-peak out-of-roundness of either wheel [m]
  double harmonic = 0.2e-3;    // amplitude of any harmonic order 1..8 of either wheel [m]
  double radius_loss = 20e-3;  // mean radius lost since the start, either wheel [m] (40 mm of diameter)
};

struct WearSettings {
  double distance = 1000e3;        // requested running distance [m]
  double max_depth = 1e-6;         // largest radius loss of any segment per wear step [m]
  int n_rev = 5;                   // revolutions averaged per wear step [-]
  int settle_revolutions = 60;     // revolutions before averaging, first wear step [-]
  int resettle_revolutions = 10;   // the same for later steps (state carried over) [-]
  // later steps start on the periodic response by one Newton step of shooting instead of
  // resettle_revolutions (docs/model.md §23)
  bool newton_resettle = false;
  double output_interval = 0.0;    // distance between profile snapshots [m]; 0: distance/10
  long max_steps = 100000;         // wear-step budget; the validity guard ends a run that would need more [-]
  // wall time between two checkpoints of `wheelset wear` [s]; 0: after every wear step. A
  // checkpoint is also written at every reprofiling and at the end; it changes no result
  // (docs/wear.md §5 has the default's reason).
  double checkpoint_interval = 1.0;
  WearLimits limits;
  bool contact_filter = false;     // spread each passage's wear over the contact length 2a (docs/model.md §15)
  // Reprofiling cycles (docs/model.md §19): at limit_oor or limit_harmonic both wheels are
  // turned round instead of ending the run, which then ends at limit_radius_loss (the life).
  bool reprofile = false;
  double machining_allowance = 0.5e-3;  // cut below the smaller wheel's smallest radius [m]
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
