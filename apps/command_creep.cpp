// `wheelset creep`: a contact calculator for one patch (docs/contact.md). The force of the
// chosen creep law (docs/model.md §4, §13) for given semi-axes, normal load, creepages and
// material; with --sweep a creep curve over one creepage.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "plot_after.hpp"
#include "wheelset/analysis/creep_curve.hpp"
#include "wheelset/input/creep_sweep_text.hpp"
#include "wheelset/units/units.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/results/creep_curve_csv.hpp"
#include "wheelset/results/creep_json.hpp"

namespace wheelset::app {

namespace {

struct CreepOptions {
  std::string law = "vermeulen_johnson";
  std::string a = "6.578 mm", b = "3.934 mm", N = "66.67 kN";
  std::string xi_x = "0", xi_y = "0", phi = "0";  // [-], [-], [1/m]
  std::string mu = "0.15", G = "80.8 GPa", nu = "0.28", speed = "25 m/s";
  std::string polach_set = "dry";
  std::string h1, h2;  // Vermeulen-Johnson (docs/model.md §4) [-]; empty: the paper's
  int fastsim_nx = 40, fastsim_ny = 40;
  std::string sweep;  // "xi_y=A:B:n"
  std::string out = "out/creep";
  bool quiet = false;
  bool plot = false;
};

// Parses one quantity option; throws std::invalid_argument("--opt: ...").
double quantity(const std::string& option, const std::string& text, const char* kind) {
  try {
    return units::parse_as(text, kind);
  } catch (const std::exception& e) {
    throw std::invalid_argument(option + ": " + e.what());
  }
}

CreepPatch make_patch(const CreepOptions& o) {
  CreepPatchSpec spec;
  if (!parse_creep_law(o.law, spec.law)) throw std::invalid_argument("--law: unknown creep law '" + o.law + "'");
  if (!parse_polach_set(o.polach_set, spec.polach_set)) throw std::invalid_argument("--polach-set: must be dry or wet");
  spec.fastsim_nx = o.fastsim_nx, spec.fastsim_ny = o.fastsim_ny;
  // the calculator's options by name; the library's check (make_creep_patch) names its fields
  auto positive = [](const char* option, double v) {
    if (!(v > 0.0)) throw std::invalid_argument(std::string(option) + ": must be > 0");
    return v;
  };
  spec.a = positive("--semi-a", quantity("--semi-a", o.a, "length"));
  spec.b = positive("--semi-b", quantity("--semi-b", o.b, "length"));
  spec.N = positive("--load", quantity("--load", o.N, "force"));
  spec.mu = positive("--mu", quantity("--mu", o.mu, "dimensionless"));
  spec.G = positive("--shear-modulus", quantity("--shear-modulus", o.G, "pressure"));
  spec.nu = quantity("--nu", o.nu, "dimensionless");
  spec.speed = positive("--speed", quantity("--speed", o.speed, "speed"));
  if (!o.h1.empty()) spec.h1 = quantity("--h1", o.h1, "dimensionless");
  if (!o.h2.empty()) spec.h2 = quantity("--h2", o.h2, "dimensionless");
  return make_creep_patch(spec);
}

int creep_command(const CreepOptions& o) {
  CreepPatch patch;
  double xi[3];
  std::optional<CreepSweep> sweep;
  try {
    patch = make_patch(o);
    xi[0] = quantity("--xi-x", o.xi_x, "dimensionless");
    xi[1] = quantity("--xi-y", o.xi_y, "dimensionless");
    xi[2] = quantity("--phi", o.phi, "dimensionless");
    if (!o.sweep.empty()) sweep = input::parse_creep_sweep(o.sweep, "--sweep");
    io::prepare_output_directory(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  const CreepPoint r = creep_point(patch, xi[0], xi[1], xi[2]);
  const std::string json_path = (std::filesystem::path(o.out) / "creep.json").string();
  const std::string csv_path = (std::filesystem::path(o.out) / "creep_curve.csv").string();
  try {
    if (sweep) results::write_creep_curve_csv(csv_path, sweep->swept, creep_curve(patch, r, *sweep));
    results::write_creep_json(json_path, patch, r, sweep);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_computation_failed;
  }
  if (!o.quiet) {
    const ContactConstants& k = patch.constants;
    std::printf("wheelset creep: %s, a = %g mm, b = %g mm, N = %g kN\n", to_string(k.settings.law), k.a0 * 1e3,
                k.b0 * 1e3, patch.N * 1e-3);
    std::printf("  Fx = %.6g N   Fy = %.6g N   Mz = %.6g N m\n", r.Fx, r.Fy, r.Mz);
    std::printf("  Fx/(mu N) = %.6g   Fy/(mu N) = %.6g\n", r.Fx_over_muN, r.Fy_over_muN);
    std::printf("  wrote %s%s\n", json_path.c_str(), sweep ? (", " + csv_path).c_str() : "");
  }
  return exit_ok;
}

}  // namespace

void register_creep(CLI::App& app) {
  auto o = std::make_shared<CreepOptions>();
  CLI::App* c = app.add_subcommand(
      "creep",
      "Contact calculator for one patch: the creep force of a law for given semi-axes, normal\n"
      "load, creepages and material (docs/contact.md). Writes DIR/creep.json (Fx, Fy [N], Mz [N m],\n"
      "Fx_over_muN, Fy_over_muN, the law's settings); --sweep xi_y=A:B:n adds DIR/creep_curve.csv.");
  c->add_option("--law", o->law, "vermeulen_johnson, kalker_linear, shen_hedrick_elkins, polach, fastsim")
      ->capture_default_str();
  c->add_option("-a,--semi-a", o->a, "Semi-axis along the rolling direction (length)")->capture_default_str();
  c->add_option("-b,--semi-b", o->b, "Lateral semi-axis (length)")->capture_default_str();
  c->add_option("-N,--load", o->N, "Normal load (force)")->capture_default_str();
  c->add_option("--xi-x", o->xi_x, "Longitudinal creepage [-]")->capture_default_str();
  c->add_option("--xi-y", o->xi_y, "Lateral creepage [-]")->capture_default_str();
  c->add_option("--phi", o->phi, "Spin creepage [1/m], a bare number")->capture_default_str();
  c->add_option("--mu", o->mu, "Friction coefficient [-] (Polach: its own mu0)")->capture_default_str();
  c->add_option("-G,--shear-modulus", o->G, "Shear modulus (pressure)")->capture_default_str();
  c->add_option("--nu", o->nu, "Poisson's ratio [-], for Kalker's table")->capture_default_str();
  c->add_option("--speed", o->speed, "Rolling speed (Polach's slip velocity)")->capture_default_str();
  c->add_option("--h1", o->h1, "Vermeulen-Johnson's longitudinal coefficient [-] (default: the paper's, docs/model.md §2)");
  c->add_option("--h2", o->h2, "Vermeulen-Johnson's lateral coefficient [-] (default: the paper's)");
  c->add_option("--polach-set", o->polach_set, "Polach's parameter set: dry or wet")->capture_default_str();
  c->add_option("--fastsim-nx", o->fastsim_nx, "FASTSIM cells along the rolling direction")->capture_default_str();
  c->add_option("--fastsim-ny", o->fastsim_ny, "FASTSIM strips across the patch")->capture_default_str();
  c->add_option("--sweep", o->sweep, "Creep curve over one creepage: xi_x=A:B:n, xi_y=A:B:n or phi=A:B:n");
  c->add_option("--out,-o", o->out, "Output directory (created if missing)")->capture_default_str();
  c->add_flag("--quiet,-q", o->quiet, "Do not print the result");
  add_plot_flag(c, o->plot);  // --plot: the creep curve (docs/figures.md)
  run_command_with_figures(c, o->plot, o->quiet, [o] { return creep_command(*o); },
                           [o] { return std::string(o->out); });
}

}  // namespace wheelset::app
