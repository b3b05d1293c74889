// wheelset.creep: the contact calculator for one patch (`wheelset creep`, docs/contact.md,
// docs/model.md §13): the force of a creep law at given creepages and, with a sweep, the creep
// curve, written by the same writers as the CLI's (creep.json, creep_curve.csv).
#include <optional>

#include "common.hpp"
#include "wheelset/analysis/creep_curve.hpp"
#include "wheelset/input/creep_sweep_text.hpp"
#include "wheelset/results/creep_curve_csv.hpp"
#include "wheelset/results/creep_json.hpp"

namespace wheelset::python {

namespace {

std::shared_ptr<FileResult> creep(const std::string& law, py::object a, py::object b, py::object N, py::object xi_x,
                                  py::object xi_y, py::object phi, py::object mu, py::object G, py::object nu,
                                  py::object speed, const std::string& polach_set, int fastsim_nx, int fastsim_ny,
                                  py::object sweep, py::object h1, py::object h2) {
  CreepPatchSpec spec;
  if (!parse_creep_law(law, spec.law)) throw std::invalid_argument("law: unknown creep law '" + law + "'");
  if (!parse_polach_set(polach_set, spec.polach_set)) throw std::invalid_argument("polach_set: must be dry or wet");
  spec.a = quantity(a, "length", "a");
  spec.b = quantity(b, "length", "b");
  spec.N = quantity(N, "force", "N");
  spec.mu = quantity(mu, "dimensionless", "mu");
  spec.G = quantity(G, "pressure", "G");
  spec.nu = quantity(nu, "dimensionless", "nu");
  spec.speed = quantity(speed, "speed", "speed");
  spec.fastsim_nx = fastsim_nx, spec.fastsim_ny = fastsim_ny;
  if (!h1.is_none()) spec.h1 = quantity(h1, "dimensionless", "h1");
  if (!h2.is_none()) spec.h2 = quantity(h2, "dimensionless", "h2");
  const CreepPatch patch = make_creep_patch(spec);
  const CreepPoint point = creep_point(patch, quantity(xi_x, "dimensionless", "xi_x"),
                                       quantity(xi_y, "dimensionless", "xi_y"), quantity(phi, "dimensionless", "phi"));
  std::optional<CreepSweep> swept;
  if (!sweep.is_none()) swept = input::parse_creep_sweep(py::cast<std::string>(sweep), "sweep");
  auto result = std::make_shared<FileResult>("creep");
  if (swept) {
    auto curve = std::make_shared<const std::vector<CreepPoint>>(creep_curve(patch, point, *swept));
    result->add_table("creep_curve.csv", results::creep_curve_table(swept->swept, *curve),
                      [curve, creepage = swept->swept](const std::string& path) {
                        results::write_creep_curve_csv(path, creepage, *curve);
                      });
  }
  result->add_summary("creep.json", results::creep_document(patch, point, swept));
  return result;
}

const char* creep_doc =
    "creep(law='vermeulen_johnson', a='6.578 mm', b='3.934 mm', N='66.67 kN', xi_x=0, xi_y=0, phi=0,\n"
    "      mu=0.15, G='80.8 GPa', nu=0.28, speed='25 m/s', polach_set='dry', fastsim_nx=40,\n"
    "      fastsim_ny=40, sweep=None, h1=None, h2=None) -> FileResult\n\n"
    "The force of one contact patch, as `wheelset creep` (docs/contact.md, docs/model.md §13).\n"
    "law        vermeulen_johnson, kalker_linear, shen_hedrick_elkins, polach, fastsim\n"
    "a, b       semi-axes along and across the rolling direction; N the normal load\n"
    "xi_x, xi_y creepages [-]; phi the spin creepage [1/m] (a float)\n"
    "mu, G, nu  friction (Polach: its own mu0), shear modulus, Poisson's ratio (Kalker's table)\n"
    "speed      rolling speed (Polach's slip velocity)\n"
    "h1, h2     Vermeulen-Johnson's coefficients [-]; None: the paper's (docs/model.md §2)\n"
    "sweep      'xi_y=A:B:n' (or xi_x, phi): the creep curve over one creepage\n\n"
    "summary: creep.json as a dict (Fx, Fy [N], Mz [N m], Fx_over_muN, Fy_over_muN, settings);\n"
    "result['creep_curve'] with a sweep: {xi_x, xi_y, phi, Fx, Fy, Mz, Fx_over_muN, Fy_over_muN}.";

}  // namespace

void bind_creep(py::module_& m) {
  m.def("creep", &creep, py::arg("law") = "vermeulen_johnson", py::arg("a") = "6.578 mm", py::arg("b") = "3.934 mm",
        py::arg("N") = "66.67 kN", py::arg("xi_x") = 0.0, py::arg("xi_y") = 0.0, py::arg("phi") = 0.0,
        py::arg("mu") = 0.15, py::arg("G") = "80.8 GPa", py::arg("nu") = 0.28, py::arg("speed") = "25 m/s",
        py::arg("polach_set") = "dry", py::arg("fastsim_nx") = 40, py::arg("fastsim_ny") = 40,
        py::arg("sweep") = py::none(), py::arg("h1") = py::none(), py::arg("h2") = py::none(), creep_doc);
}

}  // namespace wheelset::python
