#include "wheelset/analysis/creep_curve.hpp"

#include <stdexcept>
#include <string>

namespace wheelset {

CreepPatch make_creep_patch(const CreepPatchSpec& spec) {
  Parameters p;
  p.contact.law = spec.law;
  p.contact.polach = polach_parameters(spec.polach_set);
  p.contact.spin = true;
  p.contact.fastsim_nx = spec.fastsim_nx;
  p.contact.fastsim_ny = spec.fastsim_ny;
  p.contact.poisson = spec.nu;
  p.a = spec.a, p.b = spec.b, p.N0 = spec.N, p.mu = spec.mu, p.G = spec.G, p.h1 = spec.h1, p.h2 = spec.h2;
  validate(p);  // names the parameter that is not physical
  if (!(spec.speed > 0.0)) throw std::invalid_argument("speed: must be > 0");
  return {make_contact_constants(p, spec.speed), p.N0, p.h1, p.h2};
}

CreepPoint creep_point(const CreepPatch& patch, double xi_x, double xi_y, double phi) noexcept {
  const WheelCreepForce f = wheel_creep_force(patch.constants, xi_x, xi_y, phi, patch.N);
  const double muN = patch.constants.mu * patch.N;
  return {xi_x, xi_y, phi, f.Fx, f.Fy, f.Mz, f.Fx / muN, f.Fy / muN};
}

std::vector<CreepPoint> creep_curve(const CreepPatch& patch, const CreepPoint& base, const CreepSweep& sweep) {
  if (sweep.n < 2) throw std::invalid_argument("creep curve: at least 2 points");
  std::vector<CreepPoint> out;
  out.reserve(static_cast<std::size_t>(sweep.n));
  for (int i = 0; i < sweep.n; ++i) {
    double xi[3] = {base.xi_x, base.xi_y, base.phi};
    // the last point is `to` exactly, not from + (to - from) rounded
    xi[static_cast<int>(sweep.swept)] =
        i == sweep.n - 1 ? sweep.to : sweep.from + (sweep.to - sweep.from) * i / (sweep.n - 1);
    out.push_back(creep_point(patch, xi[0], xi[1], xi[2]));
  }
  return out;
}

}  // namespace wheelset
