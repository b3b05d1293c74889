#include "wheelset/results/wear_csv.hpp"

#include <numbers>

#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/csv.hpp"

namespace wheelset::results {

namespace {

constexpr double rad2deg = 180.0 / std::numbers::pi;
const char* side[2] = {"L", "R"};

std::vector<std::string> history_columns() {
  std::vector<std::string> c = {"step",          "distance_km",   "revolutions", "worn_mass_L", "worn_mass_R",
                                "mean_radius_L", "mean_radius_R", "oor_pp_L",    "oor_pp_R"};
  for (const char* s : side)
    for (int n = 1; n <= wear::harmonic_orders; ++n) {
      // built by append: `"H" + std::string` trips GCC 12's -Wrestrict false positive (GCC bug 105329)
      std::string name = "H";
      c.push_back(name.append(std::to_string(n)).append("_").append(s));
    }
  for (const char* n : {"step_revolutions", "work_per_rev_L", "work_per_rev_R", "max_dr_per_rev"}) c.emplace_back(n);
  return c;
}

const std::vector<std::string> snapshot_columns = {"distance_km", "segment", "sigma_deg", "R_L", "R_R"};
const std::vector<std::string> profile_columns = {"segment", "sigma_deg", "R_L", "R_R"};
const std::vector<std::string> work_columns = {"segment", "sigma_deg", "W_L", "W_R", "step", "distance_km"};

std::string with_line_break(const io::CsvRow& r) { return r.line() + "\n"; }

void work_rows(io::CsvWriter& w, const wear::WearState& st, bool first) {
  const auto& W = first ? st.first_work : st.last_work;
  const double d = first ? st.first_work_distance : st.last_work_distance;
  const long step = first ? 1 : st.step;
  const int n = static_cast<int>(W[0].size());
  io::CsvRow r;
  for (int k = 0; k < n; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    r.clear();
    r.integer(k).number(wear::segment_centre(k, n) * rad2deg).number(W[0][kk]).number(W[1][kk]);
    r.integer(step).number(d / 1000.0);
    w.write(r);
  }
}

std::vector<ProfileRow> read_profile_rows(const std::string& path, bool snapshots) {
  const io::CsvTable c = io::read_csv(path);
  const std::size_t kd = snapshots ? c.column("distance_km") : 0, ks = c.column("segment"),
                    kg = c.column("sigma_deg"), kl = c.column("R_L"), kr = c.column("R_R");
  std::vector<ProfileRow> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i)
    v[i] = {snapshots ? c.number(i, kd) : 0.0, c.integer(i, ks), c.number(i, kg), c.number(i, kl), c.number(i, kr)};
  return v;
}

}  // namespace

const std::string& wear_history_header() {
  static const std::string h = io::csv_header(history_columns());
  return h;
}

std::string wear_history_row(const wear::WearState& st) {
  const wear::ProfileStats a[2] = {wear::analyse_profile(st.radius[0]), wear::analyse_profile(st.radius[1])};
  io::CsvRow r;
  r.integer(st.step).number(st.distance / 1000.0);
  for (double v : {st.revolutions, st.worn_mass[0], st.worn_mass[1], a[0].mean, a[1].mean, a[0].oor_pp, a[1].oor_pp})
    r.number(v);
  for (int j = 0; j < 2; ++j)
    for (int h = 1; h <= wear::harmonic_orders; ++h) r.number(a[j].amplitude[static_cast<std::size_t>(h)]);
  double per_rev[2] = {0.0, 0.0};
  for (int j = 0; j < 2; ++j)
    for (double w : st.last_work[static_cast<std::size_t>(j)]) per_rev[j] += w;
  for (double v : {st.last_step_revolutions, per_rev[0], per_rev[1], st.last_max_dr}) r.number(v);
  return with_line_break(r);
}

void write_wear_history_csv(const std::string& path, std::string_view rows) {
  io::write_file_atomically(path, wear_history_header() + "\n" + std::string(rows));
}

std::vector<WearHistoryRow> read_wear_history_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(history_columns());
  std::vector<WearHistoryRow> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    WearHistoryRow& h = v[i];
    std::size_t j = 0;
    h.step = c.integer(i, k[j++]);
    auto num = [&] { return c.number(i, k[j++]); };
    h.distance_km = num(), h.revolutions = num();
    h.worn_mass = {num(), num()};
    h.mean_radius = {num(), num()};
    h.oor_pp = {num(), num()};
    for (auto& side_harmonics : h.harmonic)
      for (double& a : side_harmonics) a = num();
    h.step_revolutions = num();
    h.work_per_rev = {num(), num()};
    h.max_dr_per_rev = num();
  }
  return v;
}

std::string profile_snapshot_rows(const wear::WearState& st, double distance) {
  std::string o;
  const int n = static_cast<int>(st.radius[0].size());
  io::CsvRow r;
  for (int k = 0; k < n; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    r.clear();
    r.number(distance / 1000.0).integer(k).number(wear::segment_centre(k, n) * rad2deg);
    r.number(st.radius[0][kk]).number(st.radius[1][kk]);
    o += with_line_break(r);
  }
  return o;
}

void write_profile_snapshots_csv(const std::string& path, std::string_view rows) {
  io::write_file_atomically(path, io::csv_header(snapshot_columns) + "\n" + std::string(rows));
}

std::vector<ProfileRow> read_profile_snapshots_csv(const std::string& path) { return read_profile_rows(path, true); }

void write_profiles_csv(const std::string& path, const wear::WearState& st) {
  const int n = static_cast<int>(st.radius[0].size());
  io::write_csv_rows(path, profile_columns, static_cast<std::size_t>(n), [&](io::CsvRow& r, std::size_t row) {
    const int k = static_cast<int>(row);
    const std::size_t kk = static_cast<std::size_t>(k);
    r.integer(k).number(wear::segment_centre(k, n) * rad2deg).number(st.radius[0][kk]).number(st.radius[1][kk]);
  });
}

std::vector<ProfileRow> read_profiles_csv(const std::string& path) { return read_profile_rows(path, false); }

void write_frictional_work_csv(const std::string& path, const wear::WearState& st) {
  io::CsvWriter w(path, work_columns);
  if (st.step > 0) work_rows(w, st, true);
  if (st.step > 1) work_rows(w, st, false);
  w.commit();
}

std::vector<FrictionalWorkRow> read_frictional_work_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(work_columns);
  std::vector<FrictionalWorkRow> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i)
    v[i] = {c.integer(i, k[0]), c.number(i, k[1]), c.number(i, k[2]),
            c.number(i, k[3]),  c.integer(i, k[4]), c.number(i, k[5])};
  return v;
}

}  // namespace wheelset::results
