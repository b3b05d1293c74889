// The key tables of docs/scenario.md, generated from the schema (results/scenario_toml.hpp).
#include <algorithm>

#include "wheelset/io/number_format.hpp"
#include "wheelset/results/scenario_toml.hpp"

namespace wheelset::results {

namespace {

std::string type_text(const input::ScenarioKey& k) {
  switch (k.type) {
    case input::KeyType::Quantity: {
      std::string q = k.quantity;
      std::replace(q.begin(), q.end(), '_', ' ');
      return q;
    }
    case input::KeyType::Integer: return "whole number";
    case input::KeyType::Boolean: return "true/false";
    case input::KeyType::Text: return "text";
  }
  return {};
}

std::string default_text(const input::ScenarioKey& k, const Scenario& defaults) {
  if (!k.get) return "-";
  const std::optional<input::KeyValue> v = k.get(defaults);
  if (!v) return "-";
  // built by append: `"`" + std::string` trips GCC 12's -Wrestrict false positive (GCC bug 105329)
  struct Text {
    const input::ScenarioKey& k;
    std::string operator()(double d) const { return quantity_text(d, k.quantity); }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& t) const { return std::string("\"").append(t).append("\""); }
  };
  if (const auto* t = std::get_if<std::string>(&*v); t != nullptr && t->empty()) return "none";
  return std::string("`").append(std::visit(Text{k}, *v)).append("`");
}

// '|' inside a cell would end it
std::string cell(std::string text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string scenario_keys_markdown(const std::vector<input::ScenarioKey>& keys) {
  const Scenario defaults;  // a file's defaults: docs/model.md §2 and those of the run
  std::string md;
  for (const std::string& section : input::scenario_sections(keys)) {
    std::string rows;
    for (const input::ScenarioKey& k : keys)
      if (k.section == section && k.documented)
        rows.append("| `").append(k.name).append("` | ").append(type_text(k)).append(" | ")
            .append(default_text(k, defaults)).append(" | ").append(cell(k.rule)).append(" | ")
            .append(cell(k.meaning)).append(" |\n");
    if (rows.empty()) continue;
    if (!md.empty()) md.append("\n");
    md.append("### `[").append(section).append("]`\n\n| key | type | default | rule | meaning |\n|---|---|---|---|---|\n");
    md.append(rows);
  }
  return md;
}

}  // namespace wheelset::results
