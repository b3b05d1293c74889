// The GPE tolerance over every phase of every wheel of a bogie or a car (docs/model.md §29.10).
#include "wheelset/sweeps/vehicle_tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "wheelset/analysis/vehicle_simulation.hpp"
#include "wheelset/model/vehicle/system.hpp"
#include "wheelset/sweeps/gpe_bisection.hpp"
#include "wheelset/sweeps/point_pool.hpp"
#include "wheelset/sweeps/point_searches_in_lanes.hpp"
#include "wheelset/sweeps/vehicle_points.hpp"

namespace wheelset::sweeps {

std::vector<std::string> vehicle_output_names(int n_wheelsets) {
  std::vector<std::string> names;
  for (int i = 0; i < n_wheelsets; ++i)
    for (const char* o : {".y", ".YQ_L", ".YQ_R", ".SumY", ".N_L", ".N_R"}) names.push_back(wheelset_name(i) + o);
  return names;
}

namespace {

constexpr int samples_per_period = 32;
constexpr int outputs_per_wheelset = 6;  // y, YQ_L, YQ_R, SumY, N_L, N_R

// Column j of the responses: output o's phasor per metre of wheel j's GPE (docs/model.md §29.10).
std::optional<std::vector<std::complex<double>>> response_to_wheel(const Parameters& p, double speed, const MapOptions& o,
                                                                   double probe_gpe, int periods, int j) {
  const int n = wheelset_count(p.vehicle.vehicle);
  const Parameters q = with_wheel_phases(p, 0.0, std::vector<double>(std::size_t(2 * n), 0.0));
  WheelsetGpe g = wheelset_gpe(q, j / 2);
  (j % 2 == 0 ? g.e_L : g.e_R) = probe_gpe;
  std::optional<std::vector<std::complex<double>>> a = output_fundamentals(with_wheelset_gpe(q, j / 2, g), speed, o, periods);
  if (a)
    for (std::complex<double>& c : *a) c /= probe_gpe;
  return a;
}

bool stopped(const MapOptions& o) { return o.attractor.stop != nullptr && o.attractor.stop->load(); }

VehiclePhaseLimit phase_limit_of(const WheelPhases& w, const BisectedLimit& g) {
  return VehiclePhaseLimit{w, g.e_lim, g.next_gpe, g.limited_by, g.points};
}

// The candidates' bisections (vehicle_phase_limit's, bit for bit) in the vehicle's SIMD lanes
// (sweeps/point_searches_in_lanes.hpp): on `threads` threads, thread t searching the
// candidates t, t + threads, ... side by side in its lanes; each writes its own slot.
void candidate_limits_in_lanes(const Parameters& p, double speed, const std::vector<WheelPhases>& candidates,
                               const ToleranceOptions& o, std::vector<VehiclePhaseLimit>& limits) {
  const std::size_t blocks = std::min<std::size_t>(std::size_t(std::max(o.point.threads, 1)), candidates.size());
  run_point_pool(blocks, int(blocks), o.point.attractor.stop, [&](std::size_t t) {
    std::vector<std::size_t> index;
    for (std::size_t c = t; c < candidates.size(); c += blocks) index.push_back(c);
    std::vector<GpeBisection> searches(index.size(), GpeBisection(o.gpe_max, o.gpe_resolution));
    run_vehicle_point_searches_in_lanes(index.size(), [&](std::size_t k, const MapPoint* last) -> std::optional<PointTrial> {
      // a stopped point (its class not computed) ends the search: the caller returns nothing
      if (last != nullptr && last->map_class == MapClass::not_computed) return std::nullopt;
      if (last != nullptr) searches[k].record(*last);
      const std::optional<double> e = searches[k].trial();
      if (!e) return std::nullopt;
      const WheelPhases& w = candidates[index[k]];
      return PointTrial{with_wheel_phases(p, *e, w.phase, w.loaded), speed};
    }, o.point);
    for (std::size_t k = 0; k < index.size(); ++k) limits[index[k]] = phase_limit_of(candidates[index[k]], searches[k].limit());
    return true;
  });
}

}  // namespace

std::optional<std::vector<std::complex<double>>> output_fundamentals(const Parameters& p, double speed, const MapOptions& o,
                                                                     int periods) {
  const int n = wheelset_count(p.vehicle.vehicle);
  RunSpec spec;
  spec.parameters = p;
  // the responses to the unbalance alone, on the ideal track: the track's forcing adds to
  // them (to first order) whatever the wheels' phases, and its own part at Omega would
  // bias the phasors (docs/model.md §29.10, §29.12)
  spec.parameters.irregularity = IrregularitySettings{};
  spec.speed = speed;
  spec.integrator = o.attractor.flow;
  spec.derail_limit = o.attractor.derail_limit;
  const double T = rotation_period(make_model(spec.parameters, speed));
  const long settle_periods = std::max(1L, std::lround(std::ceil(o.attractor.settle / T - 1e-9)));
  spec.output_interval = T / samples_per_period;
  spec.duration = double(settle_periods + periods) * T;
  const long first = settle_periods * samples_per_period, end = first + long(periods) * samples_per_period;
  std::vector<std::complex<double>> a(std::size_t(outputs_per_wheelset * n), 0.0);
  long k = 0;
  const VehicleRunSummary r = simulate_vehicle(spec, [&](double, const Eigen::VectorXd& x, const std::vector<Outputs>& out) {
    if (k >= first && k < end) {
      // exp(-i Omega t_k) with Omega t_k = 2 pi k / 32 exactly
      const double angle = -2.0 * std::numbers::pi * double(k % samples_per_period) / samples_per_period;
      const std::complex<double> w = std::polar(2.0 / double(end - first), angle);
      for (int i = 0; i < n; ++i) {
        const Outputs& u = out[std::size_t(i)];
        const double values[outputs_per_wheelset] = {x[6 * i + Y], u.YQ[0], u.YQ[1], u.SumY, u.N[0], u.N[1]};
        for (int c = 0; c < outputs_per_wheelset; ++c) a[std::size_t(outputs_per_wheelset * i + c)] += values[c] * w;
      }
    }
    ++k;
  }, [&](double) { return o.attractor.stop == nullptr || !o.attractor.stop->load(std::memory_order_relaxed); });
  if (r.status != RunStatus::Completed || k < end) return std::nullopt;
  return a;
}

Parameters with_wheel_phases(const Parameters& p0, double e, const std::vector<double>& phase,
                             const std::vector<bool>& loaded) {
  Parameters p = p0;
  auto e_of = [&](int j) { return loaded.empty() || loaded[std::size_t(j)] ? e : 0.0; };
  for (int i = 0; i < wheelset_count(p0.vehicle.vehicle); ++i) {
    const double left = phase[std::size_t(2 * i)], right = phase[std::size_t(2 * i + 1)];
    p = with_wheelset_gpe(p, i, WheelsetGpe{e_of(2 * i), e_of(2 * i + 1), right - left, left});
  }
  return p;
}

SingleWheelResponses single_wheel_responses(const Parameters& p, double speed, const MapOptions& o, double probe_gpe,
                                            int periods) {
  const int n = wheelset_count(p.vehicle.vehicle);
  SingleWheelResponses r;
  r.speed = speed;
  r.outputs = vehicle_output_names(n);
  r.response.assign(r.outputs.size(), std::vector<std::complex<double>>(std::size_t(2 * n)));
  for (int j = 0; j < 2 * n; ++j) {
    const auto column = response_to_wheel(p, speed, o, probe_gpe, periods, j);
    if (!column) {
      r.settled = false;
      continue;
    }
    for (std::size_t q = 0; q < r.outputs.size(); ++q) r.response[q][std::size_t(j)] = (*column)[q];
  }
  return r;
}

std::vector<WheelPhases> worst_phase_candidates(const SingleWheelResponses& r) {
  std::vector<WheelPhases> out;
  for (std::size_t q = 0; q < r.outputs.size(); ++q) {
    const std::vector<std::complex<double>>& a = r.response[q];
    WheelPhases w;
    w.aligned_output = r.outputs[q];
    // Re(sum_j A_j exp(i phi_j) exp(i Omega t)) peaks at sum_j |A_j| when every A_j exp(i phi_j)
    // has one argument: phi_j = -arg A_j, shifted so that wheel 0's phase is 0
    const double shift = std::arg(a[0]);
    for (const std::complex<double>& aj : a) {
      w.phase.push_back(std::remainder(shift - std::arg(aj), 2.0 * std::numbers::pi));
      w.amplitude_per_gpe += std::abs(aj);
    }
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<WheelPhases> same_phase_candidates(int n_wheelsets, int beta_points) {
  std::vector<WheelPhases> out;
  for (int k = 0; k < beta_points; ++k) {
    const double beta = beta_points > 1 ? k * std::numbers::pi / (beta_points - 1) : 0.0;
    WheelPhases w;
    w.aligned_output = "same_beta_" + std::to_string(k);
    for (int i = 0; i < n_wheelsets; ++i) w.phase.insert(w.phase.end(), {0.0, beta});
    out.push_back(w);
    // the vertices with one wheelset alone unbalanced, at this phase between its wheels
    for (int i = 0; i < n_wheelsets; ++i) {
      WheelPhases alone = w;
      alone.aligned_output = wheelset_name(i) + "_alone_beta_" + std::to_string(k);
      alone.loaded.assign(std::size_t(2 * n_wheelsets), false);
      alone.loaded[std::size_t(2 * i)] = alone.loaded[std::size_t(2 * i + 1)] = true;
      out.push_back(std::move(alone));
    }
  }
  // the vertices with one wheel alone unbalanced (its phase only shifts the time origin)
  for (int j = 0; j < 2 * n_wheelsets; ++j) {
    WheelPhases alone;
    alone.aligned_output = wheelset_name(j / 2) + (j % 2 == 0 ? "_L" : "_R") + "_alone";
    alone.phase.assign(std::size_t(2 * n_wheelsets), 0.0);
    alone.loaded.assign(std::size_t(2 * n_wheelsets), false);
    alone.loaded[std::size_t(j)] = true;
    out.push_back(std::move(alone));
  }
  return out;
}

VehiclePhaseLimit vehicle_phase_limit(const Parameters& p, double speed, const WheelPhases& w, const ToleranceOptions& o) {
  GpeBisection b(o.gpe_max, o.gpe_resolution);
  for (std::optional<double> e = b.trial(); e && (b.points() == 0 || !stopped(o.point)); e = b.trial())
    b.record(assess_point(with_wheel_phases(p, *e, w.phase, w.loaded), speed, o.point));
  return phase_limit_of(w, b.limit());
}

std::vector<VehicleToleranceResult> vehicle_gpe_tolerance(const Parameters& p, const ToleranceOptions& o, double probe_gpe,
                                                          const PointProgress& progress) {
  const int n = wheelset_count(p.vehicle.vehicle);
  std::vector<VehicleToleranceResult> results;
  std::size_t done_speeds = 0;
  for (double v : o.speeds) {
    VehicleToleranceResult r;
    r.speed = v;
    const std::vector<double> zero_phase(std::size_t(2 * n), 0.0);
    const Parameters centred = with_wheel_phases(p, 0.0, zero_phase);
    const bool lanes = vehicle_points_use_lanes(centred, v, o.point);
    const MapPoint zero = lanes ? assess_vehicle_points_in_lanes({centred}, {v}, o.point)[0] : assess_point(centred, v, o.point);
    r.points = 1;
    if (stopped(o.point)) return {};
    r.any = zero.admissible;
    if (!zero.admissible) {
      r.limited_by = limiting_criterion(zero);
      results.push_back(std::move(r));
      continue;
    }
    // the single-wheel responses, one run per wheel, then the candidates' bisections
    std::vector<std::optional<std::vector<std::complex<double>>>> columns(std::size_t(2 * n));
    run_point_pool(columns.size(), o.point.threads, o.point.attractor.stop, [&](std::size_t j) {
      columns[j] = response_to_wheel(p, v, o.point, probe_gpe, 8, int(j));
      return true;
    });
    if (stopped(o.point)) return {};
    SingleWheelResponses resp;
    resp.speed = v;
    resp.outputs = vehicle_output_names(n);
    resp.response.assign(resp.outputs.size(), std::vector<std::complex<double>>(std::size_t(2 * n)));
    for (std::size_t j = 0; j < columns.size(); ++j)
      for (std::size_t q = 0; q < resp.outputs.size(); ++q)
        resp.response[q][j] = columns[j] ? (*columns[j])[q] : std::complex<double>(0.0);
    std::vector<WheelPhases> candidates = worst_phase_candidates(resp);
    for (WheelPhases& w : same_phase_candidates(n, o.beta_points)) candidates.push_back(std::move(w));
    r.candidates.resize(candidates.size());
    if (lanes)
      candidate_limits_in_lanes(p, v, candidates, o, r.candidates);
    else
      run_point_pool(candidates.size(), o.point.threads, o.point.attractor.stop, [&](std::size_t c) {
        r.candidates[c] = vehicle_phase_limit(p, v, candidates[c], o);
        return true;
      });
    if (stopped(o.point)) return {};
    const auto worst = std::min_element(r.candidates.begin(), r.candidates.end(),
                                        [](const VehiclePhaseLimit& a, const VehiclePhaseLimit& b) { return a.e_lim < b.e_lim; });
    r.e_tol = worst->e_lim;
    r.next_gpe = worst->next_gpe;
    r.limited_by = worst->limited_by;
    r.worst = worst->phases;
    for (const VehiclePhaseLimit& l : r.candidates) r.points += l.points;
    results.push_back(std::move(r));
    if (progress) progress(++done_speeds, o.speeds.size());
  }
  return results;
}

}  // namespace wheelset::sweeps
