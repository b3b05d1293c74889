// wheelset.tolerance and wheelset.monte_carlo: the GPE tolerance over every mounting phase
// and the violation probability of a manufacturing tolerance (`wheelset tolerance`, with and
// without --monte-carlo; docs/model.md §16, docs/stability.md §5a), on worker threads as in
// the CLI, written by the same writers.
#include "common.hpp"
#include "vehicle.hpp"
#include "wheelset/input/range_text.hpp"
#include "wheelset/sweeps/gpe_tolerance.hpp"
#include "wheelset/sweeps/monte_carlo.hpp"
#include "wheelset/results/monte_carlo_csv.hpp"
#include "wheelset/results/sweep_summary_json.hpp"
#include "wheelset/results/tolerance_csv.hpp"

namespace wheelset::python {

namespace {

// The point runs of both analyses, as the CLI's --threads, --settle, --window, --hunting-y0.
sweeps::MapOptions point_runs(const Scenario& s, int threads, py::object settle, py::object window, py::object hunting_y0) {
  sweeps::MapOptions mo;
  mo.threads = worker_threads(threads);
  mo.hunting_y0 = hunting_y0.is_none() ? -1.0 : quantity(hunting_y0, "length", "hunting_y0");
  mo.attractor = attractor_runs(s, settle, window);
  return mo;
}

std::shared_ptr<FileResult> tolerance_result(py::object scenario, py::object speeds, py::object gpe_max,
                                             py::object gpe_resolution, int beta_points, int refine,
                                             py::object reference_beta, int threads, py::object settle,
                                             py::object window, py::object hunting_y0) {
  const Scenario& s = as_scenario(scenario);
  sweeps::ToleranceOptions t;
  t.speeds = quantity_list(speeds, "speed", "speeds");
  input::require_positive(t.speeds, "speeds");
  t.gpe_max = gpe_quantity(gpe_max, s.parameters.m_w, "gpe_max");
  t.gpe_resolution = gpe_quantity(gpe_resolution, s.parameters.m_w, "gpe_resolution");
  t.beta_points = beta_points;
  t.refine_levels = refine;
  t.reference_beta = reference_beta.is_none() ? s.parameters.beta : quantity(reference_beta, "angle", "reference_beta");
  t.point = point_runs(s, threads, settle, window, hunting_y0);
  // a bogie or a car: every phase of every wheel (docs/model.md §29.10), the CLI's files
  if (s.parameters.vehicle.vehicle != Vehicle::wheelset) return vehicle_tolerance(s, t);
  std::vector<sweeps::ToleranceResult> results;
  run_interruptible([&](const std::atomic<bool>& stop) {
    sweeps::ToleranceOptions o = t;
    o.point.attractor.stop = &stop;
    results = sweeps::gpe_tolerance(s.parameters, o);
  });
  results::ToleranceSummary summary;
  summary.source = s.source, summary.name = s.name;
  summary.progress = {false, "speeds", results.size(), results.size(), ""};
  summary.options = t, summary.sumy_limit = sweeps::sumy_limit(s.parameters), summary.threads = t.point.threads;
  summary.m_w = s.parameters.m_w;
  summary.results = results;
  auto result = std::make_shared<FileResult>("tolerance");
  result->add_summary("summary.json", results::tolerance_summary_document(summary));
  auto held = std::make_shared<const std::vector<sweeps::ToleranceResult>>(std::move(results));
  result->add_table("tolerance.csv", results::tolerance_table(*held, s.parameters.m_w),
                    [held, m_w = s.parameters.m_w](const std::string& path) { results::write_tolerance_csv(path, *held, m_w); });
  result->add_table("tolerance_phases.csv", results::tolerance_phases_table(*held),
                    [held](const std::string& path) { results::write_tolerance_phases_csv(path, *held); });
  return result;
}

std::shared_ptr<FileResult> monte_carlo_result(py::object scenario, py::object speeds, long long samples,
                                               const std::string& distribution, py::object e_tol, py::object sigma,
                                               unsigned long long seed, int threads, py::object settle,
                                               py::object window, py::object hunting_y0) {
  const Scenario& s = as_scenario(scenario);
  sweeps::MonteCarloOptions m;
  m.speeds = quantity_list(speeds, "speed", "speeds");
  input::require_positive(m.speeds, "speeds");
  if (samples < 1) throw std::invalid_argument("samples: the sample count must be >= 1");
  m.samples = static_cast<std::uint64_t>(samples);
  m.distribution = sweeps::parse_gpe_distribution(distribution);
  if (!e_tol.is_none()) m.e_tol = gpe_quantity(e_tol, s.parameters.m_w, "e_tol");
  if (!sigma.is_none()) m.sigma = gpe_quantity(sigma, s.parameters.m_w, "sigma");
  m.seed = seed;
  m.point = point_runs(s, threads, settle, window, hunting_y0);
  std::vector<sweeps::MonteCarloSample> drawn;
  run_interruptible([&](const std::atomic<bool>& stop) {
    sweeps::MonteCarloOptions o = m;
    o.point.attractor.stop = &stop;
    drawn = sweeps::monte_carlo(s.parameters, o);
  });
  auto probability = std::make_shared<const std::vector<sweeps::ViolationProbability>>(sweeps::violation_probability(drawn));
  auto convergence = std::make_shared<const std::vector<sweeps::ViolationProbability>>(sweeps::violation_convergence(drawn));
  results::MonteCarloSummary summary;
  summary.source = s.source, summary.name = s.name;
  summary.progress = {false, "samples", drawn.size(), drawn.size(), ""};
  summary.options = m, summary.sumy_limit = sweeps::sumy_limit(s.parameters), summary.threads = m.point.threads;
  summary.m_w = s.parameters.m_w;
  summary.probability = *probability;
  auto result = std::make_shared<FileResult>("monte_carlo");
  auto samples_held = std::make_shared<const std::vector<sweeps::MonteCarloSample>>(std::move(drawn));
  result->add_table("mc_samples.csv", results::mc_samples_table(*samples_held),
                    [samples_held](const std::string& path) { results::write_mc_samples_csv(path, *samples_held); });
  result->add_table("mc_probability.csv", results::mc_probability_table(*probability),
                    [probability](const std::string& path) { results::write_mc_probability_csv(path, *probability); });
  result->add_table("mc_convergence.csv", results::mc_probability_table(*convergence),
                    [convergence](const std::string& path) { results::write_mc_probability_csv(path, *convergence); });
  result->add_summary("summary.json", results::monte_carlo_summary_document(summary));
  return result;
}

const char* tolerance_doc =
    "tolerance(scenario, speeds, gpe_max='2 mm', gpe_resolution='0.01 mm', beta_points=13, refine=3,\n"
    "          reference_beta=None, threads=0, settle='3 s', window='2 s', hunting_y0=None) -> FileResult\n\n"
    "The GPE tolerance over every mounting phase, as `wheelset tolerance` (docs/model.md §16.1,\n"
    "docs/stability.md): per speed the largest e_tol [m] such that every wheelset with e_L, e_R <= e_tol\n"
    "at any phase beta passes every criterion of the stability map, by bisection in e on a phase grid\n"
    "over 0..180 deg (beta_points, refined `refine` times around the worst phase), at the reference\n"
    "phase (None: the scenario's beta) and with one wheel eccentric alone.\n\n"
    "result['tolerance'] has the columns of tolerance.csv (speed [m/s], any_admissible, e_tol [m],\n"
    "worst_beta [rad], worst_case, next_gpe [m], limited_by, reference_beta [rad],\n"
    "e_limit_reference_beta [m], points), result['tolerance_phases'] every phase searched;\n"
    "result.save(dir) writes the CLI's files. On a bogie or a car ([model] vehicle) the search runs over\n"
    "every phase of every wheel (docs/model.md §29.10; beta_points as there, refine and reference_beta\n"
    "unused) and the result holds vehicle_tolerance.csv, vehicle_tolerance_candidates.csv and\n"
    "summary.json, as the CLI writes them. The GIL is released; Ctrl-C raises KeyboardInterrupt.";

const char* monte_carlo_doc =
    "monte_carlo(scenario, speeds, samples, distribution='uniform', e_tol=None, sigma=None, seed=1,\n"
    "            threads=0, settle='3 s', window='2 s', hunting_y0=None) -> FileResult\n\n"
    "The probability that wheelsets made to a tolerance violate a criterion of the stability map,\n"
    "as `wheelset tolerance --monte-carlo` (docs/model.md §16.2): `samples` wheelsets per speed with\n"
    "e_L, e_R drawn from the distribution ('uniform' on [0, e_tol], or 'rayleigh' of scale sigma [m],\n"
    "truncated at e_tol if given) and beta uniform on [0, 2 pi), from a counter-based stream (seed),\n"
    "so the result does not depend on threads.\n\n"
    "result['mc_samples'] has every sample (speed, sample, e_L, e_R, beta, admissible, limited_by),\n"
    "result['mc_probability'] per speed the probability and its 95 % Wilson interval (wilson_lo,\n"
    "wilson_hi), result['mc_convergence'] the same after the first 1, 2, 5, 10, ... samples.";

}  // namespace

void bind_tolerance(py::module_& m) {
  m.def("tolerance", &tolerance_result, py::arg("scenario"), py::arg("speeds"), py::arg("gpe_max") = "2 mm",
        py::arg("gpe_resolution") = "0.01 mm", py::arg("beta_points") = 13, py::arg("refine") = 3,
        py::arg("reference_beta") = py::none(), py::arg("threads") = 0, py::arg("settle") = "3 s",
        py::arg("window") = "2 s", py::arg("hunting_y0") = py::none(), tolerance_doc);
  m.def("monte_carlo", &monte_carlo_result, py::arg("scenario"), py::arg("speeds"), py::arg("samples"),
        py::arg("distribution") = "uniform", py::arg("e_tol") = py::none(), py::arg("sigma") = py::none(),
        py::arg("seed") = 1, py::arg("threads") = 0, py::arg("settle") = "3 s", py::arg("window") = "2 s",
        py::arg("hunting_y0") = py::none(), monte_carlo_doc);
}

}  // namespace wheelset::python
