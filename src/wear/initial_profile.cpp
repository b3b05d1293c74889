#include "wheelset/wear/initial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "wheelset/wear/profile_analysis.hpp"

namespace wheelset::wear {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// Solves the cyclic tridiagonal system with sub-diagonal a, diagonal b, super-diagonal
// c, a[0] in the top-right and c[n-1] in the bottom-left corner (Sherman-Morrison).
std::vector<double> solve_cyclic(const std::vector<double>& a, const std::vector<double>& b,
                                 const std::vector<double>& c, const std::vector<double>& r) {
  const std::size_t n = b.size();
  auto thomas = [&](const std::vector<double>& diag, const std::vector<double>& rhs) {
    std::vector<double> cp(n), x(n);
    double den = diag[0];
    cp[0] = c[0] / den;
    x[0] = rhs[0] / den;
    for (std::size_t i = 1; i < n; ++i) {
      den = diag[i] - a[i] * cp[i - 1];
      cp[i] = c[i] / den;
      x[i] = (rhs[i] - a[i] * x[i - 1]) / den;
    }
    for (std::size_t i = n - 1; i-- > 0;) x[i] -= cp[i] * x[i + 1];
    return x;
  };
  const double beta = a[0], alpha = c[n - 1];
  const double gamma = -b[0];
  std::vector<double> bb = b;
  bb[0] = b[0] - gamma;
  bb[n - 1] = b[n - 1] - alpha * beta / gamma;
  std::vector<double> x = thomas(bb, r);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = alpha;
  const std::vector<double> z = thomas(bb, u);
  const double fact = (x[0] + beta * x[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
  for (std::size_t i = 0; i < n; ++i) x[i] -= fact * z[i];
  return x;
}
}  // namespace

std::vector<double> resample_onto_segments(const MeasuredProfile& prof, int n_seg) {
  const std::size_t m = prof.angle.size();
  const auto& x = prof.angle;
  const auto& y = prof.deviation;
  std::vector<double> h(m);
  for (std::size_t i = 0; i < m; ++i) h[i] = (i + 1 < m ? x[i + 1] : x[0] + two_pi) - x[i];
  // periodic cubic spline: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (s_i - s_{i-1})
  std::vector<double> a(m), b(m), c(m), r(m);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t im = (i + m - 1) % m, ip = (i + 1) % m;
    a[i] = h[im];
    b[i] = 2.0 * (h[im] + h[i]);
    c[i] = h[i];
    r[i] = 6.0 * ((y[ip] - y[i]) / h[i] - (y[i] - y[im]) / h[im]);
  }
  const std::vector<double> M = solve_cyclic(a, b, c, r);
  std::vector<double> out(static_cast<std::size_t>(n_seg));
  for (int k = 0; k < n_seg; ++k) {
    double s = segment_centre(k, n_seg);
    // interval i with x_i <= s < x_{i+1} (periodically)
    std::size_t i;
    const auto it = std::upper_bound(x.begin(), x.end(), s);
    if (it == x.begin()) {
      i = m - 1;
      s += two_pi;
    } else {
      i = static_cast<std::size_t>(it - x.begin()) - 1;
    }
    const std::size_t ip = (i + 1) % m;
    const double xi = x[i];
    const double A = (xi + h[i] - s) / h[i], B = 1.0 - A;
    out[static_cast<std::size_t>(k)] =
        A * y[i] + B * y[ip] + ((A * A * A - A) * M[i] + (B * B * B - B) * M[ip]) * h[i] * h[i] / 6.0;
  }
  return out;
}

std::array<std::vector<double>, 2> initial_radii(const Parameters& p, const WearSettings& w) {
  const int n = p.n_seg;
  std::array<std::vector<double>, 2> radii;
  for (int j = 0; j < 2; ++j) {
    std::vector<double>& r = radii[static_cast<std::size_t>(j)];
    r.assign(static_cast<std::size_t>(n), p.r0 + w.radius_offset[j]);
    for (const ProfileHarmonic& h : w.harmonics[j])
      for (int k = 0; k < n; ++k)
        r[static_cast<std::size_t>(k)] += h.amplitude * std::cos(h.order * segment_centre(k, n) - h.phase);
    if (!w.measured[j].empty()) {
      const std::vector<double> d = resample_onto_segments(w.measured[j], n);
      for (int k = 0; k < n; ++k) r[static_cast<std::size_t>(k)] += d[static_cast<std::size_t>(k)];
    }
  }
  return radii;
}

int gpe_shift_segments(int n_seg, double gpe_angle) {
  const double q = gpe_angle / (two_pi / n_seg);
  const long k = std::lround(q);
  return static_cast<int>(((k % n_seg) + n_seg) % n_seg);
}

}  // namespace wheelset::wear
