#include "wheelset/wear/segment_work.hpp"

#include <algorithm>
#include <cmath>

#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/integrate/euler.hpp"
#include "wheelset/integrate/fixed_step.hpp"
#include "wheelset/integrate/rk4.hpp"
#include "wheelset/wear/frictional_work_system.hpp"

namespace wheelset::wear {

const char* to_string(SimulationStatus s) noexcept {
  switch (s) {
    case SimulationStatus::Ok: return "completed";
    case SimulationStatus::Derailed: return "derailed";
    case SimulationStatus::BlowUp: return "blow_up";
    case SimulationStatus::StepUnderflow: return "step_size_underflow";
  }
  return "?";
}

namespace {

// Checks the state at a step end; false stops the simulation.
struct StepMonitor {
  const Model& m;
  double derail_limit;
  SegmentWorkStatistics& st;
  SimulationStatus status = SimulationStatus::Ok;

  bool check(const WorkState& z, double t) {
    if (!z.allFinite()) {
      status = SimulationStatus::BlowUp;
      return false;
    }
    const double ay = std::abs(z[Y]);
    st.max_abs_y = std::max(st.max_abs_y, ay);
    if (ay > derail_limit) {
      status = SimulationStatus::Derailed;
      return false;
    }
    if (!st.wheel_lift) {
      // the normal loads depend on time only (MODEL.md section 5)
      const double th = m.Omega * t;
      const double nl = m.p.N0 + m.F_c[LEFT] * std::cos(th);
      const double nr = m.p.N0 + m.F_c[RIGHT] * std::cos(th + m.p.beta);
      if (!(nl > 0.0) || !(nr > 0.0)) st.wheel_lift = true;
    }
    return true;
  }
};

SimulationStatus from_stop(integrate::Stop s, const StepMonitor& mon) {
  switch (s) {
    case integrate::Stop::Completed: return SimulationStatus::Ok;
    case integrate::Stop::Observer: return mon.status;
    case integrate::Stop::NonFinite:
    case integrate::Stop::MaxSteps: return SimulationStatus::BlowUp;
    case integrate::Stop::StepUnderflow: return SimulationStatus::StepUnderflow;
  }
  return SimulationStatus::BlowUp;
}

void add(SegmentWorkStatistics& st, const integrate::Statistics& s) {
  st.steps += s.accepted;
  st.rejected_steps += s.rejected;
  st.flange_events += s.events;
  st.rhs_evaluations += s.rhs_evaluations;
}

// Runs `piece(t0, t1, z)` for every segment passage; accumulates the work.
template <class Piece>
SimulationStatus run_pieces(const Model& model, const SegmentWorkRequest& rq, State& x,
                            std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st, Piece&& piece) {
  const int n = model.p.n_seg;
  const double T_seg = rotation_period(model) / n;
  const long first_averaged = static_cast<long>(rq.settle) * n;
  const long pieces = static_cast<long>(rq.settle + rq.n_rev) * n;
  std::fill(Wbar[LEFT].begin(), Wbar[LEFT].end(), 0.0);
  std::fill(Wbar[RIGHT].begin(), Wbar[RIGHT].end(), 0.0);
  WorkState z;
  z.head<state_size>() = x;
  for (long i = 0; i < pieces; ++i) {
    // engine clock: boundaries at (gpe_shift + i) * T_seg (see segment_work.hpp)
    const double t0 = static_cast<double>(rq.gpe_shift + i) * T_seg;
    const double t1 = static_cast<double>(rq.gpe_shift + i + 1) * T_seg;
    z[W_L] = 0.0;
    z[W_R] = 0.0;
    const SimulationStatus s = piece(t0, t1, z);
    if (s != SimulationStatus::Ok) return s;
    if (i >= first_averaged) {
      const std::size_t k = static_cast<std::size_t>(n - 1 - (i % n));  // physical segment
      Wbar[LEFT][k] += z[W_L];
      Wbar[RIGHT][k] += z[W_R];
    }
  }
  const double inv = 1.0 / rq.n_rev;
  for (int j = 0; j < 2; ++j)
    for (double& w : Wbar[j]) w *= inv;
  x = z.head<state_size>();
  st.revolutions += rq.settle + rq.n_rev;
  return SimulationStatus::Ok;
}

template <class Stepper>
SimulationStatus run_fixed(const Model& model, const IntegratorSettings& in, const SegmentWorkRequest& rq,
                           State& x, std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st) {
  Stepper stepper;
  FrictionalWorkSystem sys(model);
  StepMonitor mon{model, rq.derail_limit, st};
  // a whole number of steps per segment passage: the step divides T_seg
  const double T_seg = rotation_period(model) / model.p.n_seg;
  const long per_segment = std::max(1L, static_cast<long>(std::ceil(T_seg / in.dt - 1e-9)));
  const double h = T_seg / static_cast<double>(per_segment);
  return run_pieces(model, rq, x, Wbar, st, [&](double t0, double t1, WorkState& z) {
    const integrate::Statistics s = integrate::integrate_fixed(
        stepper, sys, z, t0, t1, h, [&](double t, const WorkState& zs) { return t == t0 || mon.check(zs, t); });
    add(st, s);
    return from_stop(s.stop, mon);
  });
}

SimulationStatus run_dopri(const Model& model, const IntegratorSettings& in, const SegmentWorkRequest& rq,
                           State& x, std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st) {
  integrate::DormandPrince54<WorkState> dp;
  FrictionalWorkSystem sys(model);
  StepMonitor mon{model, rq.derail_limit, st};
  integrate::AdaptiveOptions opt;
  opt.rtol = in.rtol;
  opt.atol = in.atol;
  opt.h_max = in.max_step;
  opt.adaptive = in.adaptive;
  opt.locate_events = in.locate_events;
  const double T_seg = rotation_period(model) / model.p.n_seg;
  // First step of a piece: the largest step the controller took in the previous piece
  // (deterministic, so a resumed run repeats it bit for bit); the very first piece of a
  // call chooses its own (or uses dt if given / non-adaptive).
  double h_guess = (in.dt_given || !in.adaptive) ? in.dt : 0.0;
  return run_pieces(model, rq, x, Wbar, st, [&](double t0, double t1, WorkState& z) {
    opt.h_initial = h_guess;
    double h_max_seen = 0.0;
    const integrate::Statistics s =
        integrate::integrate_adaptive(dp, sys, z, t0, t1, opt, [&](const integrate::DormandPrince54<WorkState>& step) {
          h_max_seen = std::max(h_max_seen, step.step_size());
          return mon.check(step.state_end(), step.t_end());
        });
    add(st, s);
    if (in.adaptive) h_guess = std::min(h_max_seen, T_seg);
    return from_stop(s.stop, mon);
  });
}

}  // namespace

SimulationStatus simulate_segment_work(const Model& model, const IntegratorSettings& integrator,
                                       const SegmentWorkRequest& request, State& x,
                                       std::vector<double> (&Wbar)[2], SegmentWorkStatistics& st) {
  const std::size_t n = static_cast<std::size_t>(model.p.n_seg);
  for (int j = 0; j < 2; ++j)
    if (Wbar[j].size() != n) Wbar[j].assign(n, 0.0);
  switch (integrator.method) {
    case Method::Euler: return run_fixed<integrate::Euler<WorkState>>(model, integrator, request, x, Wbar, st);
    case Method::RK4: return run_fixed<integrate::RungeKutta4<WorkState>>(model, integrator, request, x, Wbar, st);
    case Method::DormandPrince: return run_dopri(model, integrator, request, x, Wbar, st);
  }
  return SimulationStatus::BlowUp;
}

}  // namespace wheelset::wear
