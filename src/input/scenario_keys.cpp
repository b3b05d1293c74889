// The rows of the scenario schema for the run: [scenario], [parameters], [initial], [run],
// [integrator], [output] (docs/scenario.md), and the rule and row helpers of scenario_keys.hpp.
#include "scenario_keys.hpp"

#include <cmath>

namespace wheelset::input {

Rule positive() {
  return {"> 0", [](double v) { return v > 0.0 ? std::string() : "must be > 0"; }};
}
Rule non_negative() {
  return {">= 0", [](double v) { return v >= 0.0 ? std::string() : "must be >= 0"; }};
}
Rule finite() {
  return {"finite", [](double) { return std::string(); }};
}
Rule at_least(int lo) {
  return {">= " + std::to_string(lo),
          [lo](double v) { return v >= lo ? std::string() : "must be >= " + std::to_string(lo); }};
}

std::string not_one_of(const std::string& got, const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
  return "must be one of " + list + " (got \"" + got + "\")" + did_you_mean(got, names);
}

ScenarioKey choice_key(std::string section, std::string name, std::vector<std::string> names, std::string meaning,
                       std::function<bool(Scenario&, const std::string&)> parse,
                       std::function<std::string(const Scenario&)> name_of) {
  std::string rule;
  for (const std::string& n : names) rule += (rule.empty() ? "`\"" : ", `\"") + n + "\"`";
  ScenarioKey k{std::move(section), std::move(name), KeyType::Text, "", "one of " + rule, std::move(meaning),
                {}, {}, {}, {}, true};
  k.set = [names, parse](Scenario& s, const KeyValue& v) {
    const std::string& text = std::get<std::string>(v);
    if (!parse(s, text)) throw std::invalid_argument(not_one_of(text, names));
  };
  if (name_of) k.get = [name_of](const Scenario& s) -> std::optional<KeyValue> { return KeyValue(name_of(s)); };
  return k;
}

namespace {

ScenarioKey text_key(std::string section, std::string name, std::string meaning,
                     std::string Scenario::*field) {
  ScenarioKey k{std::move(section), std::move(name), KeyType::Text, "", "text", std::move(meaning), {}, {}, {}, {},
                true};
  k.set = [field](Scenario& s, const KeyValue& v) { s.*field = std::get<std::string>(v); };
  k.get = [field](const Scenario& s) -> std::optional<KeyValue> { return KeyValue(s.*field); };
  return k;
}

Rule parameter_rule(const ParameterInfo& info) {
  static const char* const texts[] = {"> 0", ">= 0", "finite", "3 ... 100000"};
  return {texts[static_cast<int>(info.bound)], [&info](double v) { return check_parameter(info, v); }};
}

// [parameters] unbalance_L (j = 0), unbalance_R: a wheel's static unbalance instead of its
// eccentricity. It holds no value of its own: ScenarioBuilder::finish() sets e = U / m_w
// (docs/model.md §5.1), and writers write the eccentricity, which reads back exactly.
ScenarioKey unbalance_key(int j) {
  const std::string side = j == 0 ? "L" : "R", wheel = j == 0 ? "left" : "right";
  const Rule rule = non_negative();
  ScenarioKey k{"parameters", "unbalance_" + side, KeyType::Quantity, "mass_times_length", rule.text,
                "static unbalance of the " + wheel + " wheel (\"153.3 g m\"), instead of e_" + side + ": e_" + side +
                    " = unbalance_" + side + " / m_w",
                rule.check, {}, {}, {}, true};
  k.set = [j](Scenario& s, const KeyValue& v) { s.unbalance_read[j] = std::get<double>(v); };
  return k;
}

// [parameters] radius_difference: measured wheels' constant rolling-radius difference
// Delta r0 = r_L - r_R, with r0 their mean (docs/model.md §1.1). Written only where it is
// not 0, so that every file of a scenario without it stays as it was; the bound between it
// and r0 (both radii > 0) is validate_relations'.
ScenarioKey radius_difference_key() {
  const Rule rule{"finite, magnitude < 2 r0", finite().check};
  ScenarioKey k = quantity_key("parameters", "radius_difference", "length", rule,
                               "constant rolling-radius difference r_L - r_R of measured wheels, r0 being their "
                               "mean (docs/model.md §1.1)",
                               [](auto& s) -> auto& { return s.parameters.radius_difference; });
  k.written = [](const Scenario& s) { return s.parameters.radius_difference != 0.0; };
  return k;
}

// [parameters]: one row per row of parameter_table() (docs/model.md §2)
void parameter_rows(std::vector<ScenarioKey>& keys) {
  for (const ParameterInfo& info : parameter_table()) {
    if (info.field == nullptr) {
      keys.push_back(integer_key("parameters", std::string(info.name), parameter_rule(info), std::string(info.meaning),
                                 [](auto& s) -> auto& { return s.parameters.n_seg; }));
      continue;
    }
    const auto field = info.field;
    keys.push_back(quantity_key("parameters", std::string(info.name), std::string(info.dimension),
                                parameter_rule(info), std::string(info.meaning),
                                [field](auto& s) -> auto& { return s.parameters.*field; }));
    if (info.name == "lambda") keys.push_back(radius_difference_key());
    if (info.name == "e_R") {
      keys.push_back(unbalance_key(0));
      keys.push_back(unbalance_key(1));
    }
  }
}

void initial_rows(std::vector<ScenarioKey>& keys) {
  const char* kinds[state_size] = {"length", "length", "angle", "speed", "speed", "angular_velocity"};
  const char* meanings[state_size] = {"longitudinal displacement", "lateral displacement", "yaw angle",
                                      "longitudinal velocity", "lateral velocity", "yaw rate"};
  for (int i = 0; i < state_size; ++i)
    keys.push_back(quantity_key("initial", std::string(state_names[i]), kinds[i], finite(),
                                std::string("initial ") + meanings[i] + " (a column of timeseries.csv)",
                                [i](auto& s) -> auto& { return s.initial[i]; }));
}

Rule relative_tolerance() {
  return {">= 1e-13, < 1", [](double v) -> std::string {
            // below ~100 machine epsilons the error estimate is round-off
            if (!(v >= 1e-13)) return "must be >= 1e-13 (double precision cannot meet a tighter relative tolerance)";
            if (!(v < 1.0)) return "must be < 1";
            return {};
          }};
}

Rule absolute_tolerance() {
  return {">= 1e-20", [](double v) -> std::string {
            if (!(v > 0.0)) return "must be > 0";
            if (!(v >= 1e-20)) return "must be >= 1e-20";
            return {};
          }};
}

void integrator_rows(std::vector<ScenarioKey>& keys) {
  keys.push_back(choice_key(
      "integrator", "method", {"euler", "rk4", "dopri5"},
      "`euler`, `rk4`: fixed step (the paper's methods); `dopri5`: adaptive Dormand-Prince 5(4)",
      [](Scenario& s, const std::string& v) { return parse_method(v, s.integrator.method); },
      [](const Scenario& s) { return std::string(to_string(s.integrator.method)); }));
  ScenarioKey dt = quantity_key("integrator", "dt", "time", positive(),
                                "fixed step of euler and rk4; first step of dopri5 when given",
                                [](auto& s) -> auto& { return s.integrator.dt; });
  dt.set = [](Scenario& s, const KeyValue& v) {
    s.integrator.dt = std::get<double>(v);
    s.integrator.dt_given = true;
  };
  // an adaptive dopri5 whose dt was not set chooses its first step; every other run uses dt
  dt.written = [](const Scenario& s) {
    const IntegratorSettings& in = s.integrator;
    return in.dt_given || !in.adaptive || in.method != Method::DormandPrince;
  };
  keys.push_back(std::move(dt));
  keys.push_back(quantity_key("integrator", "rtol", "dimensionless", relative_tolerance(),
                              "dopri5 relative tolerance (a tighter one cannot be met in double precision)",
                              [](auto& s) -> auto& { return s.integrator.rtol; }));
  keys.push_back(quantity_key("integrator", "atol", "dimensionless", absolute_tolerance(),
                              "dopri5 absolute tolerance, in SI units of each state component",
                              [](auto& s) -> auto& { return s.integrator.atol; }));
  keys.push_back(quantity_key("integrator", "max_step", "time", positive(), "dopri5 largest step",
                              [](auto& s) -> auto& { return s.integrator.max_step; }));
  keys.push_back(boolean_key("integrator", "adaptive", "false: dopri5 with the constant step `dt` (convergence studies)",
                             [](auto& s) -> auto& { return s.integrator.adaptive; }));
  keys.push_back(boolean_key("integrator", "locate_events",
                             "dopri5: locate the flange contact switches (|y| = delta) as events",
                             [](auto& s) -> auto& { return s.integrator.locate_events; }));
}

}  // namespace

std::vector<ScenarioKey> run_keys() {
  std::vector<ScenarioKey> keys;
  keys.push_back(text_key("scenario", "name", "short name, printed and stored in summary.json", &Scenario::name));
  keys.push_back(text_key("scenario", "description", "free text", &Scenario::description));
  parameter_rows(keys);
  initial_rows(keys);
  keys.push_back(quantity_key("run", "speed", "speed", positive(), "forward speed v",
                              [](auto& s) -> auto& { return s.speed; }));
  keys.push_back(quantity_key("run", "duration", "time", positive(), "simulated time",
                              [](auto& s) -> auto& { return s.duration; }));
  keys.push_back(quantity_key("run", "derail_limit", "length", positive(),
                              "the run stops as derailed when |y| exceeds it; must exceed parameters.delta",
                              [](auto& s) -> auto& { return s.derail_limit; }));
  integrator_rows(keys);
  keys.push_back(quantity_key("output", "interval", "time", positive(),
                              "time between rows of timeseries.csv (dopri5 samples its dense output at exact multiples; "
                              "euler and rk4 need a whole multiple of dt)",
                              [](auto& s) -> auto& { return s.output_interval; }));
  return keys;
}

}  // namespace wheelset::input
