#include "wheelset/analysis/continuation.hpp"

#include <cmath>
#include <functional>
#include <numbers>

#include <Eigen/LU>

#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {

namespace {

constexpr int n_unknowns = state_size + 2;
using Vec8 = Eigen::Matrix<double, n_unknowns, 1>;
using Mat8 = Eigen::Matrix<double, n_unknowns, n_unknowns>;
constexpr int iT = state_size, iV = state_size + 1;

// Scaled coordinates: positions by the flange clearance, velocities by clearance times the
// Hopf angular frequency, T by the Hopf period, v by v_scale: the arclength then weighs a
// change of amplitude of delta like a change of speed of v_scale.
struct Scaling {
  State s;
  double T0, v0;
  Vec8 to_scaled(const State& x, double T, double v) const {
    Vec8 u;
    u.head<state_size>() = x.cwiseQuotient(s);
    u[iT] = T / T0;
    u[iV] = v / v0;
    return u;
  }
  State x(const Vec8& u) const { return u.head<state_size>().cwiseProduct(s); }
  double T(const Vec8& u) const { return u[iT] * T0; }
  double v(const Vec8& u) const { return u[iV] * v0; }
};

struct Corrected {
  bool ok = false;
  Vec8 u;
  int iterations = 0;
  StateMatrix monodromy;
  State f0;
};

// Newton on periodicity + phase + one closing condition given by (row, value):
// closing row r: r . u = c.
Corrected correct(const Parameters& p0, const Scaling& sc, Vec8 u, const Vec8& row, double c,
                  const ContinuationOptions& o) {
  Corrected out;
  for (int it = 0; it <= o.newton_max; ++it) {
    const double v = sc.v(u), T = sc.T(u);
    if (!(v > 0.0) || !(T > 0.0) || !u.allFinite()) return out;
    const Model m = make_model(p0, v);
    const State x0 = sc.x(u);
    const FlowSensitivity fs = o.flows != nullptr ? o.flows->flow(m, x0, 0.0, T, o.flow, true)
                                                  : flow_with_sensitivity(m, x0, 0.0, T, o.flow, true);
    if (!fs.ok) return out;
    State fT;
    WheelsetSystem sys(m);
    sys(fs.x, fT, T);
    Vec8 G;
    G.head<state_size>() = (fs.x - x0).cwiseQuotient(sc.s);
    G[state_size] = x0[YDOT] / sc.s[YDOT];
    G[state_size + 1] = row.dot(u) - c;
    Mat8 D = Mat8::Zero();
    const StateMatrix A = fs.Phi - StateMatrix::Identity();
    for (int i = 0; i < state_size; ++i) {
      for (int j = 0; j < state_size; ++j) D(i, j) = A(i, j) * sc.s[j] / sc.s[i];
      D(i, iT) = fT[i] * sc.T0 / sc.s[i];
      D(i, iV) = fs.dx_dv[i] * sc.v0 / sc.s[i];
    }
    D(state_size, YDOT) = 1.0;
    D.row(state_size + 1) = row.transpose();
    out.iterations = it;
    if (G.cwiseAbs().maxCoeff() <= o.newton_tol) {
      out.ok = true;
      out.u = u;
      out.monodromy = fs.Phi;
      sys(x0, out.f0, 0.0);
      return out;
    }
    if (it == o.newton_max) break;
    const Vec8 du = D.fullPivLu().solve(-G);
    if (!du.allFinite()) return out;
    u += du;
  }
  return out;
}

BranchPoint make_point(const Scaling& sc, const Corrected& c, double s) {
  BranchPoint b;
  b.speed = sc.v(c.u);
  b.period = sc.T(c.u);
  b.x0 = sc.x(c.u);
  b.amplitude = b.x0[Y];
  b.arclength = s;
  b.floquet = floquet_multipliers(c.monodromy, &c.f0);
  b.stable = b.floquet.stable();
  b.newton_iterations = c.iterations;
  return b;
}

// Vertex of the parabola through three (s, v) points: the speed at the fold.
double parabola_vertex(double s0, double v0, double s1, double v1, double s2, double v2, double* s_at) {
  const double d1 = (v1 - v0) / (s1 - s0), d2 = (v2 - v1) / (s2 - s1);
  const double a = (d2 - d1) / (s2 - s0);
  if (a == 0.0) {
    *s_at = s1;
    return v1;
  }
  const double b = d1 - a * (s0 + s1);
  const double s = -b / (2 * a);
  *s_at = s;
  return v0 + (s - s0) * (d1 + a * (s - s1));
}

// A fold in speed at the middle one of three consecutive branch points: the speed
// increment changes sign. The event's speed is the vertex of the parabola through the
// three (arclength, speed) points, its amplitude interpolated linearly in arclength.
bool fold_between(const BranchPoint& q0, const BranchPoint& q1, const BranchPoint& q2, int index, BranchEvent& e) {
  const double dv1 = q1.speed - q0.speed, dv2 = q2.speed - q1.speed;
  if (!(dv1 * dv2 < 0.0)) return false;
  double s_at;
  e.type = CycleBifurcation::fold;
  e.index = index;
  e.speed = parabola_vertex(q0.arclength, q0.speed, q1.arclength, q1.speed, q2.arclength, q2.speed, &s_at);
  const double w = (s_at - q1.arclength) / (s_at >= q1.arclength ? (q2.arclength - q1.arclength)
                                                                  : (q1.arclength - q0.arclength));
  e.amplitude = s_at >= q1.arclength ? q1.amplitude + w * (q2.amplitude - q1.amplitude)
                                     : q1.amplitude + w * (q1.amplitude - q0.amplitude);
  return true;
}

}  // namespace

ContinuationResult continue_hunting_cycle(const Parameters& p, const LinearCriticalSpeed& hopf,
                                          const ContinuationOptions& o, const std::function<void(int)>& progress) {
  ContinuationResult r;
  const Parameters p0 = without_eccentricity(p);
  if (!hopf.found) {
    r.message = "no Hopf point given";
    return r;
  }
  r.v_hopf = hopf.v_cr;
  r.f_hopf = hopf.frequency_hz;
  const double omega = std::abs(hopf.mode.lambda.imag());
  Scaling sc;
  sc.s << p.delta, p.delta, p.delta, p.delta * omega, p.delta * omega, p.delta * omega;
  sc.T0 = 2.0 * std::numbers::pi / omega;
  sc.v0 = o.v_scale;

  // first two cycles at fixed amplitudes (closing row: y component)
  Vec8 row_y = Vec8::Zero();
  row_y[Y] = 1.0;
  State x_guess;
  for (int i = 0; i < state_size; ++i) x_guess[i] = o.amplitude0 * hopf.mode.shape[i].real();
  Vec8 u = sc.to_scaled(x_guess, sc.T0, hopf.v_cr);
  Corrected c1 = correct(p0, sc, u, row_y, o.amplitude0 / sc.s[Y], o);
  if (!c1.ok) {
    r.message = "no cycle found near the Hopf point";
    return r;
  }
  Vec8 u2 = c1.u;
  u2.head<state_size>() *= 2.0;
  Corrected c2 = correct(p0, sc, u2, row_y, 2.0 * o.amplitude0 / sc.s[Y], o);
  if (!c2.ok) {
    r.message = "second cycle near the Hopf point did not converge";
    return r;
  }
  r.criticality = sc.v(c2.u) < sc.v(c1.u) ? HopfCriticality::subcritical : HopfCriticality::supercritical;
  r.branch.push_back(make_point(sc, c1, 0.0));
  r.branch.push_back(make_point(sc, c2, (c2.u - c1.u).norm()));
  Vec8 u_prev = c1.u, u_cur = c2.u;
  double ds = o.ds;
  int past_fold = -1;
  r.message = "maximum number of points";
  while (static_cast<int>(r.branch.size()) < o.max_points) {
    if (o.stop != nullptr && o.stop->load(std::memory_order_relaxed)) {
      r.message = "stopped";
      break;
    }
    Vec8 t = u_cur - u_prev;
    t.normalize();
    const Vec8 pred = u_cur + ds * t;
    Corrected c = correct(p0, sc, pred, t, t.dot(u_cur) + ds, o);
    if (!c.ok) {
      ds *= 0.5;
      if (ds < o.ds_min) {
        r.message = "step size below ds_min (Newton failed)";
        break;
      }
      continue;
    }
    // step control on the turning of the branch: the flange kink bends it sharply, and the
    // fold estimate (a parabola through three points) needs points closely spaced there
    const Vec8 t_new = (c.u - u_cur).normalized();
    if (t_new.dot(t) < std::cos(o.max_turn) && ds > 2.0 * o.ds_min) {
      ds *= 0.5;
      continue;
    }
    BranchPoint b = make_point(sc, c, r.branch.back().arclength + (c.u - u_cur).norm());
    const BranchPoint& a = r.branch.back();
    b.bifurcation = multiplier_crossing(a.floquet, b.floquet);
    r.branch.push_back(b);
    const std::size_t n = r.branch.size();
    BranchEvent fold;
    if (fold_between(r.branch[n - 3], r.branch[n - 2], r.branch[n - 1], static_cast<int>(n - 1), fold)) {
      r.events.push_back(fold);
      if (!r.fold_found && r.branch[n - 2].speed - r.branch[n - 3].speed < 0.0) {  // the speed minimum
        r.fold_found = true;
        r.v_fold = fold.speed;
        r.fold_amplitude = fold.amplitude;
        past_fold = 0;
      }
    }
    if (b.bifurcation != CycleBifurcation::none && b.bifurcation != CycleBifurcation::fold) {
      BranchEvent e;
      e.type = b.bifurcation;
      e.index = static_cast<int>(n - 1);
      e.speed = 0.5 * (a.speed + b.speed);
      e.amplitude = 0.5 * (a.amplitude + b.amplitude);
      r.events.push_back(e);
    }
    if (progress) progress(static_cast<int>(n));
    u_prev = u_cur;
    u_cur = c.u;
    if (c.iterations <= 3) ds = std::min(ds * 1.5, o.ds_max);
    else if (c.iterations > 6) ds = std::max(ds * 0.6, o.ds_min);
    if (past_fold >= 0 && ++past_fold >= o.points_past_fold) {
      r.message = "fold passed";
      break;
    }
    if (b.amplitude > o.max_amplitude) {
      r.message = "amplitude limit reached";
      break;
    }
    if (b.speed < o.v_min || b.speed > o.v_max) {
      r.message = "speed limit reached";
      break;
    }
  }
  r.ok = true;
  r.v_lim = r.v_hopf;
  for (const BranchPoint& b : r.branch) r.v_lim = std::min(r.v_lim, b.speed);
  if (r.fold_found) r.v_lim = std::min(r.v_lim, r.v_fold);
  return r;
}

}  // namespace wheelset
