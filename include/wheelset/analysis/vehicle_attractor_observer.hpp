#pragma once
// The observer of a vehicle's attractor run (docs/model.md §29.9), shared by the scalar path
// (analysis/vehicle_attractor.cpp) and the lanes (lanes/vehicle_attractor_lanes.hpp): each
// wheelset's part of every accepted step goes to a single wheelset's AttractorObserver on
// that wheelset's Model; the run goes on while any wheelset's observer does, and ends at the
// first derailment of any wheelset or on the stop flag. The frames' and the body's peaks
// are recorded over the window.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "wheelset/analysis/attractor_observer.hpp"
#include "wheelset/analysis/vehicle_attractor.hpp"
#include "wheelset/integrate/adaptive.hpp"
#include "wheelset/model/vehicle/system.hpp"

namespace wheelset {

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

// The state of layout Layout with every wheelset at the lateral state x0 (§1; on the track
// model at its static equilibrium, docs/model.md §17.1), the frames and the body at rest.
template <class Layout>
Eigen::Matrix<double, Layout::size, 1> every_wheelset_at(const State& x0) {
  Eigen::Matrix<double, Layout::size, 1> x = Eigen::Matrix<double, Layout::size, 1>::Zero();
  for (int i = 0; i < Layout::n_wheelsets; ++i) x.template segment<state_size>(Layout::wheelset_offset(i)) = x0;
  return x;
}

// Layout: VehicleLayout of the run's system.
template <class Layout>
class VehicleAttractorObserver {
 public:
  using W = Eigen::Matrix<double, Layout::wheelset_size, 1>;  // one wheelset's state
  static constexpr int N = Layout::n_wheelsets;
  static constexpr int n_bodies = Layout::n_frames + (Layout::has_body ? 1 : 0);

  VehicleAttractorObserver(const VehicleModel& vm, const AttractorOptions& o) : o_(&o) {
    observers_.reserve(N);
    for (int i = 0; i < N; ++i) observers_.emplace_back(vm.wheelset[std::size_t(i)], o);
    running_.fill(true);
  }
  double t_end() const noexcept { return observers_[0].t_end(); }

  // One accepted step; false: the run ends with it.
  template <class Step>
  bool on_step(const Step& step) {
    const AttractorOptions& o = *o_;
    if (step.t_end() >= o.settle)
      for (int k = 0; k < n_bodies; ++k) {
        const int off = k < Layout::n_frames ? Layout::frame_offset(k) : Layout::body_offset;
        for (int c = 0; c < 3; ++c)
          peak_[std::size_t(k)][std::size_t(c)] =
              std::max(peak_[std::size_t(k)][std::size_t(c)], std::abs(step.state_end()[off + c]));
      }
    bool stop_all = false, all_done = true;
    for (int i = 0; i < N; ++i) {
      if (!running_[std::size_t(i)]) continue;
      const WheelsetStepView<Step, W> view(step, Layout::wheelset_offset(i));
      if (observers_[std::size_t(i)].on_step(view)) {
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
        if (running_[std::size_t(i)])
          end_wheelset(i, integrate::Stop::Completed, step.t_end(),
                       W(step.state_end().template segment<Layout::wheelset_size>(Layout::wheelset_offset(i))));
    return !stop_all && !all_done;
  }

  // The result of the run from x_start that ended at the state x with the integrator's
  // statistics st.
  template <class Vec>
  VehicleAttractorResult finish(const Vec& x_start, const Vec& x, const integrate::Statistics& st) {
    for (int i = 0; i < N; ++i)
      if (running_[std::size_t(i)])
        end_wheelset(i, st.stop, st.t, W(x.template segment<Layout::wheelset_size>(Layout::wheelset_offset(i))));
    VehicleAttractorResult r;
    std::vector<SafetyEnvelope> envelopes;
    for (int i = 0; i < N; ++i) {
      const State x0 = x_start.template segment<state_size>(Layout::wheelset_offset(i));
      r.wheelset.push_back(observers_[std::size_t(i)].finish(x0, x_end_[std::size_t(i)], ended_[std::size_t(i)]));
      envelopes.push_back(r.wheelset.back().envelope);
    }
    r.worst = worst_of(r.wheelset);
    r.worst.envelope = worst_wheel_envelope(envelopes);
    r.end_state = x;
    for (int k = 0; k < n_bodies; ++k) {
      const std::string name = k < Layout::n_frames ? "frame" + std::to_string(k + 1) : std::string("body");
      r.bodies.push_back({name, peak_[std::size_t(k)][0], peak_[std::size_t(k)][1], peak_[std::size_t(k)][2]});
    }
    return r;
  }

 private:
  // a wheelset's observer that finished, at the end of the step it finished in
  void end_wheelset(int i, integrate::Stop why, double t, const W& xi) {
    running_[std::size_t(i)] = false;
    ended_[std::size_t(i)].stop = why;
    ended_[std::size_t(i)].t = t;
    x_end_[std::size_t(i)] = xi;
  }
  // The vehicle as one point of a sweep (VehicleAttractorResult::worst), but its envelope.
  static AttractorResult worst_of(const std::vector<AttractorResult>& wheelsets) {
    AttractorResult w = wheelsets[0];
    for (const AttractorResult& a : wheelsets) {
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
    return w;
  }

  const AttractorOptions* o_;
  std::vector<BasicAttractorObserver<W>> observers_;
  std::array<std::array<double, 3>, n_bodies> peak_{};  // |y|, |psi|, |phi| per frame, then the body
  std::array<bool, N> running_;
  std::array<integrate::Statistics, N> ended_{};
  std::array<W, N> x_end_;
};

}  // namespace wheelset
