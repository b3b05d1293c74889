#include "wheelset/wear/wear_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "wheelset/model/wheelset_model.hpp"
#include "wheelset/wear/contact_filter.hpp"
#include "wheelset/wear/initial_profile.hpp"
#include "wheelset/wear/periodic_start.hpp"

namespace wheelset::wear {

WearState initial_wear_state(const WearSpec& s) {
  WearState st;
  st.radius = initial_radii(s.parameters, s.wear);
  st.initial_radius = st.radius;
  st.x = s.initial;
  return st;
}

double snapshot_interval(const WearSpec& s) {
  return s.wear.output_interval > 0.0 ? s.wear.output_interval : s.wear.distance / 10.0;
}

double snapshot_distance(const WearSpec& s, long k) {
  const double d = static_cast<double>(k) * snapshot_interval(s);
  // the last snapshot is the end of the run (also when the interval does not divide it)
  return d >= s.wear.distance * (1.0 - 1e-12) ? s.wear.distance : d;
}

bool wear_finished(const WearSpec& s, const WearState& st) {
  return st.distance >= s.wear.distance || st.status != SimulationStatus::Ok || st.end != WearEnd::Running;
}

namespace {

// The run's end after a step of `free_revolutions` (the adaptive length, before clipping
// to a snapshot) [-] with per_rev [m] of distance each.
WearEnd end_after_step(const WearSpec& s, const WearState& st, double free_revolutions, double per_rev) {
  if (st.distance >= s.wear.distance) return WearEnd::DistanceReached;
  // the validity guard's step floor: at this step length the distance left would need
  // more wear steps than the budget has left
  const double left = static_cast<double>(s.wear.max_steps - st.step);
  if (left <= 0.0 || (s.wear.distance - st.distance) / (free_revolutions * per_rev) > left) return WearEnd::GuardStepFloor;
  return WearEnd::Running;
}

// A reprofiling limit reached at the end of the step: with wear.reprofile the wheelset is
// turned and the run goes on, unless the cut would take the mean radius loss to the life's
// limit_radius_loss, when the wheel is worn out instead (docs/model.md §19).
WearEnd turn_or_end(const WearSpec& s, const Parameters& p, WearEnd limit, WearState& st) {
  if (!s.wear.reprofile || (limit != WearEnd::LimitOor && limit != WearEnd::LimitHarmonic)) return limit;
  const double cut = reprofiled_radius(st.radius, s.wear.machining_allowance);
  const std::array<std::vector<double>, 2> uniform = {std::vector<double>(st.radius[0].size(), cut),
                                                      std::vector<double>(st.radius[1].size(), cut)};
  if (!(limit_measure(WearEnd::LimitRadiusLoss, st.initial_radius, uniform) < s.wear.limits.radius_loss))
    return WearEnd::LimitRadiusLoss;
  Reprofiling r;
  r.step = st.step;
  r.trigger = limit;
  r.distance = st.distance;
  r.interval = st.distance - (st.reprofilings.empty() ? 0.0 : st.reprofilings.back().distance);
  const std::array<double, 2> machined = turn_wheelset(p, cut, st.radius);
  for (int j = 0; j < 2; ++j) {
    double worn_before = 0.0;  // worn up to the previous turning [kg]
    for (const Reprofiling& e : st.reprofilings) worn_before += e.worn_mass[j];
    r.worn_mass[j] = st.worn_mass[j] - worn_before;
    r.machined_mass[j] = machined[static_cast<std::size_t>(j)];
    st.machined_mass[j] += r.machined_mass[j];
  }
  r.radius_after = cut;
  st.reprofilings.push_back(r);
  return WearEnd::Running;
}

// The first step, and the first after a turning (a new profile, not a change by
// max_depth), settle from the carried state for settle_revolutions (docs/wear.md §2).
bool full_settle(const WearState& st) {
  const bool turned = !st.reprofilings.empty() && st.reprofilings.back().step == st.step;
  return st.step == 0 || turned;
}

}  // namespace

// The step's simulation with frozen profiles as a sequence of segment-work runs: settle (or
// the Newton start), then average the work over n_rev revolutions; x is replaced by the state
// at the end. A later step with wear.newton_resettle (docs/model.md §23) runs a probe
// revolution from the carried state x (into x1), takes the Newton step onto the periodic
// response, then the averaged revolutions from there. The monodromy is kept while the Newton
// step stays strong: the averaged revolutions must end within a tenth of the probe's residual
// of where they started, else the next step recomputes it.
std::optional<SegmentWorkRequest> WearStepRun::next(WearState& st) {
  const WearSpec& s = *s_;
  switch (phase_) {
    case Phase::Start: break;
    case Phase::AverageNext: {
      SegmentWorkRequest average = request_;
      average.settle = 0;
      phase_ = Phase::Average;
      run_x_ = &x_;
      return average;
    }
    default: return std::nullopt;
  }
  request_.settle = full_settle(st) ? s.wear.settle_revolutions : s.wear.resettle_revolutions;
  request_.n_rev = s.wear.n_rev;
  request_.derail_limit = s.derail_limit;
  run_x_ = &x_;
  phase_ = Phase::Plain;
  if (!s.wear.newton_resettle) return request_;
  if (full_settle(st)) {
    // the monodromy of the settled orbit serves the next steps
    phase_ = Phase::Settle;
    return request_;
  }
  if (!st.has_monodromy) st.has_monodromy = revolution_monodromy(model_, x_, st.monodromy);
  // without a monodromy (a failed variational integration) the step resettles by revolutions
  if (!st.has_monodromy) return request_;
  SegmentWorkRequest probe = request_;
  probe.settle = 0;
  probe.n_rev = 1;
  x1_ = x_;
  run_x_ = &x1_;
  phase_ = Phase::Probe;
  return probe;
}

void WearStepRun::finished(SimulationStatus status, WearState& st) {
  status_ = status;
  switch (phase_) {
    case Phase::Settle:
      st.has_monodromy = status == SimulationStatus::Ok && revolution_monodromy(model_, x_, st.monodromy);
      break;
    case Phase::Probe:
      if (status != SimulationStatus::Ok) break;
      start_ = newton_periodic_start(x_, x1_, st.monodromy);
      probe_residual_ = (x1_ - x_).lpNorm<Eigen::Infinity>();
      x_ = start_;
      phase_ = Phase::AverageNext;
      return;
    case Phase::Average: st.has_monodromy = (x_ - start_).lpNorm<Eigen::Infinity>() <= 0.1 * probe_residual_; break;
    default: break;
  }
  phase_ = Phase::Done;
}

namespace {

// [wear] gpe_angle is the wheel-fixed angle of the left mass, added to sigma_L
Parameters step_parameters(const WearSpec& s) {
  Parameters p = s.parameters;
  p.sigma_L += s.wear.gpe_angle;
  return p;
}

}  // namespace

WearStepRun::WearStepRun(const WearSpec& s, const WearState& st)
    : s_(&s), p_(step_parameters(s)),
      model_(make_model(p_, s.speed, WheelProfile(st.radius[LEFT]), WheelProfile(st.radius[RIGHT]))), x_(st.x) {
  for (std::vector<double>& w : Wbar_) w.assign(static_cast<std::size_t>(p_.n_seg), 0.0);
}

WearStepResult wear_step(const WearSpec& s, WearState& st) {
  WearStepRun r(s, st);
  while (const std::optional<SegmentWorkRequest> rq = r.next(st))
    r.finished(simulate_segment_work(r.model(), s.integrator, *rq, r.run_state(), r.work(), st.stats), st);
  return r.finish(st);
}

WearStepResult WearStepRun::finish(WearState& st) {
  const WearSpec& s = *s_;
  const Parameters& p = p_;
  const int n = p.n_seg;
  const Model& model = model_;
  std::vector<double>(&Wbar)[2] = Wbar_;
  const State& x = x_;
  const SimulationStatus status = status_;

  WearStepResult res;
  if (status != SimulationStatus::Ok) {
    st.status = status;
    st.end = WearEnd::SimulationFailed;
    return res;
  }

  // radius decrement per revolution (docs/model.md §8; T with the nominal r0)
  const double alpha = 2.0 * std::numbers::pi / n;
  const double T = p.r0 * alpha * p.c;
  const double dr_per_J = p.k_w / (p.rho * T);
  // per segment and revolution [m]; with the contact filter spread over the patch (§15)
  std::array<std::vector<double>, 2> dr;
  const std::vector<double> kernel = s.wear.contact_filter ? contact_kernel(n, p.a, p.r0) : std::vector<double>();
  std::vector<double> scratch;
  double max_dr = 0.0;
  for (std::size_t j = 0; j < 2; ++j) {
    dr[j].resize(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < dr[j].size(); ++k) dr[j][k] = dr_per_J * Wbar[j][k];
    if (s.wear.contact_filter) apply_contact_filter(kernel, dr[j], scratch);
    for (double v : dr[j]) max_dr = std::max(max_dr, v);
  }

  // revolutions of the step: adaptive, clipped to the next snapshot (and the end)
  const double per_rev = 2.0 * std::numbers::pi * model.rbar;  // distance per revolution [m]
  const double mark = snapshot_distance(s, st.snapshots + 1);
  const double N_mark = (mark - st.distance) / per_rev;
  double N = max_dr > 0.0 ? s.wear.max_depth / max_dr : std::numeric_limits<double>::infinity();
  const double N_free = N;
  if (N >= N_mark * (1.0 - 1e-12)) {
    N = N_mark;
    res.on_snapshot = true;
  }

  // a reprofiling limit or the OOR guard within the step: cut the step there
  std::array<std::vector<double>, 2> removal;
  for (std::size_t j = 0; j < 2; ++j) {
    removal[j].resize(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < removal[j].size(); ++k) removal[j][k] = N * dr[j][k];
  }
  const LimitCrossing cross =
      first_limit_crossing(s.wear.limits, validity_oor_limit(p), st.initial_radius, st.radius, removal);
  if (cross.end != WearEnd::Running && cross.fraction < 1.0) {
    N *= cross.fraction;
    res.on_snapshot = false;
  }

  for (int j = 0; j < 2; ++j) {
    auto& r = st.radius[static_cast<std::size_t>(j)];
    double sumW = 0.0;
    for (int k = 0; k < n; ++k) {
      const double w = Wbar[j][static_cast<std::size_t>(k)];
      r[static_cast<std::size_t>(k)] -= N * dr[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
      sumW += w;
    }
    st.work[j] += N * sumW;
    st.worn_mass[j] += p.k_w * (N * sumW);
  }
  st.x = x;
  if (st.step == 0) {
    st.first_work = {Wbar[LEFT], Wbar[RIGHT]};
    st.first_work_distance = st.distance;
  }
  st.last_work = {Wbar[LEFT], Wbar[RIGHT]};
  st.last_work_distance = st.distance;
  st.last_step_revolutions = N;
  st.last_max_dr = max_dr;
  st.revolutions += N;
  st.distance = res.on_snapshot ? mark : st.distance + N * per_rev;
  if (res.on_snapshot) ++st.snapshots;
  ++st.step;
  if (cross.end != WearEnd::Running) {
    st.end = turn_or_end(s, p, cross.end, st);
    if (st.end != WearEnd::Running) st.limit_distance = st.distance;
  }
  if (st.end == WearEnd::Running) st.end = end_after_step(s, st, N_free, per_rev);
  return res;
}

}  // namespace wheelset::wear
