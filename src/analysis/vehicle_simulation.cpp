// One time-domain run of the bogie or the car (docs/model.md §29.5).
#include "wheelset/analysis/vehicle_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "wheelset/analysis/vehicle_attractor.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/irregularity/rail_hook.hpp"
#include "wheelset/model/vehicle/track_system.hpp"

namespace wheelset {
namespace {

// Each wheelset's outputs of §7.2 at state x (with §17's vertical ones on the track model),
// with its lateral acceleration from the vehicle's right-hand side (the frame's motion enters
// it, docs/model.md §29.3).
template <class Sys>
std::vector<Outputs> vehicle_outputs(const Sys& sys, const typename Sys::state_type& x, double t) {
  using Layout = typename Sys::layout;
  typename Sys::state_type dx;
  Sys copy = sys;
  copy.unlock();
  copy(x, dx, t);
  std::vector<Outputs> out;
  for (int i = 0; i < Layout::n_wheelsets; ++i) {
    const Model& m = sys.model().wheelset[std::size_t(i)];
    Outputs o;
    if constexpr (Layout::wheelset_size == track_state_size) o = evaluate_track_outputs(m, Sys::wheelset_state(x, i), t);
    else o = evaluate_outputs(m, Sys::wheelset_state(x, i), t);
    o.yddot = dx[Layout::wheelset_offset(i) + YDOT];
    out.push_back(o);
  }
  return out;
}

// The state in the rigid model's layout (docs/model.md §29.1: each wheelset's §1 state, the
// frames, the body), as the sink reads it; the track model's vertical states go out in the
// outputs (Outputs::vertical).
template <class Layout, class Vec>
Eigen::VectorXd lateral_layout(const Vec& x) {
  using Rigid = VehicleLayout<Layout::n_wheelsets>;
  Eigen::VectorXd out(Rigid::size);
  for (int i = 0; i < Layout::n_wheelsets; ++i)
    out.segment<state_size>(Rigid::wheelset_offset(i)) = x.template segment<state_size>(Layout::wheelset_offset(i));
  out.tail(Rigid::size - Rigid::frame_offset(0)) = x.tail(Layout::size - Layout::frame_offset(0));
  return out;
}

template <class Sys>
VehicleRunSummary run(const RunSpec& spec, const VehicleSampleSink& sink, const ProgressFn& progress) {
  using Vec = typename Sys::state_type;
  using Layout = typename Sys::layout;
  constexpr int N = Layout::n_wheelsets;
  const auto wall0 = std::chrono::steady_clock::now();
  const VehicleModel vm = make_vehicle_model(spec.parameters, spec.speed);
  Sys sys(vm);
  Vec x = Vec::Zero();
  for (int i = 0; i < N; ++i) x.template segment<6>(Layout::wheelset_offset(i)) = spec.initial;
  VehicleRunSummary r;
  std::vector<SafetyEnvelopeAccumulator> acc(N, SafetyEnvelopeAccumulator(spec.parameters.delta));
  for (int k = 0; k < Layout::n_frames; ++k) r.bodies.push_back({frame_name(k)});
  if constexpr (Layout::has_body) r.bodies.push_back({"body"});
  const double dt_out = spec.output_interval;
  const long n_out = std::lround(std::floor(spec.duration / dt_out + 1e-9));
  long k_next = 0;
  bool stopped = false;
  auto take_sample = [&](double t, const Vec& xs) {
    const std::vector<Outputs> o = vehicle_outputs(sys, xs, t);
    for (int i = 0; i < N; ++i) {
      acc[std::size_t(i)].add_displacement(xs[Layout::wheelset_offset(i) + Y]);
      acc[std::size_t(i)].add_outputs(t, o[std::size_t(i)]);
    }
    for (std::size_t b = 0; b < r.bodies.size(); ++b) {
      const int off = Layout::frame_offset(0) + 6 * int(b);
      r.bodies[b].max_y = std::max(r.bodies[b].max_y, std::abs(xs[off + BY]));
      r.bodies[b].max_psi = std::max(r.bodies[b].max_psi, std::abs(xs[off + BPSI]));
      r.bodies[b].max_phi = std::max(r.bodies[b].max_phi, std::abs(xs[off + BPHI]));
    }
    if (sink) sink(t, lateral_layout<Layout>(xs), o);
    ++r.samples;
  };
  take_sample(0.0, x);
  k_next = 1;
  const integrate::Statistics st = integrate::integrate_with(spec.integrator, sys, x, 0.0, spec.duration, [&](const auto& step) {
    const Vec& xe = step.state_end();
    for (int i = 0; i < N; ++i) {
      const double y = xe[Layout::wheelset_offset(i) + Y];
      acc[std::size_t(i)].add_step_end(step.t_begin(), step.t_end(), y,
                                       lateral_relative_to_rails(vm.wheelset[std::size_t(i)], y, step.t_end()));
    }
    while (k_next <= n_out && double(k_next) * dt_out <= step.t_end() * (1.0 + 1e-12)) {
      const double t = double(k_next) * dt_out;
      Vec xs;
      step.dense(std::min(t, step.t_end()), xs);
      take_sample(t, xs);
      ++k_next;
    }
    for (int i = 0; i < N; ++i)
      if (std::abs(xe[Layout::wheelset_offset(i) + Y]) > spec.derail_limit) {
        r.status = RunStatus::Derailed;
        r.status_time = step.t_end();
        stopped = true;
        return false;
      }
    if (progress && !progress(step.t_end() / spec.duration)) {
      r.status = RunStatus::Interrupted;
      r.status_time = step.t_end();
      stopped = true;
      return false;
    }
    return true;
  });
  r.t_end = st.t;
  if (!stopped) {
    if (st.stop == integrate::Stop::NonFinite) {
      r.status = RunStatus::BlowUp;
      r.status_time = st.t;
    } else if (st.stop == integrate::Stop::StepUnderflow || st.stop == integrate::Stop::MaxSteps) {
      r.status = RunStatus::StepUnderflow;
      r.status_time = st.t;
    }
  }
  r.steps = st.accepted;
  r.rejected_steps = st.rejected;
  r.flange_events = st.events;
  for (int i = 0; i < N; ++i) r.wheelset.push_back(acc[std::size_t(i)].envelope(r.t_end));
  r.worst = worst_wheel_envelope(r.wheelset);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace

VehicleRunSummary simulate_vehicle(const RunSpec& spec, const VehicleSampleSink& sink, const ProgressFn& progress) {
  const bool car = spec.parameters.vehicle.vehicle == Vehicle::car;
  if (spec.parameters.vertical.model == VerticalModel::Track)  // docs/model.md §29.16
    return car ? run<CarTrackSystem>(spec, sink, progress) : run<BogieTrackSystem>(spec, sink, progress);
  return car ? run<CarSystem>(spec, sink, progress) : run<BogieSystem>(spec, sink, progress);
}

}  // namespace wheelset
