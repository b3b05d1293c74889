// wheelset.Scenario: from a TOML file, a dict or keyword arguments (one per section). A
// dict is read key by key through the scenario schema (input/scenario_schema.hpp), the
// same checks and messages as a file, without TOML text in between.
#include "common.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/input/scenario_schema.hpp"
#include "wheelset/io/number_format.hpp"
#include "wheelset/results/scenario_toml.hpp"

namespace wheelset::python {

namespace {

// A Python value as the schema reads it; a float stays a float (the reader refuses a float
// where a whole number belongs, as in a file), an integer of any integral type an integer.
input::SourceValue source_value(py::handle v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (PyIndex_Check(v.ptr())) {
    const py::int_ i(py::reinterpret_borrow<py::object>(v));
    int overflow = 0;
    const long long value = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow != 0) return input::OtherValue{py::repr(i).cast<std::string>()};
    return value;
  }
  if (PyFloat_Check(v.ptr()) || PyNumber_Check(v.ptr())) return v.cast<double>();
  if (py::isinstance<py::dict>(v)) return input::OtherValue{"a table"};
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) return input::OtherValue{"an array"};
  throw std::invalid_argument(key + ": a " + std::string(py::str(py::type::of(v).attr("__name__"))) +
                              " cannot be a scenario value (give a number, a string or a bool)");
}

// start with the keys of `sections` ({section: {key: value}}) set, checked and validated.
Scenario with_sections(Scenario start, const py::dict& sections) {
  const std::string where = start.source;
  input::ScenarioBuilder builder(std::move(start));
  for (auto [k, v] : sections) {
    const std::string name = py::str(k);
    builder.check_section(name, where);
    if (!py::isinstance<py::dict>(v))
      throw ScenarioError(where + ": '" + name + "' must be a table, given as a dict, e.g. run={\"speed\": \"90 km/h\"}");
    for (auto [fk, fv] : v.cast<py::dict>()) {
      const std::string field = py::str(fk);
      builder.set(name, field, source_value(fv, name + "." + field), where);
    }
  }
  return builder.finish();
}

Scenario make_scenario(py::object source, const py::dict& sections) {
  if (source.is_none()) {
    if (sections.empty()) {
      Scenario s = default_scenario();
      validate(s);
      return s;
    }
    Scenario start;
    start.source = "<dict>";
    return with_sections(std::move(start), sections);
  }
  if (py::isinstance<py::dict>(source)) {
    Scenario start;
    start.source = "<dict>";
    Scenario s = with_sections(std::move(start), source.cast<py::dict>());
    return sections.empty() ? s : with_sections(std::move(s), sections);
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
  Scenario s = input::load_scenario(path);  // the file as the CLI reads it (and its messages)
  if (sections.empty()) return s;
  return with_sections(std::move(s), sections);
}

// {section: {key: value}} of every key a writer writes: a quantity as "<value> <SI unit>"
// (it reads back exactly, an angle with its unit), whole numbers, bools and text as such.
py::dict scenario_dict(const Scenario& s) {
  py::dict d;
  for (const input::WrittenValue& w : input::scenario_values(s)) {
    const py::str section(w.key->section);
    if (!d.contains(section)) d[section] = py::dict();
    py::dict sec = d[section];
    struct Value {
      const input::ScenarioKey& key;
      py::object operator()(double v) const { return py::str(results::quantity_text(v, key.quantity)); }
      py::object operator()(long long v) const { return py::int_(v); }
      py::object operator()(bool v) const { return py::bool_(v); }
      py::object operator()(const std::string& v) const { return py::str(v); }
    };
    sec[py::str(w.key->name)] = std::visit(Value{*w.key}, w.value);
  }
  return d;
}

py::dict parameters_dict(const Scenario& s) {
  py::dict d;
  for (const ParameterInfo& info : parameter_table())
    d[py::str(std::string(info.name))] = get_parameter(s.parameters, info.name);
  return d;
}

const char* scenario_doc =
    "A scenario: model parameters, speed, initial state, integrator, output and wear settings\n"
    "(docs/scenario.md), validated, in SI units.\n\n"
    "Scenario()                       the built-in default of `wheelset run` without a file\n"
    "Scenario('examples/x.toml')      a TOML scenario file\n"
    "Scenario({'run': {'speed': '90 km/h'}, 'parameters': {'e_L': '0.2 mm'}})\n"
    "Scenario(run={'speed': 25}, parameters={'e_L': 2e-4, 'beta': '45 deg'})\n"
    "Scenario('examples/x.toml', run={'speed': '30 m/s'})   a file with sections overridden\n\n"
    "Sections and keys are those of the file (scenario, parameters, initial, run, integrator,\n"
    "output, wear). A float is SI (speed 25 is 25 m/s), a string carries its unit ('0.2 mm',\n"
    "'45 deg', '90 km/h'); an angle needs its unit. Without a file, the defaults of\n"
    "docs/model.md §2 apply. Anything unknown, mistyped or non-physical raises ValueError with\n"
    "the CLI's one-line message.";

}  // namespace

const Scenario& as_scenario(py::handle scenario) {
  if (!py::isinstance<Scenario>(scenario)) throw py::type_error("expected a wheelset.Scenario");
  return *scenario.cast<Scenario*>();
}

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", scenario_doc)
      .def(py::init([](py::object source, py::kwargs sections) { return make_scenario(source, sections); }),
           py::arg("source") = py::none(), "Scenario(source=None, **sections); see help(wheelset.Scenario)")
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("source", &Scenario::source, "Where the scenario came from (file path, '<dict>')")
      .def_property_readonly("speed", [](const Scenario& s) { return s.speed; }, "Forward speed v [m/s]")
      .def_property_readonly("duration", [](const Scenario& s) { return s.duration; }, "Simulated time [s]")
      .def_property_readonly("derail_limit", [](const Scenario& s) { return s.derail_limit; }, "[m]")
      .def_property_readonly("output_interval", [](const Scenario& s) { return s.output_interval; }, "[s]")
      .def_property_readonly("parameters", &parameters_dict, "Model parameters by name, SI units (docs/model.md §2)")
      .def("to_toml", [](const Scenario& s) { return results::scenario_toml(s); },
           "The scenario as TOML text that reads back to the same values")
      .def("to_dict", &scenario_dict,
           "{section: {key: value}} of every field: quantities as strings in SI units (\"0.0002 m\"), which read back exactly")
      .def("replace", [](const Scenario& s, py::kwargs sections) { return with_sections(s, sections); },
           "A copy with some keys changed: s.replace(run={'speed': '30 m/s'}, parameters={'e_L': '0.4 mm'})")
      .def("__repr__", [](const Scenario& s) {
        return "<wheelset.Scenario '" + s.name + "' from " + s.source + ", v = " + io::format_number(s.speed) + " m/s>";
      });
}

}  // namespace wheelset::python
