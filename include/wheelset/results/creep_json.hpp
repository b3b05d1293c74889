#pragma once
// creep.json of `wheelset creep` (docs/contact.md): the force of one contact patch at the
// given creepages, SI units, and the patch's settings:
//   Fx, Fy [N], Mz [N m], Fx_over_muN, Fy_over_muN [-], xi_x, xi_y [-], phi [1/m],
//   settings: creep_law, a, b [m], N [N], mu, G [Pa], nu, speed [m/s], and the law's own
//             constants (vermeulen_johnson: h1, h2; kalker: C11, C22, C23, C33; polach: mu0, kA, kS, A, B; fastsim: nx, ny)
//   sweep (with creep_curve.csv): creepage, from, to, n

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "wheelset/analysis/creep_curve.hpp"

namespace wheelset::results {

void write_creep_json(const std::string& path, const CreepPatch& patch, const CreepPoint& point,
                      const std::optional<CreepSweep>& sweep);
// The file's JSON in memory.
nlohmann::ordered_json creep_document(const CreepPatch& patch, const CreepPoint& point,
                                      const std::optional<CreepSweep>& sweep);

// What a creep.json holds, as read back.
struct CreepJson {
  CreepPoint point;
  CreepLaw law = CreepLaw::vermeulen_johnson;
  double a = 0, b = 0;  // semi-axes [m]
  double N = 0;         // normal load [N]
  double mu = 0, G = 0, nu = 0, speed = 0;  // [-], [Pa], [-], [m/s]
  std::optional<geometry::KalkerCoefficients> kalker;  // for the laws built on Kalker's table
  std::optional<CreepSweep> sweep;
};

// Throws std::runtime_error naming the file and key if it is not a creep.json.
CreepJson read_creep_json(const std::string& path);

}  // namespace wheelset::results
