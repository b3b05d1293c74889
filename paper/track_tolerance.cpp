// Part of the track model's stage (docs/model.md §21): the GPE tolerance over every mounting
// phase (docs/model.md §16.1) on the track model, at the speed where the wheel rotation
// meets the wheelset's bounce mode on the track (found from the vertical modes, §17.4) and
// at the speeds the rigid tolerance answers for. This is the study's first answer: the
// realistic model's limit, with the criterion that binds it. Writes track_model/tolerance/
// in the format of `wheelset tolerance`.
#include <algorithm>
#include <cmath>

#include "paper/stages.hpp"
#include "wheelset/analysis/vertical_modes.hpp"
#include "wheelset/results/tolerance_csv.hpp"
#include "wheelset/sweeps/guided_phase_limit.hpp"
#include "wheelset/results/unbalance.hpp"

namespace wheelset::paper {

namespace {

// The speed at which the first rotation harmonic meets the lowest vertical mode of p's
// track model, the wheelset bounce on the track (docs/model.md §17.4), and that mode's
// frequency [Hz]; NaN if none is met up to v_max.
std::pair<double, double> bounce_resonance(const Parameters& p, double v_max) {
  const VerticalModes m = vertical_modes(p, 1, v_max);
  for (const ModeCrossing& x : m.crossings)
    if (x.mode == 0 && x.harmonic == 1) return {x.speed, m.modes[0].frequency_hz};
  return {nan, m.modes.empty() ? nan : m.modes[0].frequency_hz};
}

}  // namespace

bool run_track_tolerance(Context& c, double v_max, TrackStage& r) {
  const fs::path d = c.out / dir_track / "tolerance";
  fresh_dir(d);
  Parameters p = with_gpe(c.p0, 0.0, map_beta);
  p.vertical.model = VerticalModel::Track;
  const auto [v_res, f_bounce] = bounce_resonance(p, v_max);
  r.resonance_speed = v_res, r.bounce_frequency = f_bounce;
  sweeps::ToleranceOptions& t = r.tolerance_options;
  // the rigid tolerance's search (paper/tolerance.cpp); the track limits lie near the
  // wheel unloading limit of §21.1, far below the rigid ones, so a lower end of the search
  // (3 mm as the rigid one) only adds bisection steps that every phase takes alike
  t = paper_tolerance_search(c);
  if (std::isfinite(v_res)) t.speeds.push_back(v_res);
  for (double v : tolerance_named_speeds) t.speeds.push_back(v);
  std::sort(t.speeds.begin(), t.speeds.end());
  // each phase's bisection steered by the linear unloading of §21.2: the same limits from
  // 2 or 3 points instead of 10 (docs/model.md §21.4)
  r.tolerance = sweeps::guided_gpe_tolerance(p, t, [&](std::size_t done, std::size_t total) {
    c.progress(track_stage, "track model tolerance (" + std::to_string(done) + "/" + std::to_string(total) + " searches)",
               0.5 + 0.5 * double(done) / double(total));
  });
  if (c.stop_requested() || r.tolerance.empty()) return false;
  results::write_tolerance_csv((d / "tolerance.csv").string(), r.tolerance, p.m_w);
  results::write_tolerance_phases_csv((d / "tolerance_phases.csv").string(), r.tolerance);
  results::write_tolerance_summary_json((d / "summary.json").string(),
                                        {"wheelset paper", "paper-track-tolerance", {}, t, sweeps::sumy_limit(p),
                                         c.threads, r.tolerance, p.m_w});
  json allowable = json::array();
  const sweeps::ToleranceResult* smallest = nullptr;
  for (const sweeps::ToleranceResult& x : r.tolerance) {
    const double f_rot = x.speed / (2.0 * std::numbers::pi * p.r0);  // wheel rotation [Hz]
    allowable.push_back({{"speed", x.speed},
                         {"resonance", std::isfinite(v_res) && x.speed == v_res},
                         {"e_tol", x.any ? json(x.e_tol) : json(nullptr)},
                         {"unbalance_tol_g_m", x.any ? json(results::unbalance_g_m(x.e_tol, p.m_w)) : json(nullptr)},
                         {"worst_beta", x.worst_beta},
                         {"worst_case", to_string(x.worst_case)},
                         {"limited_by", to_string(x.limited_by)},
                         {"rotation_frequency_hz", f_rot},
                         {"rotation_over_bounce", jnum(f_rot / f_bounce)}});
    if (std::isfinite(v_res) && x.speed == v_res) r.resonance_e_tol = x.any ? x.e_tol : 0.0, r.resonance_rotation_hz = f_rot;
    if (smallest == nullptr || (x.any ? x.e_tol : 0.0) < (smallest->any ? smallest->e_tol : 0.0)) smallest = &x;
  }
  c.numbers["track_model"]["tolerance"] = {
      {"resonance_speed", jnum(v_res)},
      {"bounce_frequency_hz", jnum(f_bounce)},
      {"gpe_resolution", t.gpe_resolution},
      {"allowable", allowable},
      {"smallest", {{"speed", smallest->speed},
                    {"e_tol", smallest->any ? smallest->e_tol : 0.0},
                    {"unbalance_tol_g_m", results::unbalance_g_m(smallest->any ? smallest->e_tol : 0.0, p.m_w)},
                    {"limited_by", to_string(smallest->limited_by)}}}};
  r.smallest_speed = smallest->speed;
  r.smallest_e_tol = smallest->any ? smallest->e_tol : 0.0;
  r.smallest_by = smallest->limited_by;
  r.smallest_unbalance_g_m = results::unbalance_g_m(r.smallest_e_tol, p.m_w);
  return true;
}

}  // namespace wheelset::paper
