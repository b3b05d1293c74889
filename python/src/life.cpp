// wheelset.life: the distance to the first reprofiling limit over GPE and phase at the
// scenario's speed (`wheelset life`, docs/model.md §19, docs/wear.md), its points on worker
// threads as in the CLI, written by the same writers (life.csv, summary.json).
#include <algorithm>

#include "common.hpp"
#include "wheelset/config/vehicle_wear.hpp"
#include "wheelset/input/range_text.hpp"
#include "wheelset/results/life_csv.hpp"
#include "wheelset/results/sweep_summary_json.hpp"
#include "wheelset/wear/life_map.hpp"

namespace wheelset::python {

namespace {

std::shared_ptr<FileResult> life(py::object scenario, py::object gpe, py::object beta, int threads, bool exact) {
  Scenario s = as_scenario(scenario);
  validate_for_life(s);
  const bool life_loop = use_life_wear_loop(s, exact);  // as `wheelset life` (docs/wear.md §8)
  wear::LifeMapOptions lo;
  lo.gpes = gpe_list(gpe, s.parameters.m_w, "gpe");
  for (double g : lo.gpes)
    if (!(g >= 0.0)) throw std::invalid_argument("gpe: every value must be >= 0");
  lo.betas = quantity_list(beta, "angle", "beta");
  lo.threads = worker_threads(threads);
  std::vector<wear::LifePoint> points;
  run_interruptible([&](const std::atomic<bool>& stop) {
    wear::LifeMapOptions o = lo;
    o.stop = &stop;
    points = wear::life_map(s, o);
  });
  // by field: an aggregate initializer here trips GCC 12's -Wmaybe-uninitialized
  results::LifeSummary summary;
  summary.source = s.source, summary.name = s.name;
  summary.progress = {false, "points", points.size(), points.size(), ""};
  summary.speed = s.speed, summary.gpes = lo.gpes, summary.betas = lo.betas;
  summary.limits = s.wear.limits, summary.distance = s.wear.distance, summary.points = points;
  summary.wear = s.wear, summary.life_wear_loop = life_loop;
  const bool vehicle = s.parameters.vehicle.vehicle != Vehicle::wheelset;
  summary.vehicle = s.parameters.vehicle.vehicle;
  auto result = std::make_shared<FileResult>("life");
  result->add_summary("summary.json", results::life_summary_document(summary));
  auto held = std::make_shared<const std::vector<wear::LifePoint>>(std::move(points));
  result->add_table("life.csv", results::life_table(*held, vehicle),
                    [held, vehicle](const std::string& path) { results::write_life_csv(path, *held, vehicle); });
  return result;
}

const char* life_doc =
    "life(scenario, gpe, beta, threads=0, exact=False) -> FileResult\n\n"
    "Distance to the first reprofiling limit over the GPE (e_L = e_R) and the phase beta at the\n"
    "scenario's speed, as `wheelset life` (docs/model.md §19, docs/wear.md): each point is a wear\n"
    "run of the scenario to its limit, its validity guard or [wear] distance.\n\n"
    "gpe      'A:B:n' or a sequence of GPEs [m] ('0.1 mm:0.4 mm:4'), or of unbalances U = m_w e ('0 g m:200 g m:5')\n"
    "beta     'A:B:n' or a sequence of phases, with their unit ('0 deg:180 deg:5')\n"
    "threads  worker threads, 0: all cores; the map does not depend on it\n"
    "exact    the scenario's [wear] loop on every point instead of the life map's own (the Newton\n"
    "         start with n_rev = 1 on a single wheelset whose scenario sets none of n_rev,\n"
    "         newton_resettle, resettle_revolutions; docs/wear.md §8), as `wheelset life --exact`\n\n"
    "result['life']: speed [m/s], gpe [m], beta [rad], reached (1: a reprofiling limit ended the\n"
    "run), distance_km, wear_steps, oor_pp [m] (life.csv; its end and status are text columns);\n"
    "summary: summary.json as a dict.";

}  // namespace

void bind_life(py::module_& m) {
  m.def("life", &life, py::arg("scenario"), py::arg("gpe"), py::arg("beta"), py::arg("threads") = 0, py::arg("exact") = false, life_doc);
}

}  // namespace wheelset::python
