// Stage 6 of the paper's study, Fig. 9: wear load and worn radius over 100000 km at the
// paper's speed, e = fig9_gpe, beta = 180 deg (docs/model.md §8). Writes fig9_wear/ in the
// format of `wheelset wear`.
#include <algorithm>

#include "paper/stages.hpp"
#include "wheelset/results/wear_csv.hpp"
#include "wheelset/wear/oor_growth.hpp"

namespace wheelset::paper {

namespace {

// OOR growth of the left wheel from the run's wear_history.csv.
json oor_growth_json(const fs::path& history) {
  std::vector<double> km, oor;
  for (const results::WearHistoryRow& h : results::read_wear_history_csv(history.string())) {
    km.push_back(h.distance_km);
    oor.push_back(h.oor_pp[0]);
  }
  const wear::OorGrowth o = wear::oor_growth(km, oor, oor_threshold);
  return {{"threshold", o.threshold},
          {"mean_rate_per_km", jnum(o.mean_rate)},
          {"last_rate_per_km", jnum(o.last_rate)},
          {"distance_to_threshold_km", jnum(o.distance_km)},
          {"threshold_reached_in_run", o.reached},
          {"note", "left wheel, peak-to-peak out-of-roundness of wear_history.csv; a stated threshold below "
                   "the reprofiling limit limit_oor (docs/model.md §15); beyond the run, the last interval's rate is "
                   "extrapolated"}};
}

}  // namespace

bool run_fig9_wear(Context& c, WearStage& r) {
  const Scenario s = paper_wear_scenario("paper-fig9", fig9_gpe, 180.0 * deg, 100000e3, 10000e3, c.quick);
  if (!run_wear_stage(c, 6, "Fig. 9 wear over 100000 km", dir_wear, s, r.run)) return false;
  const wear::WearState& st = r.run.state;
  r.profile = wear::analyse_profile(st.radius[0]);
  const auto& amp = r.profile.amplitude;
  for (int n = 1; n <= wear::harmonic_orders; ++n)
    if (amp[static_cast<std::size_t>(n)] > amp[static_cast<std::size_t>(r.dominant)]) r.dominant = n;
  for (int n = 1; n <= wear::harmonic_orders; ++n)
    if (n != r.dominant) r.second = std::max(r.second, amp[static_cast<std::size_t>(n)]);
  for (double x : st.first_work[0]) r.work_first += x;
  for (double x : st.last_work[0]) r.work_last += x;
  const Periodicity last = periodicity(st.last_work[0]);
  c.numbers["fig9"] = {{"status", wear::to_string(r.run.status)},
                       {"distance_km", st.distance / 1000.0},
                       {"revolutions", st.revolutions},
                       {"wear_steps", st.step},
                       {"work_per_rev_first_L", r.work_first},
                       {"work_per_rev_last_L", r.work_last},
                       {"work_growth", r.work_first > 0.0 ? r.work_last / r.work_first - 1.0 : 0.0},
                       {"last_work_dominant_order_L", last.order},
                       {"last_work_modulation_L", last.modulation},
                       {"oor_pp_L", r.profile.oor_pp},
                       {"dominant_harmonic_L", r.dominant},
                       {"dominant_amplitude_L", amp[static_cast<std::size_t>(r.dominant)]},
                       {"next_largest_harmonic_L", r.second},
                       {"worn_mass_L", st.worn_mass[0]},
                       {"oor_growth_L", oor_growth_json(c.out / dir_wear / "wear_history.csv")}};
  return true;
}

}  // namespace wheelset::paper
