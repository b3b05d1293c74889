// Stage 4 of the paper's study, Fig. 7: runs at the paper's speed without GPE and with
// fig7_gpe, and the Welch PSD of their lateral acceleration (docs/model.md §10.5). Writes
// fig7_psd/{e0,gpe}/ in the format of `wheelset run`.
#include <algorithm>
#include <cmath>

#include "paper/stages.hpp"
#include "wheelset/analysis/simulation.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/summary_json.hpp"
#include "wheelset/results/timeseries_csv.hpp"

namespace wheelset::paper {

namespace {

// One `wheelset run` equivalent into dir; returns the lateral acceleration samples at t >= t_from.
std::vector<double> run_into(const fs::path& dir, const Scenario& s, double t_from, RunSummary& r) {
  results::TimeseriesWriter writer((dir / "timeseries.csv").string());
  std::vector<double> a;
  r = simulate(s, [&](double t, const State& x, const Outputs& o) {
    writer.write(t, x, o);
    if (t >= t_from - 1e-12) a.push_back(o.yddot);
  });
  writer.commit();
  io::write_file_atomically((dir / "summary.json").string(), results::summary_json(s, r));
  return a;
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / double(v.size()));
}

Scenario psd_scenario(const Context& c, int k, double duration) {
  Scenario s = default_scenario();
  s.name = k == 0 ? "paper-fig7-e0" : "paper-fig7-gpe";
  s.description = "v = " + g(paper_speed) + " m/s, " +
                  (k == 0 ? std::string("e = 0")
                          : "e_L = e_R = " + g(fig7_gpe * 1e3) + " mm, beta = " + g(map_beta / deg) + " deg");
  s.parameters = k == 0 ? c.p0 : with_gpe(c.p0, fig7_gpe, map_beta);
  s.speed = paper_speed;
  s.duration = duration;
  s.output_interval = 1e-3;
  validate(s);
  return s;
}

}  // namespace

bool run_fig7_psd(Context& c, PsdStage& r) {
  const std::string stage = "Fig. 7 runs at " + g(paper_speed) + " m/s";
  c.progress(4, stage, 0.0);
  const fs::path d_psd = c.out / dir_psd;
  fresh_dir(d_psd);
  const double duration = c.quick ? 12.0 : 42.0, t_from = 2.0;
  std::vector<double> acc[2];
  double fs_hz = 1000.0;
  RunSummary rs[2];
  for (int k = 0; k < 2; ++k) {
    const Scenario s = psd_scenario(c, k, duration);
    const fs::path d = d_psd / (k == 0 ? "e0" : "gpe");
    fresh_dir(d);
    acc[k] = run_into(d, s, t_from, rs[k]);
    fs_hz = 1.0 / s.output_interval;
    r.rtol = s.integrator.rtol;
    if (c.stop_requested()) return false;
    c.progress(4, stage, 0.5 * (k + 1));
  }
  WelchOptions wo;
  wo.fs = fs_hz;
  wo.nperseg = c.quick ? 2048 : 8192;
  r.sp0 = welch_psd(acc[0], wo);
  r.sp1 = welch_psd(acc[1], wo);
  r.rms0 = rms(acc[0]);
  r.rms1 = rms(acc[1]);
  r.f_rot = paper_speed / c.p0.r0 / (2 * std::numbers::pi);
  const double noise_rms = r.rtol * std::max(r.rms0, r.rms1);  // [m/s^2]
  r.noise_floor = noise_rms * noise_rms / (0.5 * fs_hz);
  c.numbers["fig7"] = {{"gpe", fig7_gpe},
                       {"beta", map_beta},
                       {"speed", paper_speed},
                       {"duration", duration},
                       {"from", t_from},
                       {"rms_lateral_acceleration_e0", r.rms0},
                       {"rms_lateral_acceleration_gpe", r.rms1},
                       {"peak_frequency_e0_hz", peak_frequency(r.sp0)},
                       {"peak_frequency_gpe_hz", peak_frequency(r.sp1)},
                       {"rotation_frequency_hz", r.f_rot},
                       {"psd_noise_floor", r.noise_floor},
                       {"status_e0", to_string(rs[0].status)},
                       {"status_gpe", to_string(rs[1].status)}};
  return true;
}

}  // namespace wheelset::paper
