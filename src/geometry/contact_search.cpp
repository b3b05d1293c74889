// Rigid contact search of a wheelset on its rails over the lateral displacement
// (docs/model.md §26.2, §26.3).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "wheelset/geometry/conicity.hpp"
#include "wheelset/geometry/contact_table.hpp"
#include "wheelset/geometry/hertz.hpp"
#include "wheelset/geometry/kalker_table.hpp"

namespace wheelset::geometry {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double scan_step = 1e-3;        // of the wheel's y in the search for minima [m]
constexpr double two_point_gap = 1e-8;    // a second minimum this close is a contact [m]
constexpr double jump_threshold = 1e-3;   // a contact point moving this far in one step jumps [m]

// Golden-section search of a minimum of f on [a, b] (f may have kinks: the rail's ends).
template <class F>
double golden_minimum(F f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  for (int i = 0; i < 80 && b - a > 1e-13; ++i) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

ContactGeometry::ContactGeometry(const WheelsetProfiles& p, const TrackLayout& layout)
    : wheel_L_(p.wheel_L), wheel_R_(p.wheel_R), rail_(geometry::inclined_rail(p.rail, layout.inclination)),
      layout_(layout) {
  // the gauge point: the innermost point of the inclined rail at gauge_depth below its crown
  const auto& ry = rail_.y();
  const auto& rz = rail_.z();
  std::size_t i = 0;
  while (i < ry.size() && ry[i] < 0 && rz[i] < -layout.gauge_depth) ++i;
  if (i == 0 || i == ry.size() || ry[i] >= 0)
    throw ProfileError(p.rail.name() + ": the rail does not reach " + std::to_string(layout.gauge_depth * 1e3) +
                       " mm below its crown on the gauge side, where the gauge is measured");
  double lo = ry[i - 1], hi = ry[i];
  for (int it = 0; it < 100 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    (rail_.value(mid) < -layout.gauge_depth ? lo : hi) = mid;
  }
  rail_Y_ = 0.5 * layout.gauge - 0.5 * (lo + hi);
  tape_Y_L_ = 0.5 * layout.flange_back_distance - wheel_L_.flange_back();
  tape_Y_R_ = 0.5 * layout.flange_back_distance - wheel_R_.flange_back();
  tape_Y_ = 0.5 * (tape_Y_L_ + tape_Y_R_);
  for (int sigma : {1, -1})
    if (gap_minima(sigma, 0.0, 0.0, 0.0).empty())
      throw ProfileError(wheel(sigma).name() + ": the " + (sigma > 0 ? "left" : "right") +
                         " wheel does not stand over its rail at this gauge and flange-back distance");
  z0_ = solve_pose(0.0).zc;
}

double ContactGeometry::gap(int sigma, double y, double zc, double phi, double s) const {
  const auto w = wheel(sigma).evaluate(s);
  const double Yb = sigma * ((sigma > 0 ? tape_Y_L_ : tape_Y_R_) + s), Zb = -(layout_.nominal_radius + w.z);
  const double c = std::cos(phi), sn = std::sin(phi);
  const double Y = y + c * Yb - sn * Zb, Z = zc + sn * Yb + c * Zb;
  const double u = sigma * Y - rail_Y_;
  if (!rail_.contains(u)) return inf;
  return Z - rail_.value(u);
}

double ContactGeometry::gap_slope(int sigma, double y, double phi, double s) const {
  const auto w = wheel(sigma).evaluate(s);
  const double Yb = sigma * ((sigma > 0 ? tape_Y_L_ : tape_Y_R_) + s), Zb = -(layout_.nominal_radius + w.z);
  const double c = std::cos(phi), sn = std::sin(phi);
  const double Y = y + c * Yb - sn * Zb;
  const double dY = sigma * c + w.dz * sn, dZ = sigma * sn - w.dz * c;
  return dZ - rail_.slope(sigma * Y - rail_Y_) * sigma * dY;
}

double ContactGeometry::locate(int sigma, double y, double phi, double s) const {
  // the minimum's location from the root of the gap's slope: the gap itself is flat there
  // (quadratic), so its values fix the location only to ~sqrt(eps) (docs/model.md §26.3)
  const Profile& w = wheel(sigma);
  double a = std::max(s - 1e-6, w.y_min()), b = std::min(s + 1e-6, w.y_max());
  double ga = gap_slope(sigma, y, phi, a), gb = gap_slope(sigma, y, phi, b);
  if (!(ga < 0 && gb > 0)) return s;  // a kink (the rail's end) or an end of the wheel
  for (int it = 0; it < 100 && b - a > 1e-15; ++it) {
    const double m = 0.5 * (a + b), gm = gap_slope(sigma, y, phi, m);
    if (gm < 0)
      a = m;
    else
      b = m;
  }
  return 0.5 * (a + b);
}

std::vector<ContactGeometry::Minimum> ContactGeometry::gap_minima(int sigma, double y, double zc, double phi) const {
  const Profile& w = wheel(sigma);
  const int n = static_cast<int>(std::ceil((w.y_max() - w.y_min()) / scan_step));
  const double h = (w.y_max() - w.y_min()) / n;
  std::vector<double> g(n + 1);
  for (int k = 0; k <= n; ++k) g[k] = gap(sigma, y, zc, phi, w.y_min() + k * h);
  std::vector<Minimum> out;
  for (int k = 0; k <= n; ++k) {
    if (!std::isfinite(g[k])) continue;
    const double left = k > 0 ? g[k - 1] : inf, right = k < n ? g[k + 1] : inf;
    if (!(g[k] <= left && g[k] < right)) continue;
    const double a = w.y_min() + std::max(k - 1, 0) * h, b = w.y_min() + std::min(k + 1, n) * h;
    const double s = golden_minimum([&](double x) { return gap(sigma, y, zc, phi, x); }, a, b);
    out.push_back({s, gap(sigma, y, zc, phi, s)});
  }
  std::sort(out.begin(), out.end(), [](const Minimum& x, const Minimum& q) { return x.gap < q.gap; });
  return out;
}

ContactGeometry::Solved ContactGeometry::solve_pose(double y) const {
  // f(phi) = smallest gap left - smallest gap right (axle at Z = 0): rises with phi;
  // its root makes both wheels touch, then zc lifts them onto the rails
  auto g = [&](int sigma, double phi) {
    const auto m = gap_minima(sigma, y, 0.0, phi);
    return m.empty() ? inf : m.front().gap;
  };
  auto f = [&](double phi) { return g(1, phi) - g(-1, phi); };
  double a = -2e-3, b = 2e-3, fa = f(a), fb = f(b);
  for (int k = 0; k < 20 && !(fa <= 0 && fb >= 0); ++k) {
    if (fa > 0) a *= 2, fa = f(a);
    if (fb < 0) b *= 2, fb = f(b);
  }
  // Illinois' regula falsi: superlinear, and safe where f has kinks (contact jumps)
  int side = 0;
  double phi = 0.5 * (a + b);
  for (int it = 0; it < 200; ++it) {
    phi = (a * fb - b * fa) / (fb - fa);
    if (!(phi > a && phi < b)) phi = 0.5 * (a + b);
    const double fp = f(phi);
    if (fp == 0 || b - a < 1e-15) break;
    if ((fp < 0) == (fa < 0)) {
      a = phi, fa = fp;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = phi, fb = fp;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
    if (std::abs(fp) < 1e-14) break;
  }
  return {-g(1, phi), phi};
}

ContactPoint ContactGeometry::point(int sigma, double y, double zc, double phi, double s, double gp) const {
  const auto w = wheel(sigma).evaluate(s);
  const double Yb = sigma * ((sigma > 0 ? tape_Y_L_ : tape_Y_R_) + s), Zb = -(layout_.nominal_radius + w.z);
  const double c = std::cos(phi), sn = std::sin(phi);
  const double Y = y + c * Yb - sn * Zb;
  (void)zc;
  ContactPoint p;
  p.y_wheel = s;
  p.y_rail = -(sigma * Y - rail_Y_);
  p.r = layout_.nominal_radius + w.z;
  // the wheel's tangent in the track frame, its slope toward the field side
  const double dY = sigma * c + w.dz * sn, dZ = sigma * sn - w.dz * c;
  p.gamma = std::atan2(dZ, sigma * dY);
  p.gap = gp;
  // relative curvatures (docs/model.md §26.5): along the rolling direction the wheel's,
  // cos(gamma) / r of a body of revolution, the rail straight; across it both profiles'
  // curvatures, convex positive (rotations of the profiles do not change them)
  const auto rl = rail_.evaluate(sigma * Y - rail_Y_);
  const double kappa_rail = -rl.d2z / std::pow(1.0 + rl.dz * rl.dz, 1.5);
  const double kappa_wheel = -w.d2z / std::pow(1.0 + w.dz * w.dz, 1.5);
  p.A = 0.5 * std::cos(p.gamma) / p.r;
  p.B = 0.5 * (kappa_rail + kappa_wheel);
  return p;
}

ContactRow ContactGeometry::row(double y, const Solved& pose, double z0, double second_gap) const {
  ContactRow r;
  r.y = y;
  r.roll = pose.phi;
  r.z = pose.zc - z0;
  for (int sigma : {1, -1}) {
    const auto m = gap_minima(sigma, y, pose.zc, pose.phi);
    WheelContact wc;
    auto at = [&](const Minimum& q) {
      const double s = locate(sigma, y, pose.phi, q.s);
      return point(sigma, y, pose.zc, pose.phi, s, gap(sigma, y, pose.zc, pose.phi, s));
    };
    if (!m.empty()) wc.first = at(m[0]);
    for (std::size_t k = 1; k < m.size(); ++k)
      if (m[k].gap <= second_gap && std::abs(m[k].s - m[0].s) > jump_threshold) {
        wc.second = at(m[k]);
        break;
      }
    (sigma > 0 ? r.L : r.R) = wc;
  }
  r.delta_r = r.L.first.r - r.R.first.r;
  return r;
}

ContactRow ContactGeometry::two_point_row(double y, int sigma, double s_a, double s_b) const {
  // the two points either side of a jump, each refined near where it was last seen: the
  // scan of gap_minima may merge minima closer than its grid
  const Solved pose = solve_pose(y);
  ContactRow r = row(y, pose, z0_, two_point_gap);
  auto refine = [&](double s0) {
    const double a = std::max(s0 - jump_threshold, wheel(sigma).y_min()), b = std::min(s0 + jump_threshold, wheel(sigma).y_max());
    const double s = locate(sigma, y, pose.phi,
                            golden_minimum([&](double x) { return gap(sigma, y, pose.zc, pose.phi, x); }, a, b));
    return point(sigma, y, pose.zc, pose.phi, s, gap(sigma, y, pose.zc, pose.phi, s));
  };
  ContactPoint p = refine(s_a), q = refine(s_b);
  if (q.gap < p.gap) std::swap(p, q);
  WheelContact& wc = sigma > 0 ? r.L : r.R;
  wc.first = p;
  wc.second = q;
  r.delta_r = r.L.first.r - r.R.first.r;
  return r;
}

ContactRow ContactGeometry::solve(double y) const { return row(y, solve_pose(y), z0_, two_point_gap); }

ContactTable ContactGeometry::table(const TableSettings& settings) const {
  ContactTable t;
  t.rail_crown_Y = rail_Y_;
  t.tape_circle_Y = tape_Y_;
  const int K = static_cast<int>(std::llround(settings.half_range / settings.step));
  std::vector<ContactRow> grid;
  for (int k = -K; k <= K; ++k) grid.push_back(solve(k * settings.step));
  std::vector<ContactRow> extra;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    for (int sigma : {1, -1}) {
      auto s_of = [&](const ContactRow& r) { return (sigma > 0 ? r.L : r.R).first.y_wheel; };
      const double sa = s_of(grid[i]), sb = s_of(grid[i + 1]);
      if (std::abs(sb - sa) <= jump_threshold) continue;
      double lo = grid[i].y, hi = grid[i + 1].y, s_lo = sa, s_hi = sb;
      while (hi - lo > 1e-10) {
        const double mid = 0.5 * (lo + hi), sm = s_of(solve(mid));
        if (std::abs(sm - s_lo) < std::abs(sm - s_hi))
          lo = mid, s_lo = sm;
        else
          hi = mid, s_hi = sm;
      }
      if (std::abs(s_hi - s_lo) <= 0.5 * jump_threshold) continue;  // fast, not a jump
      const double yj = 0.5 * (lo + hi);
      t.jumps.push_back(yj);
      extra.push_back(two_point_row(yj, sigma, s_lo, s_hi));
    }
  }
  t.rows = grid;
  t.rows.insert(t.rows.end(), extra.begin(), extra.end());
  std::sort(t.rows.begin(), t.rows.end(), [](const ContactRow& a, const ContactRow& b) { return a.y < b.y; });
  std::sort(t.jumps.begin(), t.jumps.end());
  // each point's Hertz patch under the wheel's load alone, N = Q / cos(gamma): vertical
  // equilibrium of that point without the lateral force (docs/model.md §26.5)
  for (ContactRow& r : t.rows)
    for (WheelContact* wc : {&r.L, &r.R})
      for (ContactPoint* p : {&wc->first, wc->second ? &*wc->second : nullptr}) {
        if (p == nullptr) continue;
        const HertzSemiAxes h =
            hertz_semi_axes(p->A, p->B, settings.wheel_load / std::cos(p->gamma), settings.contact_modulus);
        p->a = h.a, p->b = h.b;
        // a along the rolling direction, b across it: Kalker's own axes (§26.5)
        const double g = h.a / h.b;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const KalkerCoefficients k = kalker_table_covers(g, settings.poisson) ? kalker_coefficients(g, settings.poisson)
                                                                              : KalkerCoefficients{nan, nan, nan, nan};
        p->C11 = k.C11, p->C22 = k.C22, p->C23 = k.C23, p->C33 = k.C33;
      }
  return t;
}

double flange_contact_begins(const ContactTable& table, int sigma) {
  const double flange_angle = std::numbers::pi / 4;
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const ContactRow& r : table.rows) {
    if (sigma * r.y <= 0) continue;
    const WheelContact& wc = sigma > 0 ? r.L : r.R;
    const bool flange = wc.first.gamma > flange_angle || (wc.second && wc.second->gamma > flange_angle);
    if (flange && !(std::abs(r.y) >= std::abs(best))) best = r.y;
  }
  return best;
}

DeltaR delta_r_of(const ContactTable& table) {
  DeltaR d;
  for (const auto& r : table.rows) {
    if (r.L.second || r.R.second) continue;
    if (!d.y.empty() && !(r.y > d.y.back())) continue;
    d.y.push_back(r.y);
    d.delta_r.push_back(r.delta_r);
  }
  return d;
}

}  // namespace wheelset::geometry
