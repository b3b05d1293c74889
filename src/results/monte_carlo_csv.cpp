#include "wheelset/results/monte_carlo_csv.hpp"

#include "wheelset/io/csv.hpp"
#include "wheelset/results/named_cell.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::results {

namespace {

const std::vector<std::string> sample_columns = {"speed", "sample", "e_L", "e_R", "beta", "admissible", "limited_by"};
const std::vector<std::string> probability_columns = {"speed", "samples", "violations", "probability", "wilson_lo",
                                                      "wilson_hi"};

template <class Row>  // CsvRow or TableRow
void fill_sample_row(Row& r, const sweeps::MonteCarloSample& s) {
  r.number(s.speed).integer(static_cast<long long>(s.sample)).number(s.gpe.e_L).number(s.gpe.e_R);
  r.number(s.gpe.beta).flag(s.admissible).text(to_string(s.limited_by));
}

std::vector<sweeps::MonteCarloSample> samples_from(const io::CsvTable& c) {
  const std::vector<std::size_t> k = c.column_indices(sample_columns);
  std::vector<sweeps::MonteCarloSample> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    sweeps::MonteCarloSample& s = v[i];
    s.speed = c.number(i, k[0]);
    s.sample = static_cast<std::uint64_t>(c.number(i, k[1]));
    s.gpe = {c.number(i, k[2]), c.number(i, k[3]), c.number(i, k[4])};
    s.admissible = c.flag(i, k[5]);
    s.limited_by = named_cell<sweeps::LimitingCriterion>(c, i, k[6]);
  }
  return v;
}

// A speed's row of mc_probability.csv (and mc_convergence.csv) and of its table.
constexpr auto probability_row = [](auto& r, const sweeps::ViolationProbability& q) {
  r.number(q.speed).integer(static_cast<long long>(q.samples)).integer(static_cast<long long>(q.violations));
  r.number(q.probability.p).number(q.probability.lo).number(q.probability.hi);
};

}  // namespace

void write_mc_samples_csv(const std::string& path, const std::vector<sweeps::MonteCarloSample>& samples) {
  io::write_csv(path, sample_columns, samples, fill_sample_row<io::CsvRow>);
}

Table mc_samples_table(const std::vector<sweeps::MonteCarloSample>& samples) {
  return make_table(sample_columns, samples, fill_sample_row<TableRow>);
}

std::vector<sweeps::MonteCarloSample> read_mc_samples_csv(const std::string& path) { return samples_from(io::read_csv(path)); }

std::string mc_sample_record(const sweeps::MonteCarloSample& s) { return io::csv_row_text(s, fill_sample_row<io::CsvRow>); }

std::vector<sweeps::MonteCarloSample> parse_mc_sample_records(std::string_view lines, const std::string& where) {
  return samples_from(io::parse_csv_rows(sample_columns, lines, where));
}

void write_mc_probability_csv(const std::string& path, const std::vector<sweeps::ViolationProbability>& rows) {
  io::write_csv(path, probability_columns, rows, probability_row);
}

Table mc_probability_table(const std::vector<sweeps::ViolationProbability>& rows) {
  return make_table(probability_columns, rows, probability_row);
}

std::vector<sweeps::ViolationProbability> read_mc_probability_csv(const std::string& path) {
  const io::CsvTable c = io::read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(probability_columns);
  std::vector<sweeps::ViolationProbability> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i)
    v[i] = {c.number(i, k[0]), static_cast<std::uint64_t>(c.number(i, k[1])),
            static_cast<std::uint64_t>(c.number(i, k[2])), {c.number(i, k[3]), c.number(i, k[4]), c.number(i, k[5])}};
  return v;
}

}  // namespace wheelset::results
