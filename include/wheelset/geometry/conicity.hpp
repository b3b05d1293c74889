#pragma once
// Equivalent conicity from the rolling radius difference Delta r(y) (docs/model.md §26.4):
// the integral method of EN 15302 Annex B (Klingel's kinematic motion on the nonlinear
// Delta r, its wavelength turned into a conicity), and the linearised conicity.

#include <string>
#include <vector>

namespace wheelset::geometry {

// Delta r(y) as a table: y [m] strictly increasing, delta_r [m] = r_L - r_R; linear
// between the points (the form EN 15302's reference cases are given in).
struct DeltaR {
  std::vector<double> y, delta_r;
};

// tan(gamma_e) [-] of the kinematic oscillation whose lateral amplitude (half the distance
// between its turning points) is `amplitude` [m]; NaN when the table does not span the
// oscillation (its turning points) or Delta r does not turn it back.
double equivalent_conicity(const DeltaR& table, double amplitude);

struct ConicityPoint {
  double amplitude;    // [m]
  double tan_gamma_e;  // [-]
};
// equivalent_conicity at each amplitude; the amplitudes the table does not span are left out.
std::vector<ConicityPoint> conicity_curve(const DeltaR& table, const std::vector<double>& amplitudes);
// 0.5, 0.6, ... 10 mm [m]: the amplitudes of conicity.csv.
std::vector<double> standard_amplitudes();

// Half the least-squares slope of Delta r over |y| <= half_width [m]: the conicity of the
// cone with the same Delta r near the centre [-]. NaN with fewer than 2 points there.
double linearised_conicity(const DeltaR& table, double half_width = 1e-3);

// Reads a Delta r table (CSV columns y, delta_r, SI; "# " comment lines); throws
// std::runtime_error "<path>: line N: reason". Checks at least 10 rows, finite values and
// strictly increasing y.
DeltaR read_delta_r_csv(const std::string& path);

}  // namespace wheelset::geometry
