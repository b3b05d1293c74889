// The attractor run of a bogie or a car (docs/model.md §29.9).
#include "wheelset/analysis/vehicle_attractor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "wheelset/analysis/attractor_observer.hpp"
#include "wheelset/integrate/dispatch.hpp"
#include "wheelset/model/vehicle/track_system.hpp"

namespace wheelset {

SafetyEnvelope worst_wheel_envelope(const std::vector<SafetyEnvelope>& per_wheelset) {
  SafetyEnvelope w;
  for (const SafetyEnvelope& e : per_wheelset) {
    w.max_abs_y = std::max(w.max_abs_y, e.max_abs_y);
    w.flange_contact_fraction = std::max(w.flange_contact_fraction, e.flange_contact_fraction);
    w.max_YQ = std::max(w.max_YQ, e.max_YQ);
    w.max_SumY = std::max(w.max_SumY, e.max_SumY);
    w.max_unloading = std::max(w.max_unloading, e.max_unloading);
    w.max_wheel_load = std::max(w.max_wheel_load, e.max_wheel_load);
    w.contact_loss_time = std::max(w.contact_loss_time, e.contact_loss_time);
    if (e.wheel_lift && (!w.wheel_lift || e.wheel_lift_time < w.wheel_lift_time)) {
      w.wheel_lift = true;
      w.wheel_lift_time = e.wheel_lift_time;
    }
  }
  return w;
}

namespace {

// Wheelset i's part of one accepted step of the vehicle's integration, as the single
// wheelset's observer reads a step (t_begin, t_end, state_begin, state_end, dense); W: the
// wheelset's state (State on the rigid model, TrackState on the track model).
template <class Step, class W>
class WheelsetStepView {
  using FullState = std::remove_cvref_t<decltype(std::declval<const Step&>().state_end())>;
  static constexpr int n = W::RowsAtCompileTime;

 public:
  WheelsetStepView(const Step& step, int offset)
      : step_(&step), offset_(offset), x0_(step.state_begin().template segment<n>(offset)),
        x1_(step.state_end().template segment<n>(offset)) {}
  double t_begin() const noexcept { return step_->t_begin(); }
  double t_end() const noexcept { return step_->t_end(); }
  double step_size() const noexcept { return step_->t_end() - step_->t_begin(); }
  const W& state_begin() const noexcept { return x0_; }
  const W& state_end() const noexcept { return x1_; }
  void dense(double t, W& out) const {
    FullState full;
    step_->dense(t, full);
    out = full.template segment<n>(offset_);
  }

 private:
  const Step* step_;
  int offset_;
  W x0_, x1_;
};

template <class Sys>
VehicleAttractorResult run_vehicle_attractor_of(const VehicleModel& vm, const typename Sys::state_type& x_start,
                                                const AttractorOptions& o) {
  using Layout = typename Sys::layout;
  using Vec = typename Sys::state_type;
  using W = Eigen::Matrix<double, Layout::wheelset_size, 1>;  // one wheelset's state
  constexpr int N = Layout::n_wheelsets;
  Sys sys(vm);
  std::vector<BasicAttractorObserver<W>> observers;
  observers.reserve(N);
  for (int i = 0; i < N; ++i) observers.emplace_back(vm.wheelset[std::size_t(i)], o);
  Vec x = x_start;
  constexpr int n_bodies = Layout::n_frames + (Layout::has_body ? 1 : 0);
  std::array<std::array<double, 3>, n_bodies> peak{};  // |y|, |psi|, |phi| per frame, then the body
  std::array<bool, N> running;
  running.fill(true);
  std::array<integrate::Statistics, N> ended{};
  std::array<W, N> x_end;
  // a wheelset's observer that finished, at the end of the step it finished in
  auto end_wheelset = [&](int i, integrate::Stop why, double t, const W& xi) {
    running[std::size_t(i)] = false;
    ended[std::size_t(i)].stop = why;
    ended[std::size_t(i)].t = t;
    x_end[std::size_t(i)] = xi;
  };
  const integrate::Statistics st =
      integrate::integrate_with(o.flow, sys, x, 0.0, observers[0].t_end(), [&](const auto& step) {
        if (step.t_end() >= o.settle)
          for (int k = 0; k < n_bodies; ++k) {
            const int off = k < Layout::n_frames ? Layout::frame_offset(k) : Layout::body_offset;
            for (int c = 0; c < 3; ++c)
              peak[std::size_t(k)][std::size_t(c)] =
                  std::max(peak[std::size_t(k)][std::size_t(c)], std::abs(step.state_end()[off + c]));
          }
        bool stop_all = false, all_done = true;
        for (int i = 0; i < N; ++i) {
          if (!running[std::size_t(i)]) continue;
          const WheelsetStepView<std::remove_cvref_t<decltype(step)>, W> view(step, Layout::wheelset_offset(i));
          if (observers[std::size_t(i)].on_step(view)) {
            all_done = false;
            continue;
          }
          end_wheelset(i, integrate::Stop::Observer, step.t_end(), view.state_end());
          // the observer's own reasons to end a run (attractor_observer.hpp): the stop flag
          // and a derailment end the vehicle's; an early decision ends this wheelset's only
          const bool stop_flag = o.stop != nullptr && o.stop->load(std::memory_order_relaxed);
          if (stop_flag || std::abs(view.state_end()[Y]) > o.derail_limit) stop_all = true;
        }
        if (stop_all)  // the others reached this step in order: their runs end with it
          for (int i = 0; i < N; ++i)
            if (running[std::size_t(i)])
              end_wheelset(i, integrate::Stop::Completed, step.t_end(),
                           W(step.state_end().template segment<Layout::wheelset_size>(Layout::wheelset_offset(i))));
        return !stop_all && !all_done;
      });
  for (int i = 0; i < N; ++i)
    if (running[std::size_t(i)])
      end_wheelset(i, st.stop, st.t, W(x.template segment<Layout::wheelset_size>(Layout::wheelset_offset(i))));
  VehicleAttractorResult r;
  std::vector<SafetyEnvelope> envelopes;
  for (int i = 0; i < N; ++i) {
    const State x0 = x_start.template segment<state_size>(Layout::wheelset_offset(i));
    r.wheelset.push_back(observers[std::size_t(i)].finish(x0, x_end[std::size_t(i)], ended[std::size_t(i)]));
    envelopes.push_back(r.wheelset.back().envelope);
  }
  AttractorResult& w = r.worst;
  w = r.wheelset[0];
  for (const AttractorResult& a : r.wheelset) {
    w.derailed = w.derailed || a.derailed;
    w.blow_up = w.blow_up || a.blow_up;
    w.stopped = w.stopped || a.stopped;
    w.hunting = w.hunting || a.hunting;
    w.t_end = std::max(w.t_end, a.t_end);
    w.window_recorded = std::max(w.window_recorded, a.window_recorded);
    w.spread_early = std::max(w.spread_early, a.spread_early);
    w.spread_late = std::max(w.spread_late, a.spread_late);
    w.max_abs_y_early = std::max(w.max_abs_y_early, a.max_abs_y_early);
    w.max_abs_y_late = std::max(w.max_abs_y_late, a.max_abs_y_late);
  }
  w.early = EarlyClass::undecided;
  w.envelope = worst_wheel_envelope(envelopes);
  r.end_state = x;
  for (int k = 0; k < n_bodies; ++k) {
    const std::string name = k < Layout::n_frames ? "frame" + std::to_string(k + 1) : std::string("body");
    r.bodies.push_back({name, peak[std::size_t(k)][0], peak[std::size_t(k)][1], peak[std::size_t(k)][2]});
  }
  return r;
}

// Every wheelset at the lateral state x0 (§1; on the track model at its static equilibrium,
// docs/model.md §17.1), the frames and the body at rest.
template <class Sys>
typename Sys::state_type every_wheelset_at(const State& x0) {
  using Layout = typename Sys::layout;
  typename Sys::state_type x = Sys::state_type::Zero();
  for (int i = 0; i < Layout::n_wheelsets; ++i) x.template segment<state_size>(Layout::wheelset_offset(i)) = x0;
  return x;
}

template <class Sys>
VehicleAttractorResult run_from_lateral(const VehicleModel& vm, const State& x0, const AttractorOptions& o) {
  return run_vehicle_attractor_of<Sys>(vm, every_wheelset_at<Sys>(x0), o);
}

}  // namespace

VehicleAttractorResult run_vehicle_attractor(const VehicleModel& vm, const State& x0, const AttractorOptions& o) {
  const bool car = vm.vehicle == Vehicle::car;
  if (vm.wheelset[0].p.vertical.model == VerticalModel::Track)  // docs/model.md §29.16
    return car ? run_from_lateral<CarTrackSystem>(vm, x0, o) : run_from_lateral<BogieTrackSystem>(vm, x0, o);
  return car ? run_from_lateral<CarSystem>(vm, x0, o) : run_from_lateral<BogieSystem>(vm, x0, o);
}

VehicleAttractorResult run_vehicle_attractor_from(const VehicleModel& vm, const Eigen::VectorXd& x_start,
                                                  const AttractorOptions& o) {
  const int n = vm.vehicle == Vehicle::car ? VehicleLayout<4>::size : VehicleLayout<2>::size;
  if (x_start.size() != n) throw std::invalid_argument("run_vehicle_attractor_from: the state has the wrong size");
  if (vm.vehicle == Vehicle::car) return run_vehicle_attractor_of<CarSystem>(vm, CarSystem::state_type(x_start), o);
  return run_vehicle_attractor_of<BogieSystem>(vm, BogieSystem::state_type(x_start), o);
}

}  // namespace wheelset
