#pragma once
// The CSV files of a wear run (docs/wear.md; docs/model.md §8):
//   wear_history.csv       one row per wear step: step, distance_km [km], revolutions,
//                          worn_mass_L/R [kg], mean_radius_L/R [m], oor_pp_L/R [m],
//                          H1_L..H8_L, H1_R..H8_R (harmonic amplitudes [m]),
//                          step_revolutions, work_per_rev_L/R [J], max_dr_per_rev [m]
//   profile_snapshots.csv  distance_km [km], segment, sigma_deg [deg], R_L, R_R [m]
//   profiles.csv           the final profile: segment, sigma_deg [deg], R_L, R_R [m]
//   frictional_work.csv    segment, sigma_deg [deg], W_L, W_R [J/rev], step, distance_km [km]
//                          (the first wear step, then the last one)
// History and snapshot rows are appended to a log during the run (wear checkpointing),
// so their rows are built here as text and the files written from that text at the end.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "wheelset/results/table.hpp"
#include "wheelset/wear/profile_analysis.hpp"
#include "wheelset/wear/wear_loop.hpp"

namespace wheelset::results {

const std::string& wear_history_header();
std::string wear_history_row(const wear::WearState& st);  // one line with its line break
void write_wear_history_csv(const std::string& path, std::string_view rows);

struct WearHistoryRow {
  long long step = 0;
  double distance_km = 0.0, revolutions = 0.0;
  std::array<double, 2> worn_mass{}, mean_radius{}, oor_pp{};               // L, R
  std::array<std::array<double, wear::harmonic_orders>, 2> harmonic{};      // [side][order - 1]
  double step_revolutions = 0.0;
  std::array<double, 2> work_per_rev{};
  double max_dr_per_rev = 0.0;
};
std::vector<WearHistoryRow> read_wear_history_csv(const std::string& path);
// A run kept in memory instead of a log (docs/python.md): the row of a state as values, the
// rows' text that write_wear_history_csv takes, and the rows as the file's table.
WearHistoryRow wear_history_values(const wear::WearState& st);
std::string wear_history_text(const std::vector<WearHistoryRow>& history);
Table wear_history_table(const std::vector<WearHistoryRow>& history);

// The snapshot of the profiles at distance [m], one line per segment.
std::string profile_snapshot_rows(const wear::WearState& st, double distance);
void write_profile_snapshots_csv(const std::string& path, std::string_view rows);

struct ProfileRow {
  double distance_km = 0.0;  // snapshots only
  long long segment = 0;
  double sigma_deg = 0.0, R_L = 0.0, R_R = 0.0;
};
std::vector<ProfileRow> read_profile_snapshots_csv(const std::string& path);
// The same for the snapshots: the rows of profile_snapshot_rows as values, their text, their table.
std::vector<ProfileRow> profile_snapshot_values(const wear::WearState& st, double distance);
std::string profile_snapshot_text(const std::vector<ProfileRow>& rows);
Table profile_snapshots_table(const std::vector<ProfileRow>& rows);

void write_profiles_csv(const std::string& path, const wear::WearState& st);
Table profiles_table(const wear::WearState& st);  // the file's rows in memory (table.hpp)
std::vector<ProfileRow> read_profiles_csv(const std::string& path);

void write_frictional_work_csv(const std::string& path, const wear::WearState& st);
Table frictional_work_table(const wear::WearState& st);
struct FrictionalWorkRow {
  long long segment = 0;
  double sigma_deg = 0.0, W_L = 0.0, W_R = 0.0;
  long long step = 0;
  double distance_km = 0.0;
};
std::vector<FrictionalWorkRow> read_frictional_work_csv(const std::string& path);

}  // namespace wheelset::results
