#include "wheelset/sweeps/track_realisations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "wheelset/analysis/simulation.hpp"
#include "wheelset/analysis/track_statistics.hpp"
#include "wheelset/analysis/vehicle_simulation.hpp"
#include "wheelset/lanes/lane_step.hpp"
#include "wheelset/lanes/simulation_lanes.hpp"
#include "wheelset/model/counter_random.hpp"
#include "wheelset/sweeps/point_on_track_realisations.hpp"
#include "wheelset/sweeps/vehicle_points.hpp"

namespace wheelset::sweeps {

std::uint64_t draw_track_realisation(std::uint64_t seed, std::uint64_t sample, std::uint64_t count) {
  if (count == 0) return 0;
  // the fourth number of the sample (e_L, e_R and beta take the first three, §16.2)
  const double u = counter_uniform(seed, sample, 3);
  return std::min(count - 1, static_cast<std::uint64_t>(u * static_cast<double>(count)));
}

double minimum_below_quantile_confidence(std::uint64_t N, double q) {
  return -std::expm1(static_cast<double>(N) * std::log1p(-q));
}

namespace {

// What one run from rest on one realisation gives over the observation window.
struct RealisationRun {
  bool stopped = false, derailed = false, lift = false;
  double YQ = 0.0, SumY = 0.0;  // the statistic, both wheels' larger for Y/Q [-], [N]
  double max_unloading = 0.0;   // [-]
  bool measured = false;        // YQ and SumY hold a window's statistics
};

double statistic_of(const ExtremeStatistics& e, TrackStatistic s) {
  return s == TrackStatistic::max_2m ? e.max : e.p99_85;
}

// The run from rest over settle + window on a realisation, sampled every sample_spacing of
// track (docs/model.md §28.8).
RunSpec realisation_run_spec(const Parameters& p, double speed, const MapOptions& o) {
  const AttractorOptions& a = o.attractor;
  RunSpec run;
  run.parameters = p;
  run.speed = speed;
  run.duration = a.settle + a.window;
  run.derail_limit = a.derail_limit;
  run.initial = rest_state();
  run.integrator = a.flow;
  run.output_interval = o.track_realisations.sample_spacing / speed;
  return run;
}

// The window's samples of one wheelset's outputs, its unloading and lifts.
struct WindowSeries {
  SafetySeries series;
  double max_unloading = 0.0;
  bool lift = false;

  WindowSeries(const RunSpec& run, double window) {
    series.speed = run.speed;
    series.sample_interval = run.output_interval;
    const auto samples = static_cast<std::size_t>(window / run.output_interval) + 2;
    for (int j = 0; j < 2; ++j) series.YQ[j].reserve(samples), series.Q[j].reserve(samples);
    series.SumY.reserve(samples);
  }
  void add(const Outputs& q) {
    for (int j = 0; j < 2; ++j) {
      series.YQ[j].push_back(q.YQ[j]);
      series.Q[j].push_back(q.N[j]);
      max_unloading = std::max(max_unloading, -q.dQ[j]);
    }
    series.SumY.push_back(q.SumY);
    lift = lift || q.lifted[0] || q.lifted[1];
  }
  // the statistics of its window into out, the worst of out's and this wheelset's
  void add_to(RealisationRun& out, TrackStatistic statistic) const {
    out.max_unloading = std::max(out.max_unloading, max_unloading);
    out.lift = out.lift || lift;
    if (series.SumY.empty()) return;
    const TrackStatistics st = track_statistics(series);
    const double YQ = std::max(statistic_of(st.YQ_2m[0], statistic), statistic_of(st.YQ_2m[1], statistic));
    const double SumY = statistic_of(st.SumY_2m, statistic);
    out.YQ = out.measured ? std::max(out.YQ, YQ) : YQ;
    out.SumY = out.measured ? std::max(out.SumY, SumY) : SumY;
    out.measured = true;
  }
};

// The first time of the window: t >= settle, up to half a sample's rounding of k * interval.
double window_start(const RunSpec& run, const MapOptions& o) { return o.attractor.settle - 0.5 * run.output_interval; }

bool keep_running(const MapOptions& o) { return o.attractor.stop == nullptr || !o.attractor.stop->load(std::memory_order_relaxed); }

// What a finished run on a realisation gives, from its summary and its window's samples.
RealisationRun realisation_outcome(const RunSummary& r, const WindowSeries& w, const MapOptions& o) {
  RealisationRun out;
  if (r.status == RunStatus::Interrupted) {
    out.stopped = true;
    return out;
  }
  out.derailed = r.status != RunStatus::Completed;
  w.add_to(out, o.track_realisations.statistic);
  // a lift between two samples: the envelope's first lift, if it fell in the window
  out.lift = out.lift || (r.envelope.wheel_lift && r.envelope.wheel_lift_time >= o.attractor.settle);
  return out;
}

RealisationRun run_on_realisation(const Parameters& p, double speed, const MapOptions& o) {
  const RunSpec run = realisation_run_spec(p, speed, o);
  WindowSeries w(run, o.attractor.window);
  const double t0 = window_start(run, o);
  const RunSummary r = simulate(run, [&](double t, const State&, const Outputs& q) {
    if (t >= t0) w.add(q);
  }, [&](double) { return keep_running(o); });
  return realisation_outcome(r, w, o);
}

// A bogie's or a car's run on a realisation (docs/model.md §29.12): each wheelset's window
// as one wheelset's, the statistics the worst wheel's (§29.5a).
RealisationRun run_vehicle_on_realisation(const Parameters& p, double speed, const MapOptions& o) {
  const RunSpec run = realisation_run_spec(p, speed, o);
  std::vector<WindowSeries> w(std::size_t(wheelset_count(p.vehicle.vehicle)), WindowSeries(run, o.attractor.window));
  const double t0 = window_start(run, o);
  const VehicleRunSummary r = simulate_vehicle(run, [&](double t, const Eigen::VectorXd&, const std::vector<Outputs>& q) {
    if (t < t0) return;
    for (std::size_t i = 0; i < w.size(); ++i) w[i].add(q[i]);
  }, [&](double) { return keep_running(o); });
  RealisationRun out;
  if (r.status == RunStatus::Interrupted) {
    out.stopped = true;
    return out;
  }
  out.derailed = r.status != RunStatus::Completed;
  for (const WindowSeries& wi : w) wi.add_to(out, o.track_realisations.statistic);
  out.lift = out.lift || (r.worst.wheel_lift && r.worst.wheel_lift_time >= o.attractor.settle);
  return out;
}

// A run on a realisation that breaks a limit: the point is inadmissible whatever the
// other realisations give (docs/model.md §28.8).
bool violates(const RealisationRun& run, double sumy, bool track_model) {
  return run.derailed || run.lift || run.YQ > yq_limit || run.SumY > sumy ||
         (track_model && run.max_unloading > unloading_limit);
}

// A point's realisations first .. first + count - 1 in the SIMD lanes: handed out in order,
// none after the first that violates a limit or was stopped, where the scalar loop ends
// (the runs already in flight then finish and are not read). Each run is run_on_realisation's
// bit for bit (lanes/simulation_lanes.hpp).
class RealisationQueue final : public lanes::SimulationRunQueue {
 public:
  RealisationQueue(const Parameters& p, double speed, const MapOptions& o, std::uint64_t first, std::uint64_t count)
      : p_(p), speed_(speed), o_(o), first_(first), slots_(count), runs_(count), sumy_(sumy_limit(p)),
        track_model_(p.vertical.model == VerticalModel::Track) {}
  std::optional<lanes::SimulationJob> next() override {
    if (next_ == slots_.size() || next_ > end_) return std::nullopt;
    Parameters pr = p_;
    pr.irregularity.realisation = first_ + next_;
    Slot& s = slots_[next_++].emplace(pr, speed_, o_);
    return lanes::SimulationJob{&s.model, &s.spec,
                                [w = &s.window, t0 = s.t0](double t, const State&, const Outputs& q) {
                                  if (t >= t0) w->add(q);
                                },
                                [o = &o_](double) { return keep_running(*o); }};
  }
  void finished(std::size_t run, RunSummary r) override {
    runs_[run] = realisation_outcome(r, slots_[run]->window, o_);
    slots_[run].reset();
    if (runs_[run]->stopped || violates(*runs_[run], sumy_, track_model_)) end_ = std::min(end_, run);
  }
  // the runs' outcomes, by realisation; set for every one the scalar loop reads
  std::vector<std::optional<RealisationRun>> take_runs() { return std::move(runs_); }

 private:
  struct Slot {
    Slot(const Parameters& p, double speed, const MapOptions& o)
        : spec(realisation_run_spec(p, speed, o)), model(make_model(spec.parameters, spec.speed)),
          window(spec, o.attractor.window), t0(window_start(spec, o)) {}
    RunSpec spec;
    Model model;
    WindowSeries window;
    double t0;
  };
  const Parameters& p_;
  double speed_;
  const MapOptions& o_;
  std::uint64_t first_;
  std::vector<std::optional<Slot>> slots_;
  std::vector<std::optional<RealisationRun>> runs_;
  double sumy_;
  bool track_model_;
  std::size_t next_ = 0, end_ = std::numeric_limits<std::size_t>::max();
};

// A point's realisation runs take the lanes when there are several of them on one wheelset
// on the rigid vertical model and the lanes hold the run (lanes/simulation_lanes.hpp). The
// track model's stay scalar: in the lanes they cost twice the scalar path's CPU
// (docs/performance.md, "Sweeps in SIMD lanes"), its monitor and error norm being each lane's
// own scalar work, and runs past a violation wasted.
bool realisations_use_lanes(const Parameters& p, double speed, const MapOptions& o, std::uint64_t count) {
  if (!o.simd_lanes || count < 2 || is_vehicle(p) || p.vertical.model == VerticalModel::Track) return false;
  const RunSpec run = realisation_run_spec(p, speed, o);
  return lanes::simulation_lanes_apply(make_model(run.parameters, run.speed), run);
}

}  // namespace

MapPoint assess_point_on_track_realisations(const Parameters& p, double speed, const MapOptions& o, std::uint64_t first,
                                            std::uint64_t count) {
  Parameters ideal = p;
  ideal.irregularity = IrregularitySettings{};
  MapPoint q = assess_point(ideal, speed, o);
  if (q.map_class == MapClass::not_computed) return q;
  q.track = TrackRealisationRecord{};
  TrackRealisationRecord& rec = *q.track;
  const double sumy = sumy_limit(p);
  const bool track_model = p.vertical.model == VerticalModel::Track;
  const bool vehicle = is_vehicle(p);
  const bool stable = q.map_class == MapClass::stable && q.from_hunting_state.flange_contact_fraction == 0.0;
  std::vector<std::optional<RealisationRun>> in_lanes;
  if (stable && realisations_use_lanes(p, speed, o, count)) {
    RealisationQueue queue(p, speed, o, first, count);
    lanes::run_simulation_queue_in_lanes(queue, lanes::max_lanes);
    in_lanes = queue.take_runs();
  }
  for (std::uint64_t k = 0; stable && k < count; ++k) {
    Parameters pr = p;
    pr.irregularity.realisation = first + k;
    const RealisationRun run = !in_lanes.empty() ? *in_lanes[k]
                               : vehicle         ? run_vehicle_on_realisation(pr, speed, o)
                                                 : run_on_realisation(pr, speed, o);
    if (run.stopped) return MapPoint{};
    ++rec.realisations_run;
    if (run.YQ > rec.YQ_2m || k == 0) rec.binding = first + k;
    rec.YQ_2m = std::max(rec.YQ_2m, run.YQ);
    rec.SumY_2m = std::max(rec.SumY_2m, run.SumY);
    rec.max_unloading = std::max(rec.max_unloading, run.max_unloading);
    rec.lift = rec.lift || run.lift;
    rec.derailed = rec.derailed || run.derailed;
    if (violates(run, sumy, track_model)) {
      rec.binding = first + k;
      break;
    }
  }
  // the safety criteria on the statistics of the realisations; the ideal track's peaks no
  // longer judge (docs/model.md §28.8)
  if (rec.derailed) q.map_class = MapClass::derailed;
  q.flag_YQ = rec.YQ_2m > yq_limit;
  q.flag_SumY = rec.SumY_2m > sumy;
  q.flag_lift = q.flag_lift || rec.lift;
  if (track_model) {
    q.max_unloading = std::max(q.max_unloading, rec.max_unloading);
    q.flag_unloading = q.max_unloading > unloading_limit;
  }
  q.admissible = q.map_class == MapClass::stable && !q.flag_YQ && !q.flag_SumY && !q.flag_lift && !q.flag_unloading &&
                 q.from_hunting_state.flange_contact_fraction == 0.0;
  return q;
}

}  // namespace wheelset::sweeps
