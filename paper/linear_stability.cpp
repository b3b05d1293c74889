// Stage 1 of the paper's study: linear stability of the centred wheelset (e = 0), its
// hunting branch and v_lim, and v_cr(e) of the forced response for GPEs 0-3 mm
// (docs/model.md §10). Writes stability/ in the format of `wheelset stability`.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "paper/stages.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/eigen_csv.hpp"
#include "wheelset/results/stability_summary_json.hpp"

namespace wheelset::paper {

namespace {

// The same files as `wheelset stability --nonlinear` writes (docs/stability.md), by its writers.
void write_root_locus(const fs::path& dir, const Parameters& p, const std::vector<double>& speeds,
                      const LinearStage& r) {
  results::write_eigen_csv((dir / "eigen.csv").string(), root_locus(p, speeds));
  if (!r.cont0.branch.empty()) results::write_branch_csv((dir / "branch.csv").string(), r.cont0.branch);
  results::StabilitySummary s;
  s.source = "wheelset paper", s.name = "paper-linear-e0";
  s.linear = r.lin0;
  s.vcr_min = vcr_scan_from, s.vcr_max = vcr_scan_to, s.tolerance = vcr_tolerance;
  s.nonlinear = NonlinearCriticalSpeed{r.cont0, r.ramp0};
  s.speed_from = speeds.front(), s.speed_to = speeds.back(), s.speed_count = speeds.size();
  s.parameters = without_eccentricity(p);
  results::write_stability_summary_json((dir / "summary.json").string(), s);
}

// v_cr(e) of the forced response at beta = map_beta (Floquet, docs/model.md §10).
bool forced_critical_speeds(Context& c, LinearStage& r) {
  const bool quick = c.quick;
  r.e_list = quick ? std::vector<double>{0.3e-3, 1e-3, 3e-3}
                   : std::vector<double>{0.1e-3, 0.3e-3, 0.5e-3, 1e-3, 1.5e-3, 2e-3, 2.5e-3, 3e-3};
  json vcr_e = json::array();
  if (quick) r.shooting.flow.rtol = 1e-9;
  for (std::size_t i = 0; i < r.e_list.size(); ++i) {
    c.progress(1, "forced response v_cr(e), e = " + g(r.e_list[i] * 1e3) + " mm", double(i) / double(r.e_list.size()));
    if (c.stop_requested()) return false;
    const ForcedCriticalSpeed fc = forced_critical_speed(with_gpe(c.p0, r.e_list[i], map_beta), 10.0, 1.3 * r.v_cr0,
                                                         quick ? 12 : 30, quick ? 0.5 : 0.05, r.shooting);
    vcr_e.push_back({{"gpe", r.e_list[i]}, {"found", fc.found}, {"v_cr", fc.found ? json(fc.v_cr) : json(nullptr)},
                     {"unstable_at_range_start", fc.unstable_at_v_lo}});
    if (fc.found) {
      ++r.vcr_e_found;
      r.vcr_e_min = std::isfinite(r.vcr_e_min) ? std::min(r.vcr_e_min, fc.v_cr) : fc.v_cr;
      r.vcr_e_max = std::isfinite(r.vcr_e_max) ? std::max(r.vcr_e_max, fc.v_cr) : fc.v_cr;
    }
  }
  c.numbers["v_cr_forced"] = {{"beta", map_beta}, {"search_range", {10.0, 1.3 * r.v_cr0}}, {"points", vcr_e}};
  return true;
}

// The soft primary suspension (docs/stability.md §8): its Hopf point and hunting branch at
// e = 0, the study's second model column. Same scan and continuation as the default case.
void soft_suspension(Context& c, LinearStage& r) {
  c.progress(1, "linear stability and continuation, soft suspension (e = 0)", 0.0);
  Parameters p = c.p0;
  p.s_x = soft_s_x;
  p.s_y = soft_s_y;
  r.lin_soft = linear_critical_speed(p, vcr_scan_from, vcr_scan_to, vcr_scan_points, vcr_tolerance);
  json j = {{"s_x", soft_s_x}, {"s_y", soft_s_y}, {"v_cr", nullptr}};
  if (r.lin_soft.found) {
    ContinuationOptions co;
    co.v_max = 1.3 * r.lin_soft.v_cr;
    if (c.quick) co.max_points = 120;
    co.stop = c.options.stop;
    r.cont_soft = continue_hunting_cycle(p, r.lin_soft, co);
    j["v_cr"] = r.lin_soft.v_cr;
    j["hunting_frequency_hz"] = r.lin_soft.frequency_hz;
    j["hopf_criticality"] = to_string(r.cont_soft.criticality);
    j["v_lim_continuation"] = r.cont_soft.branch.empty() ? json(nullptr) : jnum(r.cont_soft.v_lim);
    j["fold_amplitude"] = r.cont_soft.fold_found ? jnum(r.cont_soft.fold_amplitude) : json(nullptr);
  }
  c.numbers["soft_suspension"] = j;
}

}  // namespace

bool run_linear_stability(Context& c, LinearStage& r) {
  const bool quick = c.quick;
  c.progress(1, "linear stability and continuation (e = 0)", 0.0);
  const fs::path d_lin = c.out / dir_linear;
  fresh_dir(d_lin);
  r.lin0 = linear_critical_speed(c.p0, vcr_scan_from, vcr_scan_to, vcr_scan_points, vcr_tolerance);
  if (!r.lin0.found) throw std::runtime_error("paper: no linear critical speed of the e = 0 wheelset below 1000 m/s");
  r.v_cr0 = r.lin0.v_cr;
  ContinuationOptions co;
  co.v_max = 1.3 * r.v_cr0;
  if (quick) co.max_points = 120;
  co.stop = c.options.stop;
  r.cont0 = continue_hunting_cycle(c.p0, r.lin0, co);
  r.ramp.tol = quick ? 0.5 : 0.05;
  if (quick) r.ramp.attractor.settle = 1.0, r.ramp.attractor.window = 0.5, r.ramp.start_settle = 3.0;
  r.ramp.attractor.stop = c.options.stop;
  r.ramp0 = ramp_down(c.p0, 1.1 * r.v_cr0, r.ramp);
  if (c.stop_requested()) return false;
  r.v_lim0 = r.cont0.ok || !r.cont0.branch.empty() ? r.cont0.v_lim : (r.ramp0.found ? r.ramp0.v_lim : nan);
  write_root_locus(d_lin, c.p0, linspace(5.0, 1.25 * r.v_cr0, quick ? 40 : 120), r);
  c.numbers["v_cr_e0"] = r.v_cr0;
  c.numbers["hunting_frequency_hz_e0"] = r.lin0.frequency_hz;
  c.numbers["hopf_criticality_e0"] = to_string(r.cont0.criticality);
  c.numbers["v_lim_e0_continuation"] = jnum(r.cont0.v_lim);
  c.numbers["v_lim_e0_ramp"] = r.ramp0.found ? json(r.ramp0.v_lim) : json(nullptr);
  soft_suspension(c, r);
  contact_law_comparison(c, r);
  if (c.stop_requested()) return false;
  return forced_critical_speeds(c, r);
}

}  // namespace wheelset::paper
