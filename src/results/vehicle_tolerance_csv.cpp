#include "wheelset/results/vehicle_tolerance_csv.hpp"

#include "wheelset/io/csv.hpp"
#include "wheelset/results/named_cell.hpp"
#include "wheelset/results/table.hpp"
#include "wheelset/results/unbalance.hpp"

namespace wheelset::results {

namespace {

const std::vector<std::string> head_columns = {"speed",      "any_admissible", "e_tol",  "next_gpe",
                                               "limited_by", "worst_output",   "points"};

std::vector<std::string> with_phases(std::vector<std::string> c, int n) {
  for (const std::string& p : wheel_phase_columns(n)) c.push_back(p);
  return c;
}

struct CandidateRow {
  double speed;
  const sweeps::VehiclePhaseLimit* limit;
};

// vehicle_tolerance.csv: the head, the binding candidate's phases, e_tol as an unbalance
std::vector<std::string> tolerance_file_columns(int n) {
  std::vector<std::string> c = with_phases(head_columns, n);
  c.push_back("unbalance_tol_g_m");
  return c;
}

// A speed's row of vehicle_tolerance.csv and of its table (CsvRow or TableRow); m_w [kg]
// turns e into U (docs/model.md §5.1).
auto tolerance_row(int n, double m_w) {
  return [n, m_w](auto& r, const sweeps::VehicleToleranceResult& t) {
    r.number(t.speed).flag(t.any).number(t.e_tol).number(t.next_gpe).text(to_string(t.limited_by));
    r.text(t.worst.aligned_output.empty() ? "none" : t.worst.aligned_output).integer(t.points);
    for (int j = 0; j < 2 * n; ++j) r.number(std::size_t(j) < t.worst.phase.size() ? t.worst.phase[std::size_t(j)] : 0.0);
    r.number(unbalance_g_m(t.e_tol, m_w));
  };
}

std::vector<std::string> candidate_columns(int n) {
  std::vector<std::string> c = with_phases({"speed", "aligned_output", "amplitude_per_gpe"}, n);
  c.insert(c.end(), {"e_lim", "next_gpe", "limited_by", "points"});
  return c;
}

// vehicle_tolerance_candidates.csv's rows: every candidate searched at every speed
std::vector<CandidateRow> candidate_rows(const std::vector<sweeps::VehicleToleranceResult>& results) {
  std::vector<CandidateRow> rows;
  for (const sweeps::VehicleToleranceResult& t : results)
    for (const sweeps::VehiclePhaseLimit& l : t.candidates) rows.push_back({t.speed, &l});
  return rows;
}

auto candidate_row(int n) {
  return [n](auto& r, const CandidateRow& c) {
    const sweeps::VehiclePhaseLimit& l = *c.limit;
    r.number(c.speed).text(l.phases.aligned_output).number(l.phases.amplitude_per_gpe);
    for (int j = 0; j < 2 * n; ++j) r.number(l.phases.phase[std::size_t(j)]);
    r.number(l.e_lim).number(l.next_gpe).text(to_string(l.limited_by)).integer(l.points);
  };
}

}  // namespace

std::vector<std::string> wheel_phase_columns(int n) {
  std::vector<std::string> c;
  for (int i = 1; i <= n; ++i)
    for (const char* side : {"L", "R"}) c.push_back("phase_" + std::to_string(i) + side);
  return c;
}

void write_vehicle_tolerance_csv(const std::string& path, const std::vector<sweeps::VehicleToleranceResult>& results,
                                 int n, double m_w) {
  io::write_csv(path, tolerance_file_columns(n), results, tolerance_row(n, m_w));
}

Table vehicle_tolerance_table(const std::vector<sweeps::VehicleToleranceResult>& results, int n, double m_w) {
  return make_table(tolerance_file_columns(n), results, tolerance_row(n, m_w));
}

std::vector<sweeps::VehicleToleranceResult> read_vehicle_tolerance_csv(const std::string& path, int n) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(with_phases(head_columns, n));
  std::vector<sweeps::VehicleToleranceResult> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    sweeps::VehicleToleranceResult& t = v[i];
    t.speed = c.number(i, k[0]);
    t.any = c.flag(i, k[1]);
    t.e_tol = c.number(i, k[2]);
    t.next_gpe = c.number(i, k[3]);
    t.limited_by = named_cell<sweeps::LimitingCriterion>(c, i, k[4]);
    const std::string worst(c.cell(i, k[5]));
    t.worst.aligned_output = worst == "none" ? "" : worst;
    t.points = static_cast<int>(c.number(i, k[6]));
    for (int j = 0; j < 2 * n; ++j) t.worst.phase.push_back(c.number(i, k[7 + std::size_t(j)]));
  }
  return v;
}

void write_vehicle_tolerance_candidates_csv(const std::string& path,
                                            const std::vector<sweeps::VehicleToleranceResult>& results, int n) {
  io::write_csv(path, candidate_columns(n), candidate_rows(results), candidate_row(n));
}

Table vehicle_tolerance_candidates_table(const std::vector<sweeps::VehicleToleranceResult>& results, int n) {
  return make_table(candidate_columns(n), candidate_rows(results), candidate_row(n));
}

}  // namespace wheelset::results
