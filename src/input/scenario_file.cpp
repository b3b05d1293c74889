#include "wheelset/input/scenario_file.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <vector>

#include <toml++/toml.h>

#include "wheelset/input/units.hpp"
#include "wheelset/input/profile_text.hpp"

namespace wheelset {

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string suggestion(std::string_view key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = 1000;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  if (best_d <= std::max<std::size_t>(2, key.size() / 3)) return " (did you mean '" + best + "'?)";
  return {};
}

// One key a section accepts, and how to store its value.
struct Field {
  std::string name;
  enum Type { Quantity, Integer, Boolean, String } type;
  std::string kind;  // quantity kind for units::parse_as
  std::function<void(Scenario&, double)> set_number;
  std::function<void(Scenario&, const std::string&)> set_string;
  std::function<std::string(double)> check;  // empty string when admissible
};

std::string positive(double v) { return v > 0.0 ? std::string() : "must be > 0"; }
std::string finite(double) { return {}; }

struct Section {
  std::string name;
  std::vector<Field> fields;
};

// [wear] (docs/wear.md). k_w, rho, c, n_seg are read from [parameters] only; this
// section holds the settings of the wear loop.
Section wear_section() {
  Section wear{"wear", {}};
  auto at_least = [](int lo) {
    return [lo](double v) { return v >= lo ? std::string() : "must be >= " + std::to_string(lo); };
  };
  auto non_negative = [](double v) { return v >= 0.0 ? std::string() : "must be >= 0"; };
  wear.fields.push_back({"distance", Field::Quantity, "distance",
                         [](Scenario& s, double v) { s.wear.distance = v; }, {}, positive});
  wear.fields.push_back({"max_depth_per_step", Field::Quantity, "length",
                         [](Scenario& s, double v) { s.wear.max_depth = v; }, {}, positive});
  wear.fields.push_back({"n_rev", Field::Integer, "count",
                         [](Scenario& s, double v) { s.wear.n_rev = static_cast<int>(v); }, {}, at_least(1)});
  wear.fields.push_back({"settle_revolutions", Field::Integer, "count",
                         [](Scenario& s, double v) { s.wear.settle_revolutions = static_cast<int>(v); }, {},
                         at_least(0)});
  wear.fields.push_back({"resettle_revolutions", Field::Integer, "count",
                         [](Scenario& s, double v) { s.wear.resettle_revolutions = static_cast<int>(v); }, {},
                         at_least(0)});
  wear.fields.push_back({"newton_resettle", Field::Boolean, "",
                         [](Scenario& s, double v) { s.wear.newton_resettle = v != 0.0; }, {}, {}});
  wear.fields.push_back({"output_interval", Field::Quantity, "distance",
                         [](Scenario& s, double v) { s.wear.output_interval = v; }, {}, non_negative});
  wear.fields.push_back({"max_steps", Field::Integer, "count",
                         [](Scenario& s, double v) { s.wear.max_steps = static_cast<long>(v); }, {}, at_least(1)});
  wear.fields.push_back({"checkpoint_interval", Field::Quantity, "time",
                         [](Scenario& s, double v) { s.wear.checkpoint_interval = v; }, {}, non_negative});
  // reprofiling limits (docs/model.md §15); their admissible range against the validity
  // guard is checked by validate()
  wear.fields.push_back({"limits", Field::Boolean, "", [](Scenario& s, double v) { s.wear.limits.enabled = v != 0.0; }, {}, {}});
  wear.fields.push_back({"contact_filter", Field::Boolean, "",
                         [](Scenario& s, double v) { s.wear.contact_filter = v != 0.0; }, {}, {}});
  wear.fields.push_back({"limit_oor", Field::Quantity, "length",
                         [](Scenario& s, double v) { s.wear.limits.oor = v; }, {}, positive});
  wear.fields.push_back({"limit_harmonic", Field::Quantity, "length",
                         [](Scenario& s, double v) { s.wear.limits.harmonic = v; }, {}, positive});
  wear.fields.push_back({"limit_radius_loss", Field::Quantity, "length",
                         [](Scenario& s, double v) { s.wear.limits.radius_loss = v; }, {}, positive});
  // reprofiling cycles (docs/model.md §19); the allowance's range is checked by validate()
  wear.fields.push_back({"reprofile", Field::Boolean, "", [](Scenario& s, double v) { s.wear.reprofile = v != 0.0; }, {}, {}});
  wear.fields.push_back({"machining_allowance", Field::Quantity, "length",
                         [](Scenario& s, double v) { s.wear.machining_allowance = v; }, {}, non_negative});
  wear.fields.push_back({"gpe_angle", Field::Quantity, "angle",
                         [](Scenario& s, double v) { s.wear.gpe_angle = v; }, {}, finite});
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j) {
    wear.fields.push_back({std::string("radius_offset_") + side[j], Field::Quantity, "length",
                           [j](Scenario& s, double v) { s.wear.radius_offset[j] = v; }, {}, finite});
    wear.fields.push_back({std::string("harmonics_") + side[j], Field::String, "", {},
                           [j](Scenario& s, const std::string& v) { s.wear.harmonics[j] = input::parse_harmonics(v); }, {}});
    wear.fields.push_back({std::string("profile_") + side[j], Field::String, "", {},
                           [j](Scenario& s, const std::string& v) {
                             if (v.empty()) throw std::invalid_argument("must name a CSV file");
                             s.wear.measured_profile[j] = v;
                           },
                           {}});
  }
  // the wear constants are parameters (docs/model.md §2): one place only, with a pointer
  for (const char* name : {"k_w", "rho", "c", "n_seg"}) {
    const std::string key(name);
    const std::string kind(key == "k_w" ? "wear_coefficient" : key == "rho" ? "density" : key == "c" ? "length" : "count");
    wear.fields.push_back({key, key == "n_seg" ? Field::Integer : Field::Quantity, kind,
                           [key](Scenario&, double) {
                             throw std::invalid_argument("is a model parameter: set it as " + key +
                                                         " in [parameters] (docs/wear.md)");
                           },
                           {}, {}});
  }
  return wear;
}

// "must be one of "a", "b" (got "x") (did you mean ...?)" for a name outside `names`.
std::string not_one_of(const std::string& got, const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
  return "must be one of " + list + " (got \"" + got + "\")" + suggestion(got, names);
}

// Polach's constants as keys of [contact] (docs/model.md §13.4).
struct PolachKey {
  const char* name;
  const char* kind;
  double PolachParameters::*field;
};
std::vector<PolachKey> polach_keys() {
  return {{"polach_mu0", "dimensionless", &PolachParameters::mu0}, {"polach_kA", "dimensionless", &PolachParameters::kA},
          {"polach_kS", "dimensionless", &PolachParameters::kS},   {"polach_A", "dimensionless", &PolachParameters::A},
          {"polach_B", "slowness", &PolachParameters::B}};
}

// [contact] (docs/model.md §14, docs/contact.md): the creep law, the patch, spin and the
// law's constants, stored in Parameters::contact.
Section contact_section() {
  Section contact{"contact", {}};
  contact.fields.push_back({"creep_law", Field::String, "", {},
                            [](Scenario& s, const std::string& v) {
                              if (parse_creep_law(v, s.parameters.contact.law)) return;
                              std::vector<std::string> names;
                              for (CreepLaw law : creep_laws) names.emplace_back(to_string(law));
                              throw std::invalid_argument(not_one_of(v, names));
                            },
                            {}});
  contact.fields.push_back({"patch", Field::String, "", {},
                            [](Scenario& s, const std::string& v) {
                              if (!parse_patch_model(v, s.parameters.contact.patch))
                                throw std::invalid_argument(not_one_of(v, {"fixed", "hertz"}));
                            },
                            {}});
  contact.fields.push_back({"spin", Field::Boolean, "",
                            [](Scenario& s, double v) { s.parameters.contact.spin = v != 0.0; }, {}, {}});
  // the ranges are those of check_contact(), applied to a copy holding only this value
  contact.fields.push_back({"poisson", Field::Quantity, "dimensionless",
                            [](Scenario& s, double v) { s.parameters.contact.poisson = v; }, {},
                            [](double v) {
                              ContactSettings c;
                              c.poisson = v;
                              return check_contact(c, 1.0).reason;
                            }});
  const char* grid_keys[2] = {"fastsim_nx", "fastsim_ny"};
  for (int k = 0; k < 2; ++k)
    contact.fields.push_back({grid_keys[k], Field::Integer, "count",
                              [k](Scenario& s, double v) {
                                (k == 0 ? s.parameters.contact.fastsim_nx : s.parameters.contact.fastsim_ny) =
                                    static_cast<int>(v);
                              },
                              {},
                              [k](double v) {
                                if (!(v >= 2.0 && v <= 1000.0)) return std::string("must be in 2 ... 1000");
                                ContactSettings c;
                                (k == 0 ? c.fastsim_nx : c.fastsim_ny) = static_cast<int>(v);
                                return check_contact(c, 1.0).reason;
                              }});
  contact.fields.push_back({"polach_set", Field::String, "", {},
                            [](Scenario& s, const std::string& v) {
                              PolachSet set = PolachSet::dry;
                              if (!parse_polach_set(v, set)) throw std::invalid_argument(not_one_of(v, {"dry", "wet"}));
                              // a constant the file sets one by one keeps its value, in either order
                              const PolachParameters given = s.parameters.contact.polach;
                              PolachParameters& p = s.parameters.contact.polach;
                              p = polach_parameters(set);
                              for (const PolachKey& k : polach_keys())
                                if (s.keys_set.count(std::string("contact.") + k.name) != 0) p.*k.field = given.*k.field;
                            },
                            {}});
  // Polach's constants one by one, over polach_set; validate() checks their ranges
  for (const PolachKey& k : polach_keys()) {
    const auto field = k.field;
    contact.fields.push_back({k.name, Field::Quantity, k.kind,
                              [field](Scenario& s, double v) { s.parameters.contact.polach.*field = v; }, {}, finite});
  }
  return contact;
}

// [model] vertical and [vertical] (docs/model.md §17): the vertical model and the
// parameters of the track variant, stored in Parameters::vertical.
std::vector<Section> vertical_sections() {
  Section model{"model", {}};
  model.fields.push_back({"vertical", Field::String, "", {},
                          [](Scenario& s, const std::string& v) {
                            if (!parse_vertical_model(v, s.parameters.vertical.model))
                              throw std::invalid_argument(not_one_of(v, {"rigid", "track"}));
                          },
                          {}});
  Section vertical{"vertical", {}};
  for (const VerticalKeyInfo& info : vertical_key_table()) {
    double VerticalParameters::*field = info.field;
    vertical.fields.push_back({std::string(info.name), Field::Quantity, std::string(info.dimension),
                               [field](Scenario& s, double v) { s.parameters.vertical.*field = v; }, {},
                               [&info](double v) { return check_vertical(info, v); }});
  }
  return {model, vertical};
}

std::vector<Section> schema() {
  std::vector<Section> sections;

  Section meta{"scenario", {}};
  meta.fields.push_back({"name", Field::String, "", {}, [](Scenario& s, const std::string& v) { s.name = v; }, {}});
  meta.fields.push_back({"description", Field::String, "", {},
                         [](Scenario& s, const std::string& v) { s.description = v; }, {}});
  sections.push_back(meta);

  Section params{"parameters", {}};
  for (const ParameterInfo& info : parameter_table()) {
    const std::string name(info.name);
    Field f{name, info.field == nullptr ? Field::Integer : Field::Quantity, std::string(info.dimension),
            [name](Scenario& s, double v) { set_parameter(s.parameters, name, v); }, {},
            [&info](double v) { return check_parameter(info, v); }};
    params.fields.push_back(f);
  }
  sections.push_back(params);

  Section initial{"initial", {}};
  const char* kinds[state_size] = {"length", "length", "angle", "speed", "speed", "angular_velocity"};
  for (int i = 0; i < state_size; ++i)
    initial.fields.push_back({std::string(state_names[i]), Field::Quantity, kinds[i],
                              [i](Scenario& s, double v) { s.initial[i] = v; }, {}, finite});
  sections.push_back(initial);

  Section run{"run", {}};
  run.fields.push_back({"speed", Field::Quantity, "speed", [](Scenario& s, double v) { s.speed = v; }, {}, positive});
  run.fields.push_back({"duration", Field::Quantity, "time", [](Scenario& s, double v) { s.duration = v; }, {}, positive});
  run.fields.push_back({"derail_limit", Field::Quantity, "length",
                        [](Scenario& s, double v) { s.derail_limit = v; }, {}, positive});
  sections.push_back(run);

  Section integ{"integrator", {}};
  integ.fields.push_back({"method", Field::String, "", {},
                          [](Scenario& s, const std::string& v) {
                            if (!parse_method(v, s.integrator.method)) throw std::invalid_argument("must be one of \"euler\", \"rk4\", \"dopri5\" (got \"" + v + "\")");
                          },
                          {}});
  integ.fields.push_back({"dt", Field::Quantity, "time",
                          [](Scenario& s, double v) { s.integrator.dt = v; s.integrator.dt_given = true; }, {}, positive});
  integ.fields.push_back({"rtol", Field::Quantity, "dimensionless",
                          [](Scenario& s, double v) { s.integrator.rtol = v; }, {},
                          [](double v) -> std::string {
                            // below ~100 machine epsilons the error estimate is round-off
                            if (!(v >= 1e-13)) return "must be >= 1e-13 (double precision cannot meet a tighter relative tolerance)";
                            if (!(v < 1.0)) return "must be < 1";
                            return {};
                          }});
  integ.fields.push_back({"atol", Field::Quantity, "dimensionless",
                          [](Scenario& s, double v) { s.integrator.atol = v; }, {},
                          [](double v) -> std::string {
                            if (!(v > 0.0)) return "must be > 0";
                            if (!(v >= 1e-20)) return "must be >= 1e-20";
                            return {};
                          }});
  integ.fields.push_back({"max_step", Field::Quantity, "time",
                          [](Scenario& s, double v) { s.integrator.max_step = v; }, {}, positive});
  integ.fields.push_back({"adaptive", Field::Boolean, "", [](Scenario& s, double v) { s.integrator.adaptive = v != 0.0; }, {}, {}});
  integ.fields.push_back({"locate_events", Field::Boolean, "",
                          [](Scenario& s, double v) { s.integrator.locate_events = v != 0.0; }, {}, {}});
  sections.push_back(integ);

  Section out{"output", {}};
  out.fields.push_back({"interval", Field::Quantity, "time",
                        [](Scenario& s, double v) { s.output_interval = v; }, {}, positive});
  sections.push_back(out);

  sections.push_back(wear_section());
  sections.push_back(contact_section());
  for (Section& sec : vertical_sections()) sections.push_back(std::move(sec));
  return sections;
}

std::string where(const std::string& source, const toml::source_region& r) {
  std::string w = source;
  if (r.begin.line > 0) {
    w.push_back(':');
    w.append(std::to_string(r.begin.line));
  }
  return w;
}

std::string describe(const toml::node& n) {
  if (n.is_string()) return "\"" + n.as_string()->get() + "\"";
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) {
    std::ostringstream o;
    o << n.as_floating_point()->get();
    return o.str();
  }
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  return "a date/time";
}

// A measured profile's path is relative to the scenario file's directory.
void read_measured_profiles(Scenario& s) {
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j) {
    const std::string& file = s.wear.measured_profile[j];
    if (file.empty()) continue;
    std::filesystem::path path(file);
    if (!path.is_absolute()) path = std::filesystem::path(s.source).parent_path() / path;
    try {
      s.wear.measured[j] = input::read_measured_profile(path.string());
    } catch (const std::exception& e) {
      throw ScenarioError(s.source + ": wear.profile_" + side[j] + ": " + e.what());
    }
  }
}

}  // namespace

Scenario parse_scenario(std::string_view toml_text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::string msg(e.description());
    throw ScenarioError(where(source, e.source()) + ": malformed TOML: " + msg);
  }
  Scenario s;  // defaults of docs/model.md §2 and of the run
  s.source = source;
  const std::vector<Section> sections = schema();
  std::vector<std::string> section_names;
  for (const auto& sec : sections) section_names.push_back(sec.name);

  for (auto&& [key, node] : root) {
    const std::string k(key.str());
    auto sec = std::find_if(sections.begin(), sections.end(), [&](const Section& x) { return x.name == k; });
    if (sec == sections.end())
      throw ScenarioError(where(source, node.source()) + ": unknown section '" + k + "'" +
                          suggestion(k, section_names));
    const toml::table* tbl = node.as_table();
    if (tbl == nullptr)
      throw ScenarioError(where(source, node.source()) + ": '" + k + "' must be a table ([" + k + "])");
    std::vector<std::string> field_names;
    for (const auto& f : sec->fields) field_names.push_back(f.name);
    for (auto&& [fkey, value_binding] : *tbl) {
      const toml::node& value = value_binding;  // named reference: lambdas may capture it (clang 14)
      const std::string fk(fkey.str());
      const std::string full = k + "." + fk;
      const std::string at = where(source, value.source());
      auto field = std::find_if(sec->fields.begin(), sec->fields.end(),
                                [&](const Field& f) { return f.name == fk; });
      if (field == sec->fields.end())
        throw ScenarioError(at + ": unknown key '" + full + "'" + suggestion(fk, field_names));
      auto bad_type = [&](const std::string& want) {
        throw ScenarioError(at + ": " + full + ": expected " + want + ", got " + describe(value));
      };
      try {
        switch (field->type) {
          case Field::String:
            if (!value.is_string()) bad_type("a string");
            field->set_string(s, value.as_string()->get());
            break;
          case Field::Boolean:
            if (!value.is_boolean()) bad_type("true or false");
            field->set_number(s, value.as_boolean()->get() ? 1.0 : 0.0);
            break;
          case Field::Integer: {
            if (!value.is_integer()) bad_type("a whole number");
            const double v = static_cast<double>(value.as_integer()->get());
            if (field->check) {
              const std::string why = field->check(v);
              if (!why.empty()) throw std::invalid_argument(why + " (got " + describe(value) + ")");
            }
            // a count is stored in an int (max_steps in a long): one beyond would not convert
            using int_range = std::numeric_limits<int>;
            if (v > int_range::max() || v < int_range::min())
              throw std::invalid_argument((v > 0.0 ? "must be <= " + std::to_string(int_range::max())
                                                   : "must be >= " + std::to_string(int_range::min())) +
                                          " (got " + describe(value) + ")");
            field->set_number(s, v);
            break;
          }
          case Field::Quantity: {
            double v = 0.0;
            if (value.is_integer()) v = units::bare_number_as(static_cast<double>(value.as_integer()->get()), field->kind);
            else if (value.is_floating_point()) v = units::bare_number_as(value.as_floating_point()->get(), field->kind);
            else if (value.is_string()) v = units::parse_as(value.as_string()->get(), field->kind);
            else bad_type("a number (SI) or a quantity string such as \"0.2 mm\"");
            if (!std::isfinite(v)) throw std::invalid_argument("must be a finite number (got " + describe(value) + ")");
            if (field->check) {
              const std::string why = field->check(v);
              if (!why.empty()) throw std::invalid_argument(why + " (got " + describe(value) + ")");
            }
            field->set_number(s, v);
            break;
          }
        }
      } catch (const std::invalid_argument& e) {
        throw ScenarioError(at + ": " + full + ": " + e.what());
      }
      s.keys_set.insert(full);
    }
  }
  // the roll inertia defaults to the yaw inertia: an axisymmetric wheelset (§17)
  if (s.keys_set.count("parameters.I") != 0 && s.keys_set.count("vertical.I_x") == 0)
    s.parameters.vertical.I_x = s.parameters.I;
  read_measured_profiles(s);
  validate(s);
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw ScenarioError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open scenario file");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw ScenarioError(path + ": cannot read scenario file");
  Scenario s = parse_scenario(buf.str(), path);
  for (const std::string& w : warnings(s)) std::fprintf(stderr, "wheelset: warning: %s\n", w.c_str());
  return s;
}

}  // namespace wheelset
