#include "wheelset/results/monte_carlo_csv.hpp"

#include "wheelset/results/csv.hpp"
#include "wheelset/results/table.hpp"

namespace wheelset::io {

namespace {

const std::vector<std::string> sample_columns = {"speed", "sample", "e_L", "e_R", "beta", "admissible", "limited_by"};
const std::vector<std::string> probability_columns = {"speed", "samples", "violations", "probability", "wilson_lo",
                                                      "wilson_hi"};

template <class Row>  // CsvRow or TableRow
void fill_sample_row(Row& r, const MonteCarloSample& s) {
  r.number(s.speed).integer(static_cast<long long>(s.sample)).number(s.gpe.e_L).number(s.gpe.e_R);
  r.number(s.gpe.beta).flag(s.admissible).text(to_string(s.limited_by));
}

std::vector<MonteCarloSample> samples_from(const CsvTable& c) {
  const std::vector<std::size_t> k = c.column_indices(sample_columns);
  std::vector<MonteCarloSample> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i) {
    MonteCarloSample& s = v[i];
    s.speed = c.number(i, k[0]);
    s.sample = static_cast<std::uint64_t>(c.number(i, k[1]));
    s.gpe = {c.number(i, k[2]), c.number(i, k[3]), c.number(i, k[4])};
    s.admissible = c.flag(i, k[5]);
    s.limited_by = c.named<LimitingCriterion>(i, k[6]);
  }
  return v;
}

// A speed's row of mc_probability.csv (and mc_convergence.csv) and of its table.
constexpr auto probability_row = [](auto& r, const ViolationProbability& q) {
  r.number(q.speed).integer(static_cast<long long>(q.samples)).integer(static_cast<long long>(q.violations));
  r.number(q.probability.p).number(q.probability.lo).number(q.probability.hi);
};

}  // namespace

void write_mc_samples_csv(const std::string& path, const std::vector<MonteCarloSample>& samples) {
  write_csv(path, sample_columns, samples, fill_sample_row<CsvRow>);
}

Table mc_samples_table(const std::vector<MonteCarloSample>& samples) {
  return make_table(sample_columns, samples, fill_sample_row<TableRow>);
}

std::vector<MonteCarloSample> read_mc_samples_csv(const std::string& path) { return samples_from(read_csv(path)); }

std::string mc_sample_record(const MonteCarloSample& s) { return csv_row_text(s, fill_sample_row<CsvRow>); }

std::vector<MonteCarloSample> parse_mc_sample_records(std::string_view lines, const std::string& where) {
  return samples_from(parse_csv_rows(sample_columns, lines, where));
}

void write_mc_probability_csv(const std::string& path, const std::vector<ViolationProbability>& rows) {
  write_csv(path, probability_columns, rows, probability_row);
}

Table mc_probability_table(const std::vector<ViolationProbability>& rows) {
  return make_table(probability_columns, rows, probability_row);
}

std::vector<ViolationProbability> read_mc_probability_csv(const std::string& path) {
  const CsvTable c = read_csv(path);
  const std::vector<std::size_t> k = c.column_indices(probability_columns);
  std::vector<ViolationProbability> v(c.rows());
  for (std::size_t i = 0; i < c.rows(); ++i)
    v[i] = {c.number(i, k[0]), static_cast<std::uint64_t>(c.number(i, k[1])),
            static_cast<std::uint64_t>(c.number(i, k[2])), {c.number(i, k[3]), c.number(i, k[4]), c.number(i, k[5])}};
  return v;
}

}  // namespace wheelset::io
