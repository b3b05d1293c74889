#include "wheelset/results/scenario_toml.hpp"

#include <sstream>

#include <toml++/toml.h>

#include "wheelset/units/units.hpp"
#include "wheelset/io/number_format.hpp"

namespace wheelset::results {

std::string quantity_text(double v, std::string_view quantity) {
  std::string t = io::format_number(v);
  if (quantity != "dimensionless") t.append(" ").append(units::si_unit(quantity));
  return t;
}

std::string scenario_toml(const Scenario& s, const std::vector<input::ScenarioKey>& keys) {
  toml::table root;
  for (const input::WrittenValue& w : input::scenario_values(s, keys)) {
    if (!root.contains(w.key->section)) root.insert(w.key->section, toml::table{});
    toml::table& section = *root[w.key->section].as_table();
    struct Insert {
      toml::table& section;
      const input::ScenarioKey& key;
      void operator()(double v) const { section.insert(key.name, quantity_text(v, key.quantity)); }
      void operator()(long long v) const { section.insert(key.name, static_cast<int64_t>(v)); }
      void operator()(bool v) const { section.insert(key.name, v); }
      void operator()(const std::string& v) const { section.insert(key.name, v); }
    };
    std::visit(Insert{section, *w.key}, w.value);
  }
  // basic strings with escapes, no indentation: one plain form for every value
  std::ostringstream out;
  out << toml::toml_formatter(root, toml::format_flags::none) << '\n';
  return out.str();
}

}  // namespace wheelset::results
