#pragma once
// The creep force of one wheel for the chosen contact model (docs/model.md §14): one
// dispatcher over the creep laws of docs/model.md §4 and §13, the Hertz patch that follows
// the normal load, and the spin creepage. The paper's contact (Vermeulen-Johnson, fixed
// patch) does not come through here: the equations of motion keep its closed form
// (creep_force.hpp), so its cost and its results stay those of docs/model.md §4.

#include <cmath>

#include "wheelset/model/contact/contact_settings.hpp"
#include "wheelset/model/contact/creep_force.hpp"
#include "wheelset/model/contact/fastsim.hpp"
#include "wheelset/model/contact/kalker_linear.hpp"
#include "wheelset/geometry/kalker_table.hpp"
#include "wheelset/model/contact/polach.hpp"
#include "wheelset/model/contact/shen_hedrick_elkins.hpp"

namespace wheelset {

// Constants of the contact model, folded once by make_model().
struct ContactConstants {
  ContactSettings settings;
  bool general = false;      // not the paper's contact: forces come from wheel_creep_force()
  bool spin = false;         // the spin creepage enters the law (settings.spin and the law has spin)
  CreepConstants vj{};       // Vermeulen-Johnson constants at the static load
  geometry::KalkerCoefficients kalker{};  // Kalker's C_ij at a/b and poisson (zero for vermeulen_johnson)
  double a0 = 0, b0 = 0;     // semi-axes at the static load [m]
  double G = 0;              // shear modulus [N/m^2]
  double mu = 0;             // friction coefficient [-]
  double N0 = 0;             // static normal load [N]
  double speed = 0;          // rolling speed (Polach's slip velocity) [m/s]
  double sin_gamma = 0, cos_gamma = 1;  // contact angle of the cone, tan(gamma) = lambda
};

// Creep force and moment of one wheel on the wheelset.
struct WheelCreepForce {
  double Fx = 0.0;  // [N]
  double Fy = 0.0;  // [N]
  double Mz = 0.0;  // spin moment about the contact normal [N m]
  double u = 0.0;   // Vermeulen-Johnson's normalised creepage (0 for the other laws) [-]
};

// Semi-axis scale of the patch at normal load N [N]: (N/N0)^(1/3) for the Hertz patch,
// 1 for the fixed one (docs/model.md §14); only called with N > 0. N / N0 (not N * (1/N0))
// is exactly 1 at N = N0, so the Hertz patch at the static load is the fixed one bit for bit.
inline double patch_scale(const ContactConstants& c, double N) noexcept {
  return c.settings.patch == PatchModel::hertz ? std::cbrt(N / c.N0) : 1.0;
}

// Creep force of one wheel with creepages xi_x, xi_y [-], spin phi [1/m] and normal load
// N [N]. A lifted wheel (N <= 0) has no patch and no force.
inline WheelCreepForce wheel_creep_force(const ContactConstants& c, double xi_x, double xi_y,
                                         double phi, double N) noexcept {
  WheelCreepForce f;
  if (!(N > 0.0)) return f;
  const double k = patch_scale(c, N);
  const Patch patch{c.a0 * k, c.b0 * k};
  const PatchCreepage xi{xi_x, xi_y, phi};
  PatchForce pf;
  switch (c.settings.law) {
    case CreepLaw::vermeulen_johnson: {
      // G pi a b scales with k^2; h1, h2 depend on a/b only, which the Hertz scaling keeps
      const CreepForce cf = creep_force(scaled_creep_constants(c.vj, k * k), xi_x, xi_y, N);
      f.Fx = cf.Fx;
      f.Fy = cf.Fy;
      f.u = cf.u;
      return f;
    }
    case CreepLaw::kalker_linear: pf = kalker_linear(patch, c.G, c.kalker, xi); break;
    case CreepLaw::shen_hedrick_elkins: pf = shen_hedrick_elkins(patch, c.G, c.kalker, xi, c.mu, N); break;
    case CreepLaw::polach: pf = polach(patch, c.G, c.kalker, xi, N, c.speed, c.settings.polach); break;
    case CreepLaw::fastsim:
      pf = fastsim(patch, c.G, c.kalker, xi, c.mu, N, FastsimGrid{c.settings.fastsim_nx, c.settings.fastsim_ny});
      break;
  }
  f.Fx = pf.Fx;
  f.Fy = pf.Fy;
  f.Mz = pf.Mz;
  return f;
}

}  // namespace wheelset
