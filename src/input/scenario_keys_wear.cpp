// The rows of the scenario schema for [wear] (docs/wear.md): the settings of the wear loop.
// k_w, rho, c and n_seg are model parameters, read from [parameters] only.
#include "scenario_keys.hpp"

#include <charconv>

#include "wheelset/input/profile_text.hpp"

namespace wheelset::input {

namespace {

// the shortest text that reads back to v (v finite: validate() refused anything else)
std::string shortest(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// "ORDER: AMPLITUDE m, PHASE rad; ..." as parse_harmonics() reads it back, bit for bit
std::string harmonics_text(const std::vector<ProfileHarmonic>& hs) {
  std::string t;
  for (const ProfileHarmonic& h : hs)
    t += (t.empty() ? "" : "; ") + std::to_string(h.order) + ": " + shortest(h.amplitude) + " m, " +
         shortest(h.phase) + " rad";
  return t;
}

void per_wheel_rows(std::vector<ScenarioKey>& keys) {
  const char* side[2] = {"L", "R"};
  const char* wheel[2] = {"left", "right"};
  for (int j = 0; j < 2; ++j) {
    const std::string w = wheel[j];
    keys.push_back(quantity_key("wear", std::string("radius_offset_") + side[j], "length", finite(),
                                "uniform initial change of the " + w + " radius from r0 (a wheel diameter difference)",
                                [j](auto& s) -> auto& { return s.wear.radius_offset[j]; }));
    ScenarioKey h{"wear", std::string("harmonics_") + side[j], KeyType::Text, "",
                  "\"ORDER: AMPLITUDE[, PHASE]; ...\"",
                  "initial out-of-roundness of the " + w + " wheel, e.g. \"2: 20 um, 30 deg; 3: 5 um\"",
                  {}, {}, {}, {}, true};
    h.set = [j](Scenario& s, const KeyValue& v) { s.wear.harmonics[j] = parse_harmonics(std::get<std::string>(v)); };
    h.get = [j](const Scenario& s) -> std::optional<KeyValue> { return KeyValue(harmonics_text(s.wear.harmonics[j])); };
    h.written = [j](const Scenario& s) { return !s.wear.harmonics[j].empty(); };
    keys.push_back(std::move(h));
    ScenarioKey p{"wear", std::string("profile_") + side[j], KeyType::Text, "", "a CSV file",
                  "measured radius deviation of the " + w + " wheel (path relative to the scenario file)",
                  {}, {}, {}, {}, true};
    p.set = [j](Scenario& s, const KeyValue& v) {
      const std::string& file = std::get<std::string>(v);
      if (file.empty()) throw std::invalid_argument("must name a CSV file");
      s.wear.measured_profile[j] = file;
    };
    p.get = [j](const Scenario& s) -> std::optional<KeyValue> { return KeyValue(s.wear.measured_profile[j]); };
    p.written = [j](const Scenario& s) { return !s.wear.measured_profile[j].empty(); };
    keys.push_back(std::move(p));
  }
}

// the wear constants are parameters (docs/model.md §2): one place only, with a pointer
void pointer_rows(std::vector<ScenarioKey>& keys) {
  for (const char* name : {"k_w", "rho", "c", "n_seg"}) {
    const std::string key(name);
    const std::string kind(key == "k_w" ? "wear_coefficient" : key == "rho" ? "density" : key == "c" ? "length" : "count");
    ScenarioKey k{"wear", key, key == "n_seg" ? KeyType::Integer : KeyType::Quantity, kind, "", "", {}, {}, {}, {},
                  false};
    k.set = [key](Scenario&, const KeyValue&) {
      throw std::invalid_argument("is a model parameter: set it as " + key + " in [parameters] (docs/wear.md)");
    };
    keys.push_back(std::move(k));
  }
}

}  // namespace

std::vector<ScenarioKey> wear_keys() {
  std::vector<ScenarioKey> keys;
  auto q = [&keys](const char* name, const char* quantity, Rule rule, const char* meaning, auto ref) {
    keys.push_back(quantity_key("wear", name, quantity, std::move(rule), meaning, ref));
  };
  auto n = [&keys](const char* name, Rule rule, const char* meaning, auto ref) {
    keys.push_back(integer_key("wear", name, std::move(rule), meaning, ref));
  };
  auto b = [&keys](const char* name, const char* meaning, auto ref) { keys.push_back(boolean_key("wear", name, meaning, ref)); };
  q("distance", "distance", positive(), "requested running distance", [](auto& s) -> auto& { return s.wear.distance; });
  q("max_depth_per_step", "length", positive(), "largest radius loss of any segment in one wear step (< 1 % of r0)",
    [](auto& s) -> auto& { return s.wear.max_depth; });
  n("n_rev", at_least(1), "revolutions averaged per wear step", [](auto& s) -> auto& { return s.wear.n_rev; });
  n("settle_revolutions", at_least(0), "revolutions simulated before averaging in the first step",
    [](auto& s) -> auto& { return s.wear.settle_revolutions; });
  n("resettle_revolutions", at_least(0), "the same in later steps, which start from the carried-over state",
    [](auto& s) -> auto& { return s.wear.resettle_revolutions; });
  b("newton_resettle", "later steps start on the periodic response by a probe revolution and a Newton step "
                       "(docs/model.md §23) instead of resettle_revolutions",
    [](auto& s) -> auto& { return s.wear.newton_resettle; });
  q("output_interval", "distance", non_negative(), "distance between profile snapshots (0: distance / 10)",
    [](auto& s) -> auto& { return s.wear.output_interval; });
  q("gpe_angle", "angle", finite(), "wheel-fixed angle of the left GPE (right: gpe_angle + beta); a whole number of segments",
    [](auto& s) -> auto& { return s.wear.gpe_angle; });
  n("max_steps", at_least(1), "wear-step budget of the validity guard's step floor",
    [](auto& s) -> auto& { return s.wear.max_steps; });
  q("checkpoint_interval", "time", non_negative(), "wall time between two checkpoints of `wheelset wear` (0: every step)",
    [](auto& s) -> auto& { return s.wear.checkpoint_interval; });
  b("contact_filter", "spread each passage's wear over the contact length 2a (docs/model.md §15); needs n_seg > pi r0 / a",
    [](auto& s) -> auto& { return s.wear.contact_filter; });
  // reprofiling limits (docs/model.md §15); their range against the validity guard is checked by validate()
  b("limits", "stop at the first reprofiling limit (false: run on to distance or the validity guard)",
    [](auto& s) -> auto& { return s.wear.limits.enabled; });
  q("limit_oor", "length", positive(), "peak-to-peak out-of-roundness of either wheel that ends the run",
    [](auto& s) -> auto& { return s.wear.limits.oor; });
  q("limit_harmonic", "length", positive(), "amplitude of any harmonic order 1..8 of either wheel that ends the run",
    [](auto& s) -> auto& { return s.wear.limits.harmonic; });
  q("limit_radius_loss", "length", positive(), "mean radius lost since the start by either wheel (< 10 % of r0)",
    [](auto& s) -> auto& { return s.wear.limits.radius_loss; });
  // reprofiling cycles (docs/model.md §19); the allowance's range is checked by validate()
  b("reprofile", "at limit_oor or limit_harmonic turn both wheels and go on until limit_radius_loss (docs/model.md §19)",
    [](auto& s) -> auto& { return s.wear.reprofile; });
  q("machining_allowance", "length", non_negative(),
    "with reprofile: the cut goes this far below the smallest radius of either wheel (< limit_radius_loss)",
    [](auto& s) -> auto& { return s.wear.machining_allowance; });
  per_wheel_rows(keys);
  pointer_rows(keys);
  return keys;
}

}  // namespace wheelset::input
