#pragma once
// One contact patch on its own (docs/contact.md, docs/model.md §13): the force of the chosen
// creep law for given semi-axes, normal load and creepages, and the creep curve over one
// swept creepage. What `wheelset creep` and the Python binding compute.

#include <vector>

#include "wheelset/model/parameters.hpp"
#include "wheelset/model/wheelset_model.hpp"
#include "wheelset/model/enum_names.hpp"

namespace wheelset {

// A patch of the calculator: the contact constants of a model whose static load is the
// patch's load N, so that its semi-axes are Parameters::a, b (docs/model.md §14).
struct CreepPatch {
  ContactConstants constants;
  double N = 0.0;  // normal load [N]
  double h1 = 0.0, h2 = 0.0;  // Vermeulen-Johnson's coefficients (docs/model.md §4) [-]
};

// What a patch of the calculator is made of (defaults: the paper's patch, docs/model.md §2).
struct CreepPatchSpec {
  CreepLaw law = CreepLaw::vermeulen_johnson;
  PolachSet polach_set = PolachSet::dry;  // Polach's parameters (docs/model.md §13.4)
  double a = 6.578e-3, b = 3.934e-3;      // semi-axes, a along the rolling direction [m]
  double N = 66.67e3;                     // normal load [N]
  double mu = 0.15;                       // friction coefficient [-]
  double G = 80.8e9;                      // shear modulus [Pa]
  double nu = 0.28;                       // Poisson's ratio, for Kalker's table [-]
  double speed = 25.0;                    // rolling speed, Polach's slip velocity [m/s]
  int fastsim_nx = 40, fastsim_ny = 40;   // FASTSIM grid (docs/model.md §13.5)
  double h1 = Parameters().h1, h2 = Parameters().h2;  // Vermeulen-Johnson (docs/model.md §4) [-]
};

// The patch of a spec. The calculator reports the law's own spin terms (spin on). Throws
// std::invalid_argument naming the parameter if one is not physical.
CreepPatch make_creep_patch(const CreepPatchSpec& spec);

// The three creepages of a patch.
enum class Creepage { xi_x, xi_y, phi };
inline constexpr EnumName<Creepage> creepage_names[] = {
    {Creepage::xi_x, "xi_x"}, {Creepage::xi_y, "xi_y"}, {Creepage::phi, "phi"}};
constexpr std::span<const EnumName<Creepage>> enum_names(Creepage) noexcept { return creepage_names; }
inline bool parse_creepage(const std::string& text, Creepage& out) noexcept { return parse(text, out); }

struct CreepPoint {
  double xi_x = 0, xi_y = 0;  // creepages [-]
  double phi = 0;             // spin creepage [1/m]
  double Fx = 0, Fy = 0;      // forces on the wheelset [N]
  double Mz = 0;              // spin moment [N m]
  double Fx_over_muN = 0, Fy_over_muN = 0;  // with the given mu, not Polach's own mu0 [-]
};

CreepPoint creep_point(const CreepPatch& patch, double xi_x, double xi_y, double phi) noexcept;

// n >= 2 points of `swept` from `from` to `to` (ends included, evenly spaced), the other two
// creepages as in `base`.
struct CreepSweep {
  Creepage swept = Creepage::xi_y;
  double from = 0, to = 0;
  int n = 0;
};
std::vector<CreepPoint> creep_curve(const CreepPatch& patch, const CreepPoint& base, const CreepSweep& sweep);

}  // namespace wheelset
