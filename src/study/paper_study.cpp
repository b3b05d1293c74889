#include "wheelset/study/paper_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <thread>

#include <nlohmann/json.hpp>

#include "wheelset/analysis/bifurcation.hpp"
#include "wheelset/analysis/continuation.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/analysis/psd.hpp"
#include "wheelset/analysis/shooting.hpp"
#include "wheelset/analysis/simulation.hpp"
#include "wheelset/analysis/speed_ramp.hpp"
#include "wheelset/analysis/stability_map.hpp"
#include "wheelset/results/atomic_file.hpp"
#include "wheelset/results/bifurcation_csv.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/eigen_csv.hpp"
#include "wheelset/results/json_file.hpp"
#include "wheelset/results/map_csv.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/results/poincare_csv.hpp"
#include "wheelset/results/sweep_summary_json.hpp"
#include "wheelset/figures/plot_dir.hpp"
#include "wheelset/figures/report_html.hpp"
#include "wheelset/results/summary_json.hpp"
#include "wheelset/results/timeseries_csv.hpp"
#include "wheelset/wear/profile_analysis.hpp"
#include "wheelset/study/wear_run.hpp"
#include "wheelset/config/scenario.hpp"

namespace wheelset {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double deg = std::numbers::pi / 180.0;

// The study's fixed choices (docs/figures.md explains them).
constexpr double map_beta = 45.0 * deg;     // Fig. 5: the paper does not state beta; the Fig. 8 case
constexpr double fig6_gpe = 1.0e-3;         // Fig. 6 "with GPE" [m], beta = 45 deg
constexpr double fig7_gpe = 0.2e-3;         // Fig. 7 "with GPE" [m], beta = 45 deg (the Fig. 8 case)
constexpr double psd_speed = 25.0;          // [m/s]

std::string g(double v, int digits = 4) {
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

using io::parameters_json;

void write_json(const fs::path& path, const json& j) { io::write_json_file(path.string(), j); }

void fresh_dir(const fs::path& d) {
  std::error_code ec;
  fs::remove_all(d, ec);
  io::prepare_output_directory(d.string());
}

// ------------------------------------------------------------------ result writers
// The same files as the stability, map and bifurcation commands write, so that
// `wheelset plot` (io/plot_dir.hpp) and users read them alike (docs/stability.md).

void write_root_locus(const fs::path& dir, const Parameters& p, const std::vector<double>& speeds,
                      const LinearCriticalSpeed& lin, const ContinuationResult& cont) {
  io::write_eigen_csv((dir / "eigen.csv").string(), root_locus(p, speeds));
  if (!cont.branch.empty()) io::write_branch_csv((dir / "branch.csv").string(), cont.branch);
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", "wheelset paper"}, {"name", "paper-linear-e0"}};
  j["v_cr"] = lin.found ? json(lin.v_cr) : json(nullptr);
  j["hunting_frequency_hz"] = lin.found ? json(lin.frequency_hz) : json(nullptr);
  j["continuation"] = {{"criticality", cont.criticality}, {"v_lim", cont.v_lim}, {"message", cont.message}};
  j["parameters"] = parameters_json(without_eccentricity(p));
  write_json(dir / "summary.json", j);
}

void write_map(const fs::path& dir, const Parameters& p, const MapOptions& mo, const std::vector<MapPoint>& map,
               const std::vector<GpeLimit>& limits, const std::vector<io::SpeedMark>& marks) {
  io::write_map_csv((dir / "map.csv").string(), map);
  io::write_gpe_limit_csv((dir / "gpe_limit.csv").string(), limits);
  io::write_map_summary_json((dir / "summary.json").string(),
                             {"wheelset paper", "paper-fig5-map", {}, mo, sumy_limit(p), std::nullopt, std::nullopt, marks});
}

void write_sweep(const fs::path& dir, const Parameters& p, const std::vector<SweepPoint>& all,
                 const ContinuationResult* cont, const AttractorOptions& ao, const std::vector<io::SpeedMark>& marks) {
  const bool forced = p.e_L != 0.0 || p.e_R != 0.0;
  io::write_bifurcation_csv((dir / "bifurcation.csv").string(), all, forced);
  io::write_sweep_sections_csv((dir / "poincare.csv").string(), all, forced);
  if (cont && !cont->branch.empty()) io::write_branch_csv((dir / "branch.csv").string(), cont->branch);
  io::write_sweep_summary_json((dir / "summary.json").string(),
                               {"wheelset paper", forced ? "paper-fig6-gpe" : "paper-fig6-e0", {}, forced, ao.settle,
                                ao.window, std::nullopt, p, marks});
}

// One `wheelset run` equivalent into dir; returns the lateral acceleration samples at t >= t_from.
std::vector<double> run_into(const fs::path& dir, const Scenario& s, double t_from, double& fs_hz, RunSummary& r) {
  io::TimeseriesWriter writer((dir / "timeseries.csv").string());
  std::vector<double> a;
  r = simulate(s, [&](double t, const State& x, const Outputs& o) {
    writer.write(t, x, o);
    if (t >= t_from - 1e-12) a.push_back(o.yddot);
  });
  writer.commit();
  io::write_file_atomically((dir / "summary.json").string(), io::summary_json(s, r));
  fs_hz = 1.0 / s.output_interval;
  return a;
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / double(v.size()));
}

std::string wear_scenario(const std::string& name, const std::string& description, double e, double beta_deg,
                          const std::string& distance, const std::string& interval, bool quick) {
  std::string t;
  t += "# Written by `wheelset paper` (docs/figures.md): " + description + "\n";
  t += "[scenario]\nname = \"" + name + "\"\ndescription = \"" + description + "\"\n\n";
  t += "[parameters]\ne_L = \"" + g(e * 1e3, 6) + " mm\"\ne_R = \"" + g(e * 1e3, 6) + " mm\"\nbeta = \"" +
       g(beta_deg, 6) + " deg\"\n\n";
  t += "[run]\nspeed = \"25 m/s\"\n\n";
  t += std::string("[integrator]\nmethod = \"dopri5\"\nrtol = ") + (quick ? "1e-8" : "1e-9") + "\natol = " +
       (quick ? "1e-12" : "1e-13") + "\n\n";
  t += "[wear]\ndistance = \"" + distance + "\"\nmax_depth_per_step = \"" + (quick ? "2 um" : "1 um") +
       "\"\nn_rev = 5\nsettle_revolutions = 60\nresettle_revolutions = 10\noutput_interval = \"" + interval + "\"\n";
  return t;
}

wear::WearRunReport wear_into(const fs::path& dir, const std::string& scenario_text, const std::atomic<bool>* stop) {
  io::prepare_output_directory(dir.string());
  const std::string path = (dir / "scenario.toml").string();
  io::write_file_atomically(path, scenario_text);
  wear::WearRunOptions wo;
  wo.scenario = path;
  wo.out_dir = dir.string();
  if (stop != nullptr) wo.progress = [stop](double, double) { return !stop->load(std::memory_order_relaxed); };
  return wear::run_wear(wo);
}

// Dominant circumferential order of a per-segment quantity (largest DFT amplitude, n >= 1)
// and its relative modulation (max - min)/mean.
struct Periodicity {
  int order = 0;
  double amplitude = 0.0;   // of that order [unit of w]
  double modulation = 0.0;  // (max - min)/mean [-]
};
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

struct Claim {
  std::string id, quantity, paper, model, verdict, why;
};

}  // namespace

PaperStudyResult run_paper_study(const PaperStudyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool quick = o.quick;
  const fs::path out(o.out_dir);
  io::prepare_output_directory(out.string());
  io::find_gnuplot();  // fail before hours of work, not after
  const int stages = 7;
  auto progress = [&](int stage, const std::string& name, double f) {
    if (o.progress) o.progress(stage, stages, name, f);
  };
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  json timings = json::object();
  const Parameters p0;  // MODEL.md section 2 defaults, e = 0
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  json numbers;
  std::vector<Claim> claims;
  // stop: the stages before `stage` are written; this one's partial results are not
  const bool can_stop = o.stop != nullptr;
  auto stop_requested = [&] { return can_stop && o.stop->load(std::memory_order_relaxed); };
  auto interrupted_in = [&](int stage, const std::string& name) {
    json j;
    j["wheelset_version"] = WHEELSET_VERSION;
    j["study"] = quick ? "quick" : "full";
    j["status"] = "interrupted";
    j["interrupted"] = {{"stages_done", stage - 1}, {"stages", stages}, {"stage", name}};
    j["numbers"] = numbers;
    timings["total"] = elapsed();
    j["timings_s"] = timings;
    write_json(out / "study.json", j);
    PaperStudyResult r;
    r.study_json = (out / "study.json").string();
    r.interrupted = true;
    r.stages_done = stage - 1;
    r.stopped_in = name;
    r.wall_time_s = elapsed();
    return r;
  };
  const char* stage_name[stages + 1] = {"",
                                        "linear stability",
                                        "Fig. 5 stability map",
                                        "Fig. 6 bifurcation diagrams",
                                        "Fig. 7 runs",
                                        "Fig. 8 frictional work",
                                        "Fig. 9 wear",
                                        "figures and report"};

  // ---------------------------------------------------------------- 1. linear stability, e = 0
  progress(1, "linear stability and continuation (e = 0)", 0.0);
  double ts = elapsed();
  const fs::path d_lin = out / "stability";
  fresh_dir(d_lin);
  const LinearCriticalSpeed lin0 = linear_critical_speed(p0, 1.0, 1000.0, 400, 1e-4);
  if (!lin0.found) throw std::runtime_error("paper: no linear critical speed of the e = 0 wheelset below 1000 m/s");
  const double v_cr0 = lin0.v_cr;
  ContinuationOptions co;
  co.v_max = 1.3 * v_cr0;
  if (quick) co.max_points = 120;
  co.stop = o.stop;
  const ContinuationResult cont0 = continue_hunting_cycle(p0, lin0, co);
  RampOptions ro;
  ro.tol = quick ? 0.5 : 0.05;
  if (quick) ro.attractor.settle = 1.0, ro.attractor.window = 0.5, ro.start_settle = 3.0;
  ro.attractor.stop = o.stop;
  const RampResult ramp0 = ramp_down(p0, 1.1 * v_cr0, ro);
  if (stop_requested()) return interrupted_in(1, stage_name[1]);
  const double v_lim0 = cont0.ok || !cont0.branch.empty() ? cont0.v_lim : (ramp0.found ? ramp0.v_lim : nan);
  write_root_locus(d_lin, p0, linspace(5.0, 1.25 * v_cr0, quick ? 40 : 120), lin0, cont0);
  numbers["v_cr_e0"] = v_cr0;
  numbers["hunting_frequency_hz_e0"] = lin0.frequency_hz;
  numbers["hopf_criticality_e0"] = cont0.criticality;
  numbers["v_lim_e0_continuation"] = jnum(cont0.v_lim);
  numbers["v_lim_e0_ramp"] = ramp0.found ? json(ramp0.v_lim) : json(nullptr);
  // v_cr(e) of the forced response for GPEs 0-3 mm (Floquet, MODEL.md section 10)
  const std::vector<double> e_list = quick ? std::vector<double>{0.3e-3, 1e-3, 3e-3}
                                           : std::vector<double>{0.1e-3, 0.3e-3, 0.5e-3, 1e-3, 1.5e-3, 2e-3, 2.5e-3, 3e-3};
  json vcr_e = json::array();
  double vcr_e_min = nan, vcr_e_max = nan;
  int vcr_e_found = 0;
  ShootingOptions so;
  if (quick) so.flow.rtol = 1e-9;
  for (std::size_t i = 0; i < e_list.size(); ++i) {
    progress(1, "forced response v_cr(e), e = " + g(e_list[i] * 1e3) + " mm", double(i) / double(e_list.size()));
    if (stop_requested()) return interrupted_in(1, stage_name[1]);
    const ForcedCriticalSpeed fc =
        forced_critical_speed(with_gpe(p0, e_list[i], map_beta), 10.0, 1.3 * v_cr0, quick ? 12 : 30, quick ? 0.5 : 0.05, so);
    vcr_e.push_back({{"gpe", e_list[i]}, {"found", fc.found}, {"v_cr", fc.found ? json(fc.v_cr) : json(nullptr)},
                     {"unstable_at_range_start", fc.unstable_at_v_lo}});
    if (fc.found) {
      ++vcr_e_found;
      vcr_e_min = std::isfinite(vcr_e_min) ? std::min(vcr_e_min, fc.v_cr) : fc.v_cr;
      vcr_e_max = std::isfinite(vcr_e_max) ? std::max(vcr_e_max, fc.v_cr) : fc.v_cr;
    }
  }
  numbers["v_cr_forced"] = {{"beta", map_beta}, {"search_range", {10.0, 1.3 * v_cr0}}, {"points", vcr_e}};
  timings["linear_stability"] = elapsed() - ts;

  // ---------------------------------------------------------------- 2. Fig. 5: stability map
  if (stop_requested()) return interrupted_in(2, stage_name[2]);
  progress(2, "Fig. 5 stability map", 0.0);
  ts = elapsed();
  const fs::path d_map = out / "fig5_map";
  fresh_dir(d_map);
  MapOptions mo;
  mo.speeds = linspace(psd_speed, 1.3 * v_cr0, quick ? 12 : 60);
  mo.gpes = linspace(0.0, 3e-3, quick ? 7 : 31);
  mo.beta = map_beta;
  mo.threads = threads;
  if (quick) mo.attractor.settle = 1.0, mo.attractor.window = 0.5;
  else mo.attractor.settle = 3.0, mo.attractor.window = 1.5;
  mo.attractor.stop = o.stop;
  std::mutex mtx;
  const auto map = stability_map(with_gpe(p0, 0.0, map_beta), mo, [&](std::size_t done, std::size_t total) {
    std::lock_guard<std::mutex> lock(mtx);
    progress(2, "Fig. 5 stability map (" + std::to_string(done) + "/" + std::to_string(total) + " points)",
             double(done) / double(total));
  });
  if (stop_requested()) return interrupted_in(2, stage_name[2]);
  const auto limits = gpe_limits(map, mo);
  std::vector<io::SpeedMark> marks = {{v_cr0, "v_cr (e = 0) = " + g(v_cr0, 5) + " m/s"}};
  if (std::isfinite(v_lim0) && std::abs(v_lim0 - v_cr0) > 0.5)
    marks.push_back({v_lim0, "v_lim (e = 0) = " + g(v_lim0, 5) + " m/s"});
  write_map(d_map, p0, mo, map, limits, marks);
  // GPE limit at 25 m/s (the first speed of the grid) and its minimum below v_cr
  double e_lim_25 = nan, e_lim_min = nan, e_lim_min_speed = nan;
  std::string e_lim_25_by;
  for (const GpeLimit& l : limits) {
    const double e = l.any ? l.gpe_limit : 0.0;
    if (std::abs(l.speed - psd_speed) < 1e-9) e_lim_25 = e, e_lim_25_by = l.limited_by;
    if (l.speed < v_cr0 && (!std::isfinite(e_lim_min) || e < e_lim_min)) e_lim_min = e, e_lim_min_speed = l.speed;
  }
  std::map<std::string, int> class_count;
  for (const MapPoint& q : map) ++class_count[q.cls];
  numbers["map"] = {{"beta", map_beta},
                    {"speed_from", mo.speeds.front()},
                    {"speed_to", mo.speeds.back()},
                    {"speeds", mo.speeds.size()},
                    {"gpes", mo.gpes.size()},
                    {"gpe_step", mo.gpes.size() > 1 ? mo.gpes[1] - mo.gpes[0] : 0.0},
                    {"gpe_limit_at_25", jnum(e_lim_25)},
                    {"gpe_limit_at_25_limited_by", e_lim_25_by},
                    {"gpe_limit_min_below_v_cr", jnum(e_lim_min)},
                    {"gpe_limit_min_speed", jnum(e_lim_min_speed)},
                    {"classes", class_count}};
  timings["fig5_map"] = elapsed() - ts;

  // ---------------------------------------------------------------- 3. Fig. 6: bifurcation with and without GPE
  if (stop_requested()) return interrupted_in(3, stage_name[3]);
  progress(3, "Fig. 6 bifurcation diagrams", 0.0);
  ts = elapsed();
  const fs::path d_bif = out / "fig6_bifurcation";
  fresh_dir(d_bif);
  AttractorOptions ao;
  if (quick) ao.settle = 1.0, ao.window = 0.5;
  else ao.settle = 3.0, ao.window = 1.5;
  ao.stop = o.stop;
  // up to 1.3 v_cr: with a GPE, v_cr(e) and v_lim(e) may lie above v_cr of e = 0
  const std::vector<double> sweep = linspace(0.6 * v_cr0, 1.3 * v_cr0, quick ? 15 : 71);
  const Parameters p6 = with_gpe(p0, fig6_gpe, map_beta);
  // the ramp must start on a hunting motion: with a GPE it may need a higher speed than e = 0
  RampResult ramp6;
  for (double f : {1.1, 1.2, 1.3}) {
    ramp6 = ramp_down(p6, f * v_cr0, ro);
    if (ramp6.found) break;
  }
  ShootingOptions so6 = so;
  const ForcedCriticalSpeed fc6 = forced_critical_speed(p6, 10.0, 1.3 * v_cr0, quick ? 12 : 30, quick ? 0.5 : 0.05, so6);
  const double v_cr6 = fc6.found ? fc6.v_cr : nan;
  const double v_lim6 = ramp6.found ? ramp6.v_lim : nan;
  std::size_t done = 0;
  const std::size_t total = 4 * sweep.size();
  auto sweep_progress = [&](std::size_t) { progress(3, "Fig. 6 bifurcation sweeps", double(++done) / double(total)); };
  // lowest speed of a down sweep that still hunts: the sweep's estimate of v_lim
  auto lowest_hunting = [](const std::vector<SweepPoint>& pts) {
    double v = nan;
    for (const SweepPoint& sp : pts)
      if (sp.attractor.hunting && !sp.attractor.derailed) v = std::isfinite(v) ? std::min(v, sp.speed) : sp.speed;
    return v;
  };
  double sweep_vlim[2] = {nan, nan};
  for (int k = 0; k < 2; ++k) {
    const Parameters& p = k == 0 ? p0 : p6;
    const fs::path d = d_bif / (k == 0 ? "e0" : "gpe");
    fresh_dir(d);
    auto up = speed_sweep(p, sweep, false, rest_state(), ao, sweep_progress);
    std::vector<double> rev(sweep.rbegin(), sweep.rend());
    auto down = speed_sweep(p, rev, true, hunting_state(p), ao, sweep_progress);
    if (stop_requested()) return interrupted_in(3, stage_name[3]);
    sweep_vlim[k] = lowest_hunting(down);
    std::vector<SweepPoint> all = up;
    all.insert(all.end(), down.begin(), down.end());
    std::vector<io::SpeedMark> m;
    if (k == 0) {
      m.push_back({v_cr0, "v_cr = " + g(v_cr0, 5) + " m/s"});
      if (std::isfinite(v_lim0) && std::abs(v_lim0 - v_cr0) > 0.5)
        m.push_back({v_lim0, "v_lim = " + g(v_lim0, 5) + " m/s"});
    } else {
      if (std::isfinite(v_cr6)) m.push_back({v_cr6, "v_cr(e) = " + g(v_cr6, 5) + " m/s"});
      if (std::isfinite(v_lim6)) m.push_back({v_lim6, "v_lim(e) = " + g(v_lim6, 5) + " m/s"});
    }
    write_sweep(d, p, all, k == 0 ? &cont0 : nullptr, ao, m);
  }
  numbers["fig6"] = {{"gpe", fig6_gpe},
                     {"beta", map_beta},
                     {"v_cr_e0", v_cr0},
                     {"v_lim_e0", jnum(v_lim0)},
                     {"v_cr_gpe", jnum(v_cr6)},
                     {"v_cr_gpe_found", fc6.found},
                     {"v_lim_gpe_ramp", jnum(v_lim6)},
                     {"v_lim_e0_ramp", ramp0.found ? json(ramp0.v_lim) : json(nullptr)},
                     {"lowest_hunting_speed_down_sweep_e0", jnum(sweep_vlim[0])},
                     {"lowest_hunting_speed_down_sweep_gpe", jnum(sweep_vlim[1])},
                     {"sweep_from", sweep.front()},
                     {"sweep_to", sweep.back()},
                     {"sweep_points", sweep.size()}};
  timings["fig6_bifurcation"] = elapsed() - ts;

  // ---------------------------------------------------------------- 4. Fig. 7: PSD at 25 m/s
  if (stop_requested()) return interrupted_in(4, stage_name[4]);
  progress(4, "Fig. 7 runs at 25 m/s", 0.0);
  ts = elapsed();
  const fs::path d_psd = out / "fig7_psd";
  fresh_dir(d_psd);
  const double duration = quick ? 12.0 : 42.0, t_from = 2.0;
  std::vector<double> acc[2];
  double fs_hz = 1000.0;
  RunSummary rs[2];
  for (int k = 0; k < 2; ++k) {
    Scenario s = default_scenario();
    s.name = k == 0 ? "paper-fig7-e0" : "paper-fig7-gpe";
    s.description = k == 0 ? "v = 25 m/s, e = 0" : "v = 25 m/s, e_L = e_R = 0.2 mm, beta = 45 deg";
    s.parameters = k == 0 ? p0 : with_gpe(p0, fig7_gpe, map_beta);
    s.speed = psd_speed;
    s.duration = duration;
    s.output_interval = 1e-3;
    validate(s);
    const fs::path d = d_psd / (k == 0 ? "e0" : "gpe");
    fresh_dir(d);
    acc[k] = run_into(d, s, t_from, fs_hz, rs[k]);
    if (stop_requested()) return interrupted_in(4, stage_name[4]);
    progress(4, "Fig. 7 runs at 25 m/s", 0.5 * (k + 1));
  }
  WelchOptions wo;
  wo.fs = fs_hz;
  wo.nperseg = quick ? 2048 : 8192;
  const Spectrum sp0 = welch_psd(acc[0], wo), sp1 = welch_psd(acc[1], wo);
  const double rms0 = rms(acc[0]), rms1 = rms(acc[1]);
  const double f_rot = psd_speed / p0.r0 / (2 * std::numbers::pi);
  numbers["fig7"] = {{"gpe", fig7_gpe},
                     {"beta", map_beta},
                     {"speed", psd_speed},
                     {"duration", duration},
                     {"from", t_from},
                     {"rms_lateral_acceleration_e0", rms0},
                     {"rms_lateral_acceleration_gpe", rms1},
                     {"peak_frequency_e0_hz", peak_frequency(sp0)},
                     {"peak_frequency_gpe_hz", peak_frequency(sp1)},
                     {"rotation_frequency_hz", f_rot},
                     {"status_e0", to_string(rs[0].status)},
                     {"status_gpe", to_string(rs[1].status)}};
  timings["fig7_psd"] = elapsed() - ts;

  // ---------------------------------------------------------------- 5. Fig. 8: frictional work
  if (stop_requested()) return interrupted_in(5, stage_name[5]);
  progress(5, "Fig. 8 frictional work per segment", 0.0);
  ts = elapsed();
  const fs::path d_work = out / "fig8_work";
  fresh_dir(d_work);
  const wear::WearRunReport w8 =
      wear_into(d_work, wear_scenario("paper-fig8", "v = 25 m/s, e_L = e_R = 0.2 mm, beta = 45 deg", 0.2e-3, 45.0,
                                      "1000 km", "1000 km", quick), o.stop);
  if (w8.interrupted) return interrupted_in(5, stage_name[5]);
  const Periodicity per8 = periodicity(w8.state.first_work[0]);
  const Periodicity per8r = periodicity(w8.state.first_work[1]);
  double w8_total = 0.0;
  for (double x : w8.state.first_work[0]) w8_total += x;
  numbers["fig8"] = {{"status", wear::to_string(w8.status)},
                     {"segments", w8.state.first_work[0].size()},
                     {"work_per_rev_L", w8_total},
                     {"dominant_order_L", per8.order},
                     {"dominant_amplitude_L", per8.amplitude},
                     {"modulation_L", per8.modulation},
                     {"dominant_order_R", per8r.order},
                     {"modulation_R", per8r.modulation}};
  timings["fig8_work"] = elapsed() - ts;

  // ---------------------------------------------------------------- 6. Fig. 9: wear load and worn radius
  if (stop_requested()) return interrupted_in(6, stage_name[6]);
  progress(6, "Fig. 9 wear over 100000 km", 0.0);
  ts = elapsed();
  const fs::path d_wear = out / "fig9_wear";
  fresh_dir(d_wear);
  const wear::WearRunReport w9 =
      wear_into(d_wear, wear_scenario("paper-fig9", "v = 25 m/s, e_L = e_R = 0.4 mm, beta = 180 deg", 0.4e-3, 180.0,
                                      "100000 km", "10000 km", quick), o.stop);
  if (w9.interrupted) return interrupted_in(6, stage_name[6]);
  const wear::ProfileStats ps9 = wear::analyse_profile(w9.state.radius[0]);
  int dom = 1;
  for (int n = 1; n <= wear::harmonic_orders; ++n)
    if (ps9.amplitude[static_cast<std::size_t>(n)] > ps9.amplitude[static_cast<std::size_t>(dom)]) dom = n;
  double second = 0.0;
  for (int n = 1; n <= wear::harmonic_orders; ++n)
    if (n != dom) second = std::max(second, ps9.amplitude[static_cast<std::size_t>(n)]);
  double wl_first = 0.0, wl_last = 0.0;
  for (double x : w9.state.first_work[0]) wl_first += x;
  for (double x : w9.state.last_work[0]) wl_last += x;
  const Periodicity per9 = periodicity(w9.state.last_work[0]);
  numbers["fig9"] = {{"status", wear::to_string(w9.status)},
                     {"distance_km", w9.state.distance / 1000.0},
                     {"revolutions", w9.state.revolutions},
                     {"wear_steps", w9.state.step},
                     {"work_per_rev_first_L", wl_first},
                     {"work_per_rev_last_L", wl_last},
                     {"work_growth", wl_first > 0.0 ? wl_last / wl_first - 1.0 : 0.0},
                     {"last_work_dominant_order_L", per9.order},
                     {"last_work_modulation_L", per9.modulation},
                     {"oor_pp_L", ps9.oor_pp},
                     {"dominant_harmonic_L", dom},
                     {"dominant_amplitude_L", ps9.amplitude[static_cast<std::size_t>(dom)]},
                     {"next_largest_harmonic_L", second},
                     {"worn_mass_L", w9.state.worn_mass[0]}};
  timings["fig9_wear"] = elapsed() - ts;

  // ---------------------------------------------------------------- the paper's claims
  // v_lim with and without GPE by the same method (ramp-down) where both are found
  const double v_lim0_ramp = ramp0.found ? ramp0.v_lim : v_lim0;
  const double shift_vcr = v_cr6 - v_cr0, shift_vlim = v_lim6 - v_lim0_ramp;
  {
    std::string model = "e = 0: v_cr = " + g(v_cr0, 5) + " m/s (Hopf, hunting " + g(lin0.frequency_hz, 3) + " Hz). ";
    if (vcr_e_found > 0)
      model += "Forced response, beta = 45 deg: v_cr(e) = " + g(vcr_e_min, 4) + "-" + g(vcr_e_max, 4) + " m/s for " +
               std::to_string(vcr_e_found) + " of " + std::to_string(e_list.size()) + " GPEs in " +
               g(e_list.front() * 1e3, 2) + "-" + g(e_list.back() * 1e3, 2) + " mm";
    else
      model += "Forced response, beta = 45 deg: no Floquet multiplier leaves the unit circle below " +
               g(1.3 * v_cr0, 4) + " m/s for any GPE in " + g(e_list.front() * 1e3, 2) + "-" +
               g(e_list.back() * 1e3, 2) + " mm";
    if (vcr_e_found > 0 && vcr_e_found < static_cast<int>(e_list.size())) model += " (none found for the others)";
    model += ".";
    claims.push_back({"v_cr", "linear critical speed for GPE 0-3 mm", "44.2-52.7 m/s", model, "differs",
                      "MODEL.md section 9: the paper's Table 1 does not reproduce its own quoted critical speeds; with "
                      "G = 8.08e10 N/m^2 and the arms b0/d of section 7 the linear model gives about " +
                          g(v_cr0, 3) + " m/s. The model is not tuned to the quoted range."});
  }
  claims.push_back({"gpe_limit", "GPE limit", "0.3 mm (from operating experience at DSB and BKV)",
                    "largest admissible GPE (no instability, no flange contact, no safety flag) at 25 m/s: " +
                        g(e_lim_25 * 1e3, 3) + " mm (grid step " + g((mo.gpes[1] - mo.gpes[0]) * 1e3, 2) +
                        " mm, next limited by " + e_lim_25_by + "); smallest over the map below v_cr: " +
                        g(e_lim_min * 1e3, 3) + " mm at " + g(e_lim_min_speed, 4) + " m/s",
                    std::isfinite(e_lim_25) && std::abs(e_lim_25 - 0.3e-3) <= (mo.gpes[1] - mo.gpes[0]) ? "agrees"
                                                                                                   : "differs",
                    "The paper's 0.3 mm is a practical limit from operation, not a result of its model; the model's "
                    "limit follows from the criteria of MODEL.md section 10 at Table 1's parameters, with v_cr near " +
                        g(v_cr0, 3) + " m/s instead of about 50 m/s."});
  claims.push_back({"e_cr", "critical GPE e_cr strongly influences stability (Fig. 5)",
                    "a critical GPE e_cr above which the wheelset is unstable (value not stated)",
                    "map classes over " + std::to_string(map.size()) + " points: " +
                        [&] {
                          std::string s;
                          for (const auto& [k, v] : class_count) s += (s.empty() ? "" : ", ") + k + " " + std::to_string(v);
                          return s;
                        }() +
                        "; the GPE limit falls from " + g(e_lim_25 * 1e3, 3) + " mm at 25 m/s (" +
                        (e_lim_25_by == "grid_end" ? std::string("the end of the grid") : "limited by " + e_lim_25_by) +
                        ") to " + g(e_lim_min * 1e3, 3) + " mm at " + g(e_lim_min_speed, 4) + " m/s, below v_cr",
                    "not comparable", "The paper gives no number for e_cr; the map shows where each class holds."});
  claims.push_back({"v_cr_shift", "v_cr shifts to lower speed with GPE (Fig. 6)", "shifted backwards (value not stated)",
                    std::isfinite(shift_vcr)
                        ? "v_cr(e = " + g(fig6_gpe * 1e3, 2) + " mm) - v_cr(0) = " + g(shift_vcr, 3) + " m/s"
                        : "v_cr(e = " + g(fig6_gpe * 1e3, 2) + " mm): the forced response stays stable up to " +
                              g(1.3 * v_cr0, 4) + " m/s (no shift found)",
                    std::isfinite(shift_vcr) ? (shift_vcr < 0 ? "agrees" : "differs") : "differs",
                    "Direction and size of the shift as computed by Floquet analysis of the forced response (MODEL.md "
                    "section 10)."});
  claims.push_back({"v_lim_shift", "v_lim shifts to lower speed with GPE (Fig. 6)", "shifted backwards (value not stated)",
                    std::isfinite(shift_vlim) ? "v_lim(e = " + g(fig6_gpe * 1e3, 2) + " mm) - v_lim(0) = " +
                                                    g(shift_vlim, 3) + " m/s (ramp-down; v_lim(0) = " + g(v_lim0_ramp, 5) +
                                                    " m/s, v_lim(e) = " + g(v_lim6, 5) +
                                                    " m/s, " + cont0.criticality + " Hopf)"
                                              : "v_lim with GPE not found by the ramp-down",
                    std::isfinite(shift_vlim) ? (shift_vlim < 0 ? "agrees" : "differs") : "differs",
                    "v_lim by the ramp-down method of MODEL.md section 10."});
  {
    // the paper: "the unstable limit cycle will arise before the v_cr > v > v_lim region, as
    // well as instability can occur below v_cr" (with GPE)
    const bool below_e0 = cont0.criticality == "subcritical";
    const bool below_gpe = std::isfinite(v_lim6) && std::isfinite(v_cr6) && v_lim6 < v_cr6 - 0.5;
    std::string model = "e = 0: the Hopf bifurcation is " + cont0.criticality + " (v_lim = " + g(v_lim0, 5) +
                        " m/s, v_cr = " + g(v_cr0, 5) + " m/s). ";
    if (std::isfinite(v_lim6))
      model += "e = " + g(fig6_gpe * 1e3, 2) + " mm: hunting persists down to v_lim(e) = " + g(v_lim6, 5) + " m/s, " +
               (std::isfinite(v_cr6) ? "while the forced response loses stability at v_cr(e) = " + g(v_cr6, 5) +
                                           (v_lim6 < v_cr6 ? " m/s (coexistence band " + g(v_cr6 - v_lim6, 2) + " m/s)"
                                                           : std::string(" m/s, below v_lim(e): no coexistence band"))
                                     : std::string("while the forced response stays stable in the scanned range"));
    claims.push_back({"subcritical", "instability below v_cr (hunting coexisting with a stable response, v_lim < v < v_cr)",
                      "yes: an unstable limit cycle arises and instability can occur below v_cr", model,
                      below_e0 || below_gpe ? "agrees" : "differs",
                      below_gpe && !below_e0
                          ? "Without GPE the Hopf point is supercritical (no coexistence); with GPE the hunting cycle "
                            "coexists with the stable forced response between v_lim(e) and v_cr(e), as the paper says, "
                            "in a narrow band near " + g(v_lim6, 3) + " m/s rather than near 50 m/s (MODEL.md section 9)."
                          : "Continuation of the hunting cycle and ramp-down (docs/stability.md); with Table 1's "
                            "parameters the flange clearance (9.1 mm) lies beyond the small-amplitude cycle, and the "
                            "creep saturation alone does not turn the branch back (MODEL.md section 9)."});
  }
  claims.push_back({"psd", "GPE raises the lateral acceleration at 25 m/s (Fig. 7)", "higher lateral acceleration with GPE",
                    "RMS lateral acceleration from t = 2 s: " + g(rms0, 3) + " m/s^2 without, " + g(rms1, 3) +
                        " m/s^2 with e = 0.2 mm, beta = 45 deg; PSD peak " + g(peak_frequency(sp1), 4) +
                        " Hz (rotation " + g(f_rot, 4) + " Hz)",
                    rms1 > rms0 ? "agrees" : "differs",
                    "Without GPE the centred wheelset at 25 m/s (far below v_cr) comes to rest; the GPE forces it at the "
                    "rotation frequency."});
  claims.push_back({"periodic_load", "periodic wear load around the circumference (Fig. 8)",
                    "periodic frictional power over 60 segments",
                    "frictional work per revolution varies around the wheel with dominant order " +
                        std::to_string(per8.order) + " (left), (max-min)/mean = " + g(per8.modulation, 3),
                    per8.modulation > 0.05 ? "agrees" : "differs", "Frictional work per segment, MODEL.md section 8."});
  claims.push_back({"wear_growth", "wear load increases with revolutions for e = 0.4 mm > e_cr (Fig. 9a)",
                    "increasing wear load",
                    "frictional work per revolution (left wheel) " + g(wl_first, 4) + " J at the first step, " +
                        g(wl_last, 4) + " J after " + g(w9.state.distance / 1000.0, 6) + " km (" +
                        g((wl_first > 0 ? wl_last / wl_first - 1.0 : 0.0) * 100.0, 3) + " %)",
                    wl_last > wl_first ? "agrees" : "differs",
                    "The worn profile feeds back through the rolling radius term of the creepage (MODEL.md section 3)."});
  claims.push_back({"egg", "'egg' form of the worn wheel (Fig. 9b)", "egg-shaped circumference",
                    "after " + g(w9.state.distance / 1000.0, 6) + " km the dominant harmonic of the left wheel is order " +
                        std::to_string(dom) + " (" + g(ps9.amplitude[static_cast<std::size_t>(dom)] * 1e6, 3) +
                        " um; next largest " + g(second * 1e6, 3) + " um), out-of-roundness " + g(ps9.oor_pp * 1e6, 3) +
                        " um peak to peak",
                    dom == 2 ? "agrees" : "differs",
                    "Order 2 (ovality) is the egg form; harmonics from the segment radii (docs/wear.md)."});

  // ---------------------------------------------------------------- 7. figures and report
  if (stop_requested()) return interrupted_in(7, stage_name[7]);
  progress(7, "figures and report", 0.0);
  ts = elapsed();
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["study"] = quick ? "quick" : "full";
  j["status"] = "complete";
  j["threads"] = threads;
  j["parameters"] = parameters_json(p0);
  j["choices"] = {{"map_beta_deg", map_beta / deg},
                  {"fig6_gpe_mm", fig6_gpe * 1e3},
                  {"fig7_gpe_mm", fig7_gpe * 1e3},
                  {"note", "the paper does not state beta for Figs. 5-7 nor the GPE of Figs. 6-7; docs/figures.md"}};
  j["numbers"] = numbers;
  json jc = json::array();
  for (const Claim& c : claims)
    jc.push_back({{"id", c.id}, {"quantity", c.quantity}, {"paper", c.paper}, {"model", c.model},
                  {"verdict", c.verdict}, {"why", c.why}});
  j["claims"] = jc;

  // figures: every result directory, then the two comparisons
  io::PlotOptions po;
  int n_fig = 0;
  std::vector<std::string> errors, notes;
  {
    const std::vector<fs::path> dirs = {d_lin, d_map, d_bif / "e0", d_bif / "gpe", d_psd / "e0", d_psd / "gpe", d_work, d_wear};
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      progress(7, "figures: " + fs::relative(dirs[i], out).string(), double(i) / double(dirs.size() + 1));
      po.recursive = false;
      const io::PlotResult r = io::plot_directory(dirs[i].string(), po);
      n_fig += static_cast<int>(r.figures.size());
      errors.insert(errors.end(), r.errors.begin(), r.errors.end());
      notes.insert(notes.end(), r.notes.begin(), r.notes.end());
    }
  }
  const fs::path d_fig = out / "figures";
  fresh_dir(d_fig);
  try {
    // Fig. 6: both diagrams, one panel each
    std::vector<std::string> files;
    io::Figure f6{"fig6_bifurcation", "bifurcation", "Fig. 6: bifurcation diagrams without and with GPE", "", {}, 1000, 1100};
    for (int k = 0; k < 2; ++k) {
      bool br = false;
      const std::string prefix = k == 0 ? "fig6_e0" : "fig6_gpe";
      for (const io::FigureData& d :
           io::bifurcation_figure_data((d_bif / (k == 0 ? "e0" : "gpe")).string(), prefix, br)) {
        io::write_figure_data(d_fig.string(), d);
        files.push_back(d.file);
      }
      io::FigurePanel p;
      p.title = k == 0 ? "without GPE (e = 0)" : "with GPE: " + io::scenario_label(nan, fig6_gpe, fig6_gpe, map_beta);
      p.x = {"speed v [m/s]", false, sweep.front(), sweep.back()};
      p.y = {"lateral displacement y [mm]"};
      p.settings.push_back("set key top left opaque box");
      if (k == 0) {
        p.settings.push_back(io::vertical_marker(v_cr0, "v_cr = " + g(v_cr0, 5) + " m/s"));
        if (std::isfinite(v_lim0) && std::abs(v_lim0 - v_cr0) > 0.5)
          p.settings.push_back(io::vertical_marker(v_lim0, "v_lim = " + g(v_lim0, 5) + " m/s"));
      } else {
        if (std::isfinite(v_cr6)) p.settings.push_back(io::vertical_marker(v_cr6, "v_cr(e) = " + g(v_cr6, 5) + " m/s"));
        if (std::isfinite(v_lim6)) p.settings.push_back(io::vertical_marker(v_lim6, "v_lim(e) = " + g(v_lim6, 5) + " m/s"));
      }
      io::add_bifurcation_series(p, prefix, "", br);
      f6.panels.push_back(p);
    }
    f6.caption = "Bifurcation diagrams over speed without GPE (top) and with e_L = e_R = " + g(fig6_gpe * 1e3, 2) +
                 " mm, beta = 45 deg (bottom): max |y| after a sweep up from rest (filled) and down from a hunting "
                 "state (open), Poincare section points (dots) and, for e = 0, the continued limit cycle (stable "
                 "solid, unstable dashed). Dashed verticals: v_cr and v_lim of each case.";
    io::render_and_record(f6, files, d_fig.string(), true);
    ++n_fig;
  } catch (const std::exception& e) {
    errors.push_back(std::string("fig6_bifurcation: ") + e.what());
  }
  try {
    io::FigureData d{"fig7_psd.csv",
                     {"Welch PSD of the lateral acceleration at 25 m/s from t = 2 s (Hann, 50 % overlap, density)",
                      "without GPE: fig7_psd/e0, with GPE (0.2 mm, beta 45 deg): fig7_psd/gpe"},
                     {"frequency_Hz", "psd_e0", "psd_gpe"}, {}};
    for (std::size_t i = 1; i < sp0.frequency.size(); ++i)
      d.rows.push_back({sp0.frequency[i], sp0.density[i] > 0 ? sp0.density[i] : nan, sp1.density[i] > 0 ? sp1.density[i] : nan});
    io::write_figure_data(d_fig.string(), d);
    io::Figure f7{"fig7_psd", "psd", "Fig. 7: PSD of the lateral acceleration, v = 25 m/s, with and without GPE", "", {}, 1000, 650};
    io::FigurePanel p;
    p.x = {"frequency [Hz]", false, 0.0, 100.0};
    p.y = {"PSD of lateral acceleration [(m/s^2)^2/Hz]", true};
    p.settings.push_back(io::vertical_marker(f_rot, "wheel rotation " + g(f_rot, 4) + " Hz"));
    p.series.push_back({"fig7_psd.csv", "\"frequency_Hz\":\"psd_e0\"", "lines lw 1.5 lc rgb '#1f77b4'", "without GPE (e = 0)"});
    p.series.push_back({"fig7_psd.csv", "\"frequency_Hz\":\"psd_gpe\"", "lines lw 1.5 lc rgb '#ff7f0e'",
                        "with GPE: e_L = e_R = 0.2 mm, beta = 45 deg"});
    f7.panels.push_back(p);
    f7.caption = "Power spectral density of the lateral acceleration at 25 m/s from t = 2 s, without GPE (blue) and "
                 "with e_L = e_R = 0.2 mm, beta = 45 deg (orange); RMS " + g(rms0, 3) + " and " + g(rms1, 3) +
                 " m/s^2. The GPE forces the wheelset at the rotation frequency and its harmonics.";
    io::render_and_record(f7, {"fig7_psd.csv"}, d_fig.string(), true);
    ++n_fig;
  } catch (const std::exception& e) {
    errors.push_back(std::string("fig7_psd: ") + e.what());
  }
  j["figure_errors"] = errors;
  j["figure_notes"] = notes;
  timings["figures"] = elapsed() - ts;
  timings["total"] = elapsed();
  j["timings_s"] = timings;
  const fs::path study = out / "study.json";
  write_json(study, j);
  io::write_report_html(out.string());
  progress(7, "figures and report", 1.0);
  PaperStudyResult r;
  r.study_json = study.string();
  r.report = (out / "report.html").string();
  r.figures = n_fig;
  r.figure_errors = static_cast<int>(errors.size());
  r.wall_time_s = elapsed();
  return r;
}

}  // namespace wheelset
