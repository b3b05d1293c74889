// The floor: classic RK4 on the same equations (docs/model.md §3-7), written out by
// hand in one function with plain doubles, no abstractions, constants folded. Round
// wheels only. Used by bench_compare to measure what the library's layering costs.
#include "floor_rk4.hpp"

#include <cmath>

namespace wheelset::bench {

namespace {
struct K {
  double inv_v, b0, lambda_over_r, N0, Fc_L, Fc_R, cb, sb, Om, Gpiab, ih1, ih2, mu;
  double inv_m, inv_I, sx2, kx2, sy2, ky2, yaw_s, yaw_k, k0, delta;
};

inline void f(const K& k, const double* s, double* d, double t) {
  const double th = k.Om * t;
  const double st = std::sin(th), ct = std::cos(th);
  const double sR = st * k.cb + ct * k.sb, cR = ct * k.cb - st * k.sb;
  const double FcxL = -k.Fc_L * st, FcxR = -k.Fc_R * sR;
  const double NL = k.N0 + k.Fc_L * ct, NR = k.N0 + k.Fc_R * cR;
  const double xc = s[3] * k.inv_v, yaw = k.b0 * s[5] * k.inv_v, rad = k.lambda_over_r * s[1];
  const double xy = s[4] * k.inv_v - s[2];
  double F[2][2];
  const double xix[2] = {xc - yaw - rad, xc + yaw + rad};
  const double N[2] = {NL, NR};
  for (int j = 0; j < 2; ++j) {
    F[j][0] = F[j][1] = 0.0;
    if (!(N[j] > 0)) continue;
    const double qx = xix[j] * k.ih1, qy = xy * k.ih2;
    const double xr = std::sqrt(qx * qx + qy * qy);
    const double muN = k.mu * N[j];
    const double u = k.Gpiab * xr / muN;
    const double c = u < 3.0 ? k.Gpiab * (1.0 + u * (-1.0 / 3.0 + u * (1.0 / 27.0))) : muN / xr;
    F[j][0] = -c * qx;
    F[j][1] = -c * qy;
  }
  const double y = s[1];
  const double FT = y > k.delta ? -k.k0 * (y - k.delta) : (y < -k.delta ? -k.k0 * (y + k.delta) : 0.0);
  d[0] = s[3];
  d[1] = s[4];
  d[2] = s[5];
  d[3] = (-k.sx2 * s[0] - k.kx2 * s[3] + (F[0][0] + F[1][0]) + (FcxL + FcxR)) * k.inv_m;
  d[4] = (-k.sy2 * s[1] - k.ky2 * s[4] + (F[0][1] + F[1][1]) + FT + std::sin(s[2]) * (FcxL + FcxR)) * k.inv_m;
  d[5] = (-k.yaw_s * s[2] - k.yaw_k * s[5] + k.b0 * (F[1][0] - F[0][0]) + k.b0 * (FcxR - FcxL)) * k.inv_I;
}
}  // namespace

long floor_rk4(const Parameters& p, double v, const double* x0, double t_end, double h, double* x_out) {
  K k;
  const double Om = v / p.r0;
  k = {1.0 / v, p.b0, p.lambda / p.r0, p.N0, p.m_w * p.e_L * Om * Om, p.m_w * p.e_R * Om * Om, std::cos(p.beta),
       std::sin(p.beta), Om, p.G * M_PI * p.a * p.b, 1.0 / p.h1, 1.0 / p.h2, p.mu, 1.0 / (2 * p.m_w), 1.0 / p.I,
       2 * p.s_x, 2 * p.k_x, 2 * p.s_y, 2 * p.k_y, 2 * p.s_x * p.d * p.d, 2 * p.k_x * p.d * p.d, p.k0, p.delta};
  double s[6], k1[6], k2[6], k3[6], k4[6], tmp[6];
  for (int i = 0; i < 6; ++i) s[i] = x0[i];
  const long n = static_cast<long>(std::ceil(t_end / h - 1e-9));
  for (long i = 0; i < n; ++i) {
    const double t = i * h;
    const double hh = (i + 1 == n) ? t_end - t : h;
    f(k, s, k1, t);
    for (int c = 0; c < 6; ++c) tmp[c] = s[c] + 0.5 * hh * k1[c];
    f(k, tmp, k2, t + 0.5 * hh);
    for (int c = 0; c < 6; ++c) tmp[c] = s[c] + 0.5 * hh * k2[c];
    f(k, tmp, k3, t + 0.5 * hh);
    for (int c = 0; c < 6; ++c) tmp[c] = s[c] + hh * k3[c];
    f(k, tmp, k4, t + hh);
    for (int c = 0; c < 6; ++c) s[c] += (hh / 6.0) * (k1[c] + 2.0 * (k2[c] + k3[c]) + k4[c]);
  }
  for (int i = 0; i < 6; ++i) x_out[i] = s[i];
  return n;
}

}  // namespace wheelset::bench
