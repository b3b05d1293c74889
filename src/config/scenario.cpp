#include "wheelset/config/scenario.hpp"
#include "wheelset/config/vehicle_wear.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "wheelset/wear/contact_filter.hpp"
#include "wheelset/wear/initial_profile.hpp"
#include "wheelset/wear/wear_end.hpp"
#include "wheelset/wear/profile_analysis.hpp"

namespace wheelset {

Scenario default_scenario() {
  Scenario s;
  s.name = "paper-fig8-default";
  s.description = "v = 25 m/s, e = 0.2 mm on both wheels, beta = 45 deg, 1 mm initial offset";
  s.parameters.e_L = 0.2e-3;
  s.parameters.e_R = 0.2e-3;
  s.parameters.beta = 45.0 * std::numbers::pi / 180.0;
  s.initial[Y] = 1e-3;
  return s;
}

namespace {

[[noreturn]] void fail(const Scenario& s, const std::string& key, const std::string& why) {
  throw ScenarioError(s.source + ": " + key + ": " + why);
}

}  // namespace

void validate_values(const Scenario& s) {
  const ContactProblem contact = check_contact_values(s.parameters.contact);
  if (!contact.key.empty()) fail(s, "contact." + contact.key, contact.reason);
  try {
    validate_values(s.parameters);
  } catch (const std::invalid_argument& e) {
    fail(s, "parameters", e.what());
  }
  if (!(std::isfinite(s.speed) && s.speed > 0.0)) fail(s, "run.speed", "must be > 0");
  if (!(std::isfinite(s.duration) && s.duration > 0.0)) fail(s, "run.duration", "must be > 0");
  for (int i = 0; i < state_size; ++i)
    if (!std::isfinite(s.initial[i])) fail(s, "initial." + std::string(state_names[i]), "must be finite");
}

void validate(const Scenario& s) {
  validate_values(s);
  validate_relations(s);
}

void validate_relations(const Scenario& s) {
  auto fail = [&](const std::string& key, const std::string& why) { wheelset::fail(s, key, why); };
  const ContactProblem contact = check_contact_relations(s.parameters.contact, s.parameters.a / s.parameters.b);
  if (!contact.key.empty()) fail("contact." + contact.key, contact.reason);
  // both measured radii r0 +- radius_difference / 2 above 0 (docs/model.md §1.1)
  if (!(std::abs(s.parameters.radius_difference) < 2.0 * s.parameters.r0))
    fail("parameters.radius_difference", "must be smaller in magnitude than 2 r0 (both radii r0 +- radius_difference / 2 above 0)");
  // a table file replaces the profiles it would be computed from (docs/model.md §27.8)
  if (!s.geometry.table.empty())
    for (const char* key : {"wheel", "wheel_L", "wheel_R", "rail", "inclination", "gauge", "flange_back_distance",
                            "table_step", "table_half_range"})
      if (s.keys_set.contains(std::string("geometry.") + key))
        fail(std::string("geometry.") + key, "describes the profiles; geometry.table replaces them: give one or the other");
  if (!(s.derail_limit > s.parameters.delta))
    fail("run.derail_limit", "must be larger than the flange clearance parameters.delta");
  if (std::abs(s.initial[Y]) >= s.derail_limit) fail("initial.y", "must be inside run.derail_limit");
  const auto& in = s.integrator;
  if (in.method != Method::DormandPrince || !in.adaptive) {
    if (!(in.dt > 0.0) || in.dt > s.duration) fail("integrator.dt", "must be > 0 and <= run.duration");
    const double ratio = s.output_interval / in.dt;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
      fail("output.interval", "must be a whole multiple of integrator.dt for a fixed-step method");
  }
  if (s.duration / s.output_interval > 1e9) fail("output.interval", "gives more than 1e9 output rows");
  if (in.method == Method::DormandPrince && in.adaptive && s.duration / in.max_step > 1e10)
    fail("integrator.max_step", "allows more than 1e10 steps");
  if (in.method != Method::DormandPrince && s.duration / in.dt > 1e11)
    fail("integrator.dt", "needs more than 1e11 steps");
  // --- wear (docs/wear.md); checks that need the wear run itself (n_seg >= 17 for the
  // harmonic orders 1-8, files) are made by validate_for_wear().
  const WearSettings& w = s.wear;
  if (w.output_interval > w.distance) fail("wear.output_interval", "must not exceed wear.distance");
  if (w.output_interval > 0.0 && w.distance / w.output_interval > 1e6)
    fail("wear.output_interval", "gives more than 1e6 profile snapshots");
  if (!(w.max_depth < 0.01 * s.parameters.r0)) fail("wear.max_depth_per_step", "must be < 1 % of parameters.r0");
  // a reprofiling limit the validity guard would stop the run before (docs/model.md §15)
  const double guard = wear::validity_oor_limit(s.parameters);
  char guard_text[80];
  std::snprintf(guard_text, sizeof guard_text, " (0.1 x parameters.delta = %.4g mm)", guard * 1e3);
  if (!(w.limits.oor < guard)) fail("wear.limit_oor", std::string("must be below the validity guard's OOR") + guard_text);
  if (!(2.0 * w.limits.harmonic < guard))
    fail("wear.limit_harmonic", std::string("must be below half the validity guard's OOR") + guard_text);
  if (w.contact_filter && !wear::contact_filter_resolves(s.parameters.n_seg, s.parameters.a, s.parameters.r0)) {
    char why[120];
    std::snprintf(why, sizeof why, "needs segments shorter than the contact length 2a: parameters.n_seg > pi r0 / a = %.1f",
                  std::numbers::pi * s.parameters.r0 / s.parameters.a);
    fail("wear.contact_filter", why);
  }
  if (!(w.limits.radius_loss < 0.1 * s.parameters.r0))
    fail("wear.limit_radius_loss", "must be < 10 % of parameters.r0 (the wheel stays a cylinder of radius r0)");
  // reprofiling cycles end at the wheel's life, the radius loss limit (docs/model.md §19)
  if (w.reprofile && !w.limits.enabled)
    fail("wear.reprofile", "needs the reprofiling limits and wear.limit_radius_loss, the end of the wheel's life "
                           "(wear.limits = false)");
  if (w.reprofile && !(w.machining_allowance < w.limits.radius_loss))
    fail("wear.machining_allowance", "must be below wear.limit_radius_loss (one cut would end the wheel's life)");
  for (int j = 0; j < 2; ++j) {
    const std::string side = j == 0 ? "L" : "R";
    double total = std::abs(w.radius_offset[j]);
    for (const ProfileHarmonic& h : w.harmonics[j]) {
      if (2 * static_cast<long long>(h.order) >= s.parameters.n_seg)  // any int order, no overflow
        fail("wear.harmonics_" + side, "order " + std::to_string(h.order) +
                                           " needs more than parameters.n_seg / 2 segments");
      total += std::abs(h.amplitude);
    }
    if (!(total < 0.1 * s.parameters.r0))
      fail("wear.harmonics_" + side, "initial radius deviations must stay below 10 % of parameters.r0");
  }
}

std::vector<std::string> warnings(const Scenario& s) {
  std::vector<std::string> w;
  const ContactSettings& c = s.parameters.contact;
  if (c.spin && !law_has_spin(c.law))
    w.push_back(s.source + ": contact.spin: the creep law " + to_string(c.law) +
                " has no spin creepage; spin = true changes nothing (docs/model.md §14)");
  return w;
}

namespace {

// The checks of a wear run on one wheelset and on a vehicle alike.
void validate_wear_settings(const Scenario& s) {
  // the wear passages integrate the rigid vertical model (docs/model.md §17): a track model
  // would be ignored, so it is refused rather than silently replaced
  if (s.parameters.vertical.model == VerticalModel::Track)
    throw ScenarioError(s.source + ": model.vertical: the wear model runs the rigid vertical model only (docs/model.md "
                        "§17); use vertical = \"rigid\" for wear and life");
  const int n = s.parameters.n_seg;
  if (n < 2 * wear::harmonic_orders + 1)
    throw ScenarioError(s.source + ": parameters.n_seg: must be >= 17 for a wear run (harmonic orders 1-8)");
  const double q = s.wear.gpe_angle / (2.0 * std::numbers::pi / n);
  if (std::abs(q - std::round(q)) > 1e-9 * std::max(1.0, std::abs(q)))
    throw ScenarioError(s.source + ": wear.gpe_angle: must be a whole number of segments (360 deg / n_seg)");
  const auto radii = wear::initial_radii(s.parameters, s.wear);
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j)
    for (double v : radii[static_cast<std::size_t>(j)])
      if (!(std::isfinite(v) && std::abs(v - s.parameters.r0) < 0.1 * s.parameters.r0))
        throw ScenarioError(s.source + ": wear: the initial radius of wheel " + side[j] +
                            " leaves 10 % of parameters.r0");
  // a run must start inside its limits, or it would end before its first step
  const struct {
    wear::WearEnd end;
    const char* key;
    double bound;
    bool on;
  } bounds[] = {{wear::WearEnd::LimitOor, "wear.limit_oor", s.wear.limits.oor, s.wear.limits.enabled},
                {wear::WearEnd::LimitHarmonic, "wear.limit_harmonic", s.wear.limits.harmonic, s.wear.limits.enabled},
                {wear::WearEnd::GuardOor, "wear", wear::validity_oor_limit(s.parameters), true}};
  for (const auto& b : bounds)
    if (b.on && !(wear::limit_measure(b.end, radii, radii) < b.bound))
      throw ScenarioError(s.source + ": " + b.key + ": the initial profile already reaches " +
                          (b.end == wear::WearEnd::GuardOor ? "the validity guard's OOR" : "this limit"));
}

}  // namespace

void validate_for_wear(const Scenario& s) {
  // the single wheelset's wear run (and fleet) on a bogie or a car is refused rather than
  // replaced by its first wheelset; `wheelset wear` and `life` run the vehicle's own loop
  // (docs/model.md §29.14, §29.15)
  if (s.parameters.vehicle.vehicle != Vehicle::wheelset)
    throw ScenarioError(s.source + ": model.vehicle: this runs the single wheelset's wear only (docs/model.md §29.14: "
                        "`wheelset wear` and `life` run a bogie or a car, fleet does not); use vehicle = \"wheelset\"");
  validate_wear_settings(s);
}

void validate_for_vehicle_wear(const Scenario& s) {
  validate_wear_settings(s);
  // what the vehicle's loop does not hold (docs/model.md §29.14): the Newton start's
  // monodromy is one wheelset's 6 x 6, and a turning is the single wheelset's (§19)
  if (s.wear.newton_resettle)
    throw ScenarioError(s.source + ": wear.newton_resettle: not built for a bogie or a car (docs/model.md §29.14); "
                        "the vehicle resettles by wear.resettle_revolutions");
  if (s.wear.reprofile)
    throw ScenarioError(s.source + ": wear.reprofile: reprofiling cycles run on the single wheelset only "
                        "(docs/model.md §29.14); a vehicle's run ends at its first reprofiling limit");
}

void validate_for_life(const Scenario& s) {
  if (s.parameters.vehicle.vehicle == Vehicle::wheelset) return validate_for_wear(s);
  Scenario t = s;
  t.wear.reprofile = false;
  validate_for_vehicle_wear(t);
}

bool use_life_wear_loop(Scenario& s, bool exact) {
  if (exact || s.parameters.vehicle.vehicle != Vehicle::wheelset) return false;
  for (const char* key : {"wear.n_rev", "wear.newton_resettle", "wear.resettle_revolutions"})
    if (s.keys_set.contains(key)) return false;
  s.wear.newton_resettle = true;
  s.wear.n_rev = 1;
  return true;
}

}  // namespace wheelset
