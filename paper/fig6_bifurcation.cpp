// Stage 3 of the paper's study, Fig. 6: bifurcation sweeps up from rest and down from a
// hunting state, without GPE and with fig6_gpe, and v_cr(e), v_lim(e) of that GPE
// (docs/model.md §10). Writes fig6_bifurcation/{e0,gpe}/ in the format of `wheelset bifurcation`.
#include <algorithm>
#include <cmath>

#include "paper/stages.hpp"
#include "wheelset/analysis/bifurcation.hpp"
#include "wheelset/results/bifurcation_csv.hpp"
#include "wheelset/results/branch_csv.hpp"
#include "wheelset/results/poincare_csv.hpp"

namespace wheelset::paper {

namespace {

// The same files as `wheelset bifurcation` writes (docs/stability.md).
void write_sweep(const fs::path& dir, const Parameters& p, const std::vector<SweepPoint>& all,
                 const ContinuationResult* cont, const AttractorOptions& ao, const std::vector<results::SpeedMark>& marks) {
  const bool forced = p.e_L != 0.0 || p.e_R != 0.0;
  results::write_bifurcation_csv((dir / "bifurcation.csv").string(), all, forced);
  results::write_sweep_sections_csv((dir / "poincare.csv").string(), all, forced);
  if (cont && !cont->branch.empty()) results::write_branch_csv((dir / "branch.csv").string(), cont->branch);
  results::SweepSummary summary;
  summary.source = "wheelset paper";
  summary.name = forced ? "paper-fig6-gpe" : "paper-fig6-e0";
  summary.forced = forced;
  summary.settle = ao.settle;
  summary.window = ao.window;
  summary.parameters = p;
  summary.marks = marks;
  results::write_sweep_summary_json((dir / "summary.json").string(), summary);
}

// Lowest speed of a down sweep that still hunts: the sweep's estimate of v_lim.
double lowest_hunting(const std::vector<SweepPoint>& pts) {
  double v = nan;
  for (const SweepPoint& sp : pts)
    if (sp.attractor.hunting && !sp.attractor.derailed) v = std::isfinite(v) ? std::min(v, sp.speed) : sp.speed;
  return v;
}

}  // namespace

bool run_fig6_bifurcation(Context& c, const LinearStage& lin, BifurcationStage& r) {
  const bool quick = c.quick;
  const double v_cr0 = lin.v_cr0;
  c.progress(3, "Fig. 6 bifurcation diagrams", 0.0);
  const fs::path d_bif = c.out / dir_bifurcation;
  fresh_dir(d_bif);
  AttractorOptions ao;
  if (quick) ao.settle = 1.0, ao.window = 0.5;
  else ao.settle = 3.0, ao.window = 1.5;
  ao.stop = c.options.stop;
  // up to 1.3 v_cr: with a GPE, v_cr(e) and v_lim(e) may lie above v_cr of e = 0
  r.sweep = linspace(0.6 * v_cr0, 1.3 * v_cr0, quick ? 15 : 71);
  const Parameters p6 = with_gpe(c.p0, fig6_gpe, map_beta);
  // the ramp must start on a hunting motion: with a GPE it may need a higher speed than e = 0
  RampResult ramp6;
  for (double f : {1.1, 1.2, 1.3}) {
    ramp6 = ramp_down(p6, f * v_cr0, lin.ramp);
    if (ramp6.found) break;
  }
  const ForcedCriticalSpeed fc6 =
      forced_critical_speed(p6, 10.0, 1.3 * v_cr0, quick ? 12 : 30, quick ? 0.5 : 0.05, lin.shooting);
  r.v_cr6 = fc6.found ? fc6.v_cr : nan;
  r.v_lim6 = ramp6.found ? ramp6.v_lim : nan;
  std::size_t done = 0;
  const std::size_t total = 4 * r.sweep.size();
  auto sweep_progress = [&](std::size_t) { c.progress(3, "Fig. 6 bifurcation sweeps", double(++done) / double(total)); };
  double sweep_vlim[2] = {nan, nan};
  for (int k = 0; k < 2; ++k) {
    const Parameters& p = k == 0 ? c.p0 : p6;
    const fs::path d = d_bif / (k == 0 ? "e0" : "gpe");
    fresh_dir(d);
    auto up = speed_sweep(p, r.sweep, false, rest_state(), ao, sweep_progress);
    std::vector<double> rev(r.sweep.rbegin(), r.sweep.rend());
    auto down = speed_sweep(p, rev, true, hunting_state(p), ao, sweep_progress);
    if (c.stop_requested()) return false;
    sweep_vlim[k] = lowest_hunting(down);
    std::vector<SweepPoint> all = up;
    all.insert(all.end(), down.begin(), down.end());
    std::vector<results::SpeedMark> m;
    if (k == 0) {
      m = speed_marks(v_cr0, lin.v_lim0, "v_cr", "v_lim");
    } else {
      if (std::isfinite(r.v_cr6)) m.push_back({r.v_cr6, "v_cr(e) = " + g(r.v_cr6, 5) + " m/s"});
      if (std::isfinite(r.v_lim6)) m.push_back({r.v_lim6, "v_lim(e) = " + g(r.v_lim6, 5) + " m/s"});
    }
    write_sweep(d, p, all, k == 0 ? &lin.cont0 : nullptr, ao, m);
  }
  c.numbers["fig6"] = {{"gpe", fig6_gpe},
                       {"beta", map_beta},
                       {"v_cr_e0", v_cr0},
                       {"v_lim_e0", jnum(lin.v_lim0)},
                       {"v_cr_gpe", jnum(r.v_cr6)},
                       {"v_cr_gpe_found", fc6.found},
                       {"v_lim_gpe_ramp", jnum(r.v_lim6)},
                       {"v_lim_e0_ramp", lin.ramp0.found ? json(lin.ramp0.v_lim) : json(nullptr)},
                       {"lowest_hunting_speed_down_sweep_e0", jnum(sweep_vlim[0])},
                       {"lowest_hunting_speed_down_sweep_gpe", jnum(sweep_vlim[1])},
                       {"sweep_from", r.sweep.front()},
                       {"sweep_to", r.sweep.back()},
                       {"sweep_points", r.sweep.size()}};
  return true;
}

}  // namespace wheelset::paper
