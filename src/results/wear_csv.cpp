#include "wheelset/results/wear_csv.hpp"

#include <numbers>

#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/csv.hpp"
#include "wheelset/results/table.hpp"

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

// A history row of the file and of its table.
template <class Row>  // CsvRow or TableRow
void fill_history_row(Row& r, const WearHistoryRow& h) {
  r.integer(h.step).number(h.distance_km);
  for (double v : {h.revolutions, h.worn_mass[0], h.worn_mass[1], h.mean_radius[0], h.mean_radius[1], h.oor_pp[0],
                   h.oor_pp[1]})
    r.number(v);
  for (const auto& side_harmonics : h.harmonic)
    for (double a : side_harmonics) r.number(a);
  for (double v : {h.step_revolutions, h.work_per_rev[0], h.work_per_rev[1], h.max_dr_per_rev}) r.number(v);
}

template <class Row>
void fill_snapshot_row(Row& r, const ProfileRow& p) {
  r.number(p.distance_km).integer(p.segment).number(p.sigma_deg).number(p.R_L).number(p.R_R);
}

template <class Writer>  // CsvWriter or TableWriter
void work_rows(Writer& w, const wear::WearState& st, bool first) {
  const auto& W = first ? st.first_work : st.last_work;
  const double d = first ? st.first_work_distance : st.last_work_distance;
  const long step = first ? 1 : st.step;
  const int n = static_cast<int>(W[0].size());
  typename Writer::Row r;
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

WearHistoryRow wear_history_values(const wear::WearState& st) {
  const wear::ProfileStats a[2] = {wear::analyse_profile(st.radius[0]), wear::analyse_profile(st.radius[1])};
  WearHistoryRow h;
  h.step = st.step;
  h.distance_km = st.distance / 1000.0;
  h.revolutions = st.revolutions;
  h.worn_mass = {st.worn_mass[0], st.worn_mass[1]};
  h.mean_radius = {a[0].mean, a[1].mean};
  h.oor_pp = {a[0].oor_pp, a[1].oor_pp};
  for (std::size_t j = 0; j < 2; ++j)
    for (std::size_t order = 1; order <= wear::harmonic_orders; ++order) h.harmonic[j][order - 1] = a[j].amplitude[order];
  h.step_revolutions = st.last_step_revolutions;
  for (std::size_t j = 0; j < 2; ++j)
    for (double w : st.last_work[j]) h.work_per_rev[j] += w;
  h.max_dr_per_rev = st.last_max_dr;
  return h;
}

std::string wear_history_row(const wear::WearState& st) {
  io::CsvRow r;
  fill_history_row(r, wear_history_values(st));
  return with_line_break(r);
}

void write_wear_history_csv(const std::string& path, std::string_view rows) {
  io::write_file_atomically(path, wear_history_header() + "\n" + std::string(rows));
}

std::string wear_history_text(const std::vector<WearHistoryRow>& history) {
  std::string rows;
  io::CsvRow r;
  for (const WearHistoryRow& h : history) {
    r.clear();
    fill_history_row(r, h);
    rows += with_line_break(r);
  }
  return rows;
}

Table wear_history_table(const std::vector<WearHistoryRow>& history) {
  return make_table(history_columns(), history, fill_history_row<TableRow>);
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

std::vector<ProfileRow> profile_snapshot_values(const wear::WearState& st, double distance) {
  const int n = static_cast<int>(st.radius[0].size());
  std::vector<ProfileRow> rows(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    rows[kk] = {distance / 1000.0, k, wear::segment_centre(k, n) * rad2deg, st.radius[0][kk], st.radius[1][kk]};
  }
  return rows;
}

std::string profile_snapshot_text(const std::vector<ProfileRow>& rows) {
  std::string o;
  io::CsvRow r;
  for (const ProfileRow& p : rows) {
    r.clear();
    fill_snapshot_row(r, p);
    o += with_line_break(r);
  }
  return o;
}

std::string profile_snapshot_rows(const wear::WearState& st, double distance) {
  return profile_snapshot_text(profile_snapshot_values(st, distance));
}

Table profile_snapshots_table(const std::vector<ProfileRow>& rows) {
  return make_table(snapshot_columns, rows, fill_snapshot_row<TableRow>);
}

void write_profile_snapshots_csv(const std::string& path, std::string_view rows) {
  io::write_file_atomically(path, io::csv_header(snapshot_columns) + "\n" + std::string(rows));
}

std::vector<ProfileRow> read_profile_snapshots_csv(const std::string& path) { return read_profile_rows(path, true); }

namespace {
// The final profile's row `row` of the file and of its table.
auto profile_row(const wear::WearState& st) {
  return [&st, n = static_cast<int>(st.radius[0].size())](auto& r, std::size_t row) {
    const int k = static_cast<int>(row);
    r.integer(k).number(wear::segment_centre(k, n) * rad2deg).number(st.radius[0][row]).number(st.radius[1][row]);
  };
}
}  // namespace

void write_profiles_csv(const std::string& path, const wear::WearState& st) {
  io::write_csv_rows(path, profile_columns, st.radius[0].size(), profile_row(st));
}

Table profiles_table(const wear::WearState& st) {
  return make_table_rows(profile_columns, st.radius[0].size(), profile_row(st));
}

std::vector<ProfileRow> read_profiles_csv(const std::string& path) { return read_profile_rows(path, false); }

void write_frictional_work_csv(const std::string& path, const wear::WearState& st) {
  io::CsvWriter w(path, work_columns);
  if (st.step > 0) work_rows(w, st, true);
  if (st.step > 1) work_rows(w, st, false);
  w.commit();
}

Table frictional_work_table(const wear::WearState& st) {
  TableWriter w(work_columns);
  if (st.step > 0) work_rows(w, st, true);
  if (st.step > 1) work_rows(w, st, false);
  return std::move(w).take();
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
