// What the stages of the paper's study share (stages.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "paper/stages.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/unbalance.hpp"

namespace wheelset::paper {

std::string g(double v, int digits) {
  if (!std::isfinite(v)) return "none";
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

json jnum(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = n == 1 ? a : a + (b - a) * i / (n - 1);
  return v;
}

Parameters with_gpe(Parameters p, double e, double beta) {
  p.e_L = p.e_R = e;
  p.beta = beta;
  return p;
}

sweeps::MapOptions paper_point_runs(const Context& c) {
  sweeps::MapOptions mo;
  mo.threads = c.threads;
  if (c.quick) mo.attractor.settle = 1.0, mo.attractor.window = 0.5;
  else mo.attractor.settle = 3.0, mo.attractor.window = 1.5;
  mo.attractor.stop = c.options.stop;
  return mo;
}

sweeps::ToleranceOptions paper_tolerance_search(const Context& c) {
  sweeps::ToleranceOptions t;
  t.gpe_max = 3e-3;
  t.gpe_resolution = c.quick ? 2e-5 : 1e-5;
  t.beta_points = c.quick ? 5 : 9;
  t.refine_levels = c.quick ? 1 : 2;
  t.reference_beta = map_beta;
  t.point = paper_point_runs(c);
  return t;
}

json tolerance_allowable_json(const std::vector<sweeps::ToleranceResult>& results, double m_w) {
  json a = json::array();
  for (const sweeps::ToleranceResult& x : results)
    a.push_back({{"speed", x.speed},
                 {"any", x.any},
                 {"e_tol", x.any ? json(x.e_tol) : json(nullptr)},
                 {"unbalance_tol_g_m", x.any ? json(results::unbalance_g_m(x.e_tol, m_w)) : json(nullptr)},
                 {"worst_beta", x.worst_beta},
                 {"worst_case", to_string(x.worst_case)},
                 {"limited_by", to_string(x.limited_by)},
                 {"points", x.points}});
  return a;
}

void fresh_dir(const fs::path& d) {
  std::error_code ec;
  fs::remove_all(d, ec);
  io::prepare_output_directory(d.string());
}

std::vector<results::SpeedMark> speed_marks(double v_cr, double v_lim, const std::string& v_cr_label,
                                       const std::string& v_lim_label) {
  std::vector<results::SpeedMark> m = {{v_cr, v_cr_label + " = " + g(v_cr, 5) + " m/s"}};
  if (std::isfinite(v_lim) && std::abs(v_lim - v_cr) > 0.5) m.push_back({v_lim, v_lim_label + " = " + g(v_lim, 5) + " m/s"});
  return m;
}

Periodicity periodicity(const std::vector<double>& w) {
  Periodicity r;
  const int n = static_cast<int>(w.size());
  if (n < 3) return r;
  double mean = 0.0, mx = w[0], mn = w[0];
  for (double x : w) mean += x / n, mx = std::max(mx, x), mn = std::min(mn, x);
  for (int k = 1; k <= n / 2; ++k) {
    double re = 0.0, im = 0.0;
    for (int i = 0; i < n; ++i) {
      re += w[static_cast<std::size_t>(i)] * std::cos(2 * std::numbers::pi * k * i / n);
      im -= w[static_cast<std::size_t>(i)] * std::sin(2 * std::numbers::pi * k * i / n);
    }
    const double a = 2.0 * std::hypot(re, im) / n;
    if (a > r.amplitude) r.amplitude = a, r.order = k;
  }
  r.modulation = mean != 0.0 ? (mx - mn) / mean : 0.0;
  return r;
}

}  // namespace wheelset::paper
