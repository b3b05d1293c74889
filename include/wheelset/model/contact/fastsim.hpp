#pragma once
// FASTSIM, Kalker's simplified theory of rolling contact on one elliptical patch
// (docs/model.md §13.5; Kalker 1982, "A fast algorithm for the simplified theory of
// rolling contact", Vehicle System Dynamics 11).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "wheelset/geometry/kalker_table.hpp"
#include "wheelset/model/contact/patch.hpp"

namespace wheelset {

// Grid of the ellipse: ny strips of equal width across the patch, each cut into nx cells
// of equal length along the rolling direction. Range: nx, ny in [1, 10000]; the cost is
// proportional to nx * ny (docs/model.md §13.5).
struct FastsimGrid {
  int nx = 40;
  int ny = 40;
};

namespace detail {

// What every strip of one patch reads (fastsim_reference's names).
struct FastsimStripInput {
  double a, b, gx, gy, gphi, bound0, dy;
  int nx, ny;
};

// The patch's strip input, the one home of FASTSIM's traction gradients [Pa/m]: the
// rigid slip (xi_x - phi y, xi_y + phi x) divided by the flexibility of each term, and
// the traction bound at the centre bound0 [Pa]. Requires N > 0.
inline FastsimStripInput fastsim_strip_input(const Patch& patch, double G, const geometry::KalkerCoefficients& C,
                                             const PatchCreepage& xi, double mu, double N,
                                             FastsimGrid grid) noexcept {
  FastsimStripInput in;
  in.nx = std::clamp(grid.nx, 1, 10000), in.ny = std::clamp(grid.ny, 1, 10000);
  const double a = patch.a, b = patch.b;
  in.a = a, in.b = b;
  in.gx = xi.xi_x * 3.0 * G * C.C11 / (8.0 * a);
  in.gy = xi.xi_y * 3.0 * G * C.C22 / (8.0 * a);
  in.gphi = xi.phi * 4.0 * G * C.C23 / (std::numbers::pi * a * std::sqrt(a / b));
  in.bound0 = 2.0 * mu * N / (std::numbers::pi * a * b);
  in.dy = 2.0 * b / in.ny;
  return in;
}

}  // namespace detail

// Traction of the simplified theory, u = L p, with Kalker's three flexibilities
//   L1 = 8 a / (3 G C11),  L2 = 8 a / (3 G C22),  L3 = pi a sqrt(a/b) / (4 G C23)
// (so that the small-creepage forces are Kalker's, docs/model.md §13.2), integrated along
// each strip from the leading edge x = +a(y) to the trailing edge, and bounded by the
// parabolic traction bound mu p(x, y) = 2 mu N / (pi a b) (1 - x^2/a^2 - y^2/b^2).
// Strips are independent and only scalars are kept: nothing is allocated. This is the
// definition; fastsim below computes it with the strips in SIMD vectors, bit for bit.
// mu: friction coefficient [-], > 0; N: normal load [N].
inline PatchForce fastsim_reference(const Patch& patch, double G, const geometry::KalkerCoefficients& C,
                          const PatchCreepage& xi, double mu, double N,
                          FastsimGrid grid) noexcept {
  PatchForce f;
  if (!(N > 0.0)) return f;
  const detail::FastsimStripInput in = detail::fastsim_strip_input(patch, G, C, xi, mu, N, grid);
  const int nx = in.nx, ny = in.ny;
  const double a = in.a, b = in.b, gx = in.gx, gy = in.gy, gphi = in.gphi, bound0 = in.bound0, dy = in.dy;
  for (int j = 0; j < ny; ++j) {
    const double y = -b + (j + 0.5) * dy;
    const double eta2 = (y / b) * (y / b);
    const double ay = a * std::sqrt(1.0 - eta2);  // half length of the strip [m]
    const double dx = 2.0 * ay / nx;
    // tractions at the cell centres x_i = ay - (i + 1/2) dx; the slip is integrated exactly
    // between consecutive centres (half a cell from the leading edge to the first)
    double px = 0.0, py = 0.0, x_prev = ay, step = 0.5 * dx;
    double Fx = 0.0, Fy = 0.0, Mz = 0.0;
    for (int i = 0; i < nx; ++i) {
      const double x = ay - (i + 0.5) * dx;
      px -= step * (gx - gphi * y);
      py -= step * (gy + gphi * 0.5 * (x_prev + x));
      const double bound = bound0 * std::max(0.0, 1.0 - (x / a) * (x / a) - eta2);
      const double t2 = px * px + py * py;
      if (t2 > bound * bound) {  // slip: the traction lies on the bound, in its direction
        const double scale = bound / std::sqrt(t2);
        px *= scale;
        py *= scale;
      }
      Fx += px;
      Fy += py;
      Mz += x * py - y * px;
      x_prev = x;
      step = dx;
    }
    f.Fx += Fx * dx * dy;
    f.Fy += Fy * dx * dy;
    f.Mz += Mz * dx * dy;
  }
  return f;
}

namespace detail {

// The strips' sums before the cell area: Fx, Fy, Mz and the strips' cell lengths dx.
inline constexpr int fastsim_strip_block = 64;  // strips per call
struct FastsimStripSums {
  double Fx[fastsim_strip_block], Fy[fastsim_strip_block], Mz[fastsim_strip_block], dx[fastsim_strip_block];
};
// fastsim_reference's strip loop for the strips [j_begin, j_end) (at most
// fastsim_strip_block), in SIMD vectors of the CPU's widest target
// (model/contact/fastsim_strips.cpp), each strip's sums bit for bit the scalar loop's.
void fastsim_strip_sums(const FastsimStripInput& in, int j_begin, int j_end, FastsimStripSums& out) noexcept;

}  // namespace detail

// fastsim_reference, its strips computed several at once in SIMD vectors and added in the
// same order: the same bits (tests/unit/test_fastsim.cpp); its cost is in docs/performance.md.
inline PatchForce fastsim(const Patch& patch, double G, const geometry::KalkerCoefficients& C,
                          const PatchCreepage& xi, double mu, double N,
                          FastsimGrid grid) noexcept {
  PatchForce f;
  if (!(N > 0.0)) return f;
  const detail::FastsimStripInput in = detail::fastsim_strip_input(patch, G, C, xi, mu, N, grid);
  detail::FastsimStripSums s;
  for (int j0 = 0; j0 < in.ny; j0 += detail::fastsim_strip_block) {
    const int j1 = std::min(in.ny, j0 + detail::fastsim_strip_block);
    detail::fastsim_strip_sums(in, j0, j1, s);
    for (int j = 0; j < j1 - j0; ++j) {
      f.Fx += s.Fx[j] * s.dx[j] * in.dy;
      f.Fy += s.Fy[j] * s.dx[j] * in.dy;
      f.Mz += s.Mz[j] * s.dx[j] * in.dy;
    }
  }
  return f;
}

}  // namespace wheelset
