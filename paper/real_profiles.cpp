// A stage of the paper's study beyond the paper: the wheelset on real profiles, S1002 on
// UIC60 inclined 1:40 (gauge 1435 mm, flange-back distance 1360 mm; docs/model.md §26, §27),
// against the paper's cone of conicity 0.05. On the contact table of those profiles, each
// contact's own patch (§27.9) and the paper's other parameters (§2): the linear critical speed
// of the centred wheelset (§27.6), the GPE tolerance over every phase at the speeds the rigid
// tolerance answers for (§16.1, the rigid tolerance stage's search) and the frictional work per
// revolution of the Fig. 8 case (its first wear step, §27.6). The tolerance also at
// profiles_low_speed, on both geometries: below the profiles' nonlinear critical speed. The cone's numbers are those of
// the stages before (v_cr_e0, tolerance, fig8): the same searches on the other geometry.
// Sweeps on a table run on the scalar path (§27.6). Writes real_profiles/tolerance/ in the
// format of `wheelset tolerance`.
#include <cstddef>
#include <string>

#include "paper/stages.hpp"
#include "wheelset/input/scenario_contact_table.hpp"
#include "wheelset/results/tolerance_csv.hpp"
#include "wheelset/results/unbalance.hpp"
#include "wheelset/sweeps/point_pool.hpp"
#include "wheelset/wear/wear_loop.hpp"

namespace wheelset::paper {

namespace {

// The scenario of the profiles: the defaults of [geometry] (S1002, UIC60, 1:40, 1435 mm,
// 1360 mm, table step 0.05 mm) with the paper's parameters.
Scenario profiles_scenario(const Context& c) {
  Scenario s;
  s.source = "wheelset paper";
  s.parameters = c.p0;
  s.geometry.in_equations = true;
  return s;
}

// The first wear step of the Fig. 8 run on the table (as the contact-model stage's).
void work_on_profiles(const Context& c, const Parameters& p, RealProfilesStage& r) {
  Scenario s = paper_wear_scenario("paper-profiles", fig8_gpe, map_beta, 1000e3, 1000e3, c.quick);
  s.parameters.contact_table = p.contact_table;
  wear::WearState st = wear::initial_wear_state(s);
  wear::wear_step(s, st);
  r.work_status = st.status;
  if (st.status != wear::SimulationStatus::Ok) return;
  for (std::size_t j = 0; j < 2; ++j) {
    double total = 0.0;
    for (double w : st.first_work[j]) total += w;
    r.work_per_rev[j] = total;
  }
}

}  // namespace

bool run_real_profiles(Context& c, RealProfilesStage& r) {
  const int stage = real_profiles_stage;
  c.progress(stage, "real profiles", 0.0);
  const fs::path d = c.out / dir_real_profiles / "tolerance";
  fresh_dir(d);
  const Scenario s = profiles_scenario(c);
  Parameters p = c.p0;
  p.contact_table = input::scenario_contact_table(s);
  r.settings = s.geometry;
  // v_cr and the frictional work: two points of one pool, beside each other
  const std::size_t done = sweeps::run_point_pool(2, c.threads, c.options.stop, [&](std::size_t i) {
    if (i == 0) r.lin = linear_critical_speed(p, vcr_scan_from, vcr_scan_to, vcr_scan_points, vcr_tolerance);
    else work_on_profiles(c, p, r);
    return !c.stop_requested();
  });
  if (done < 2 || c.stop_requested()) return false;
  c.progress(stage, "real profiles: GPE tolerance", 0.3);
  sweeps::ToleranceOptions& t = r.search;
  t = paper_tolerance_search(c);
  t.speeds.assign(tolerance_named_speeds.begin(), tolerance_named_speeds.end());
  t.speeds.insert(t.speeds.begin(), profiles_low_speed);
  // the cone at that speed too: the tolerance stage answers at tolerance_named_speeds only
  sweeps::ToleranceOptions cone = t;
  cone.speeds = {profiles_low_speed};
  r.cone_low = sweeps::gpe_tolerance(c.p0, cone);
  if (c.stop_requested() || r.cone_low.empty()) return false;
  r.tolerance = sweeps::gpe_tolerance(p, t, [&](std::size_t n, std::size_t total) {
    c.progress(stage, "real profiles: GPE tolerance (" + std::to_string(n) + "/" + std::to_string(total) + " searches)",
               0.3 + 0.7 * double(n) / double(total));
  });
  if (c.stop_requested() || r.tolerance.empty()) return false;
  results::write_tolerance_csv((d / "tolerance.csv").string(), r.tolerance, p.m_w);
  results::write_tolerance_phases_csv((d / "tolerance_phases.csv").string(), r.tolerance);
  results::write_tolerance_summary_json((d / "summary.json").string(),
                                        {"wheelset paper", "paper-real-profiles", {}, t, sweeps::sumy_limit(p),
                                         c.threads, r.tolerance, p.m_w});
  const bool work_ok = r.work_status == wear::SimulationStatus::Ok;
  c.numbers["real_profiles"] = {
      {"wheel", s.geometry.wheel},
      {"rail", s.geometry.rail},
      {"inclination", s.geometry.inclination},
      {"gauge", s.geometry.gauge},
      {"flange_back_distance", s.geometry.flange_back_distance},
      {"table_step", s.geometry.table_step},
      {"patch", "each contact's Hertz patch (docs/model.md §27.9)"},
      {"units", "SI: m, m/s, Hz, J per revolution"},
      {"v_cr", r.lin.found ? json(r.lin.v_cr) : json(nullptr)},
      {"hunting_frequency_hz", r.lin.found ? json(r.lin.frequency_hz) : json(nullptr)},
      {"gpe_resolution", t.gpe_resolution},
      {"beta_points", t.beta_points},
      {"refine_levels", t.refine_levels},
      {"allowable", tolerance_allowable_json(r.tolerance, p.m_w)},
      {"cone_allowable", tolerance_allowable_json(r.cone_low, p.m_w)},
      {"work_status", wear::to_string(r.work_status)},
      {"work_per_rev_L", work_ok ? json(r.work_per_rev[0]) : json(nullptr)},
      {"work_per_rev_R", work_ok ? json(r.work_per_rev[1]) : json(nullptr)}};
  return true;
}

}  // namespace wheelset::paper
