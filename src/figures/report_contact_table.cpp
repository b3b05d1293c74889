// The section of report.html that shows how much the answers depend on the contact model:
// study.json's numbers.contact_table, one row per creep law, patch and spin (docs/contact.md).
// Every value cell carries its number exactly, as the summary's answers do.
#include <cstddef>
#include <string>

#include "report_text.hpp"

namespace wheelset::figures::report {

namespace {

std::string text_cell(const json& row, const char* key) {
  return "<td>" + esc(row.contains(key) && row[key].is_string() ? row[key].get<std::string>() : std::string()) + "</td>";
}

// The GPE limit of one speed and what limits it (at e = 0 where none is admissible).
std::string limit_cells(const json& numbers, const std::string& key, const json& limit) {
  if (!limit.value("computed", false)) return "<td>not in the quick study</td><td></td>";
  std::string why = limit.value("limited_by", std::string());
  if (!limit.value("any", false)) why += " at e = 0";
  if (why == "search_end") why = "none up to 3 mm";
  return value_cell(numbers, key + ".gpe_limit", millimetre) + "<td>" + esc(why) + "</td>";
}

}  // namespace

std::string contact_table_html(const json& study) {
  const json numbers = study.value("numbers", json::object());
  const json* table = at_path(numbers, "contact_table");
  if (table == nullptr || !table->is_object() || !table->contains("rows")) return "";
  const json& rows = (*table)["rows"];
  const json speeds = table->value("speeds", json::array());
  std::string h =
      "<section id=\"contact_models\">\n<h2>Contact models</h2>\n<p>The answers of the study with each creep law "
      "(docs/model.md §13), on the fixed patch and on the Hertz patch that follows the normal load, with and "
      "without the spin creepage of the coned wheel (docs/model.md §14), read from <a href=\"study.json\">study.json"
      "</a> (numbers.contact_table; docs/contact.md): the linear critical speed of the centred wheelset, the GPE "
      "limit e_L = e_R at beta = 45 deg (bisection in e to the tolerance stage's resolution, the criteria of the "
      "stability map) and the frictional work per revolution of the left wheel in the Fig. 8 case (25 m/s, "
      "e = 0.2 mm, beta = 45 deg).</p>\n<table>\n<tr><th>creep law</th><th>patch</th><th>spin</th><th>v_cr</th>";
  for (const json& v : speeds)
    h += "<th>GPE limit at " + (v.is_number() ? number_text(v.get<double>(), 4) : std::string("?")) +
         " m/s</th><th>limited by</th>";
  h += "<th>frictional work per revolution</th></tr>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& row = rows[i];
    const std::string key = "contact_table.rows." + std::to_string(i);
    h += "<tr>" + text_cell(row, "label") + text_cell(row, "patch") + "<td>" +
         (row.value("spin", false) ? "yes" : "no") + "</td>" + value_cell(numbers, key + ".v_cr", metre_per_second);
    const json limits = row.value("gpe_limit", json::array());
    for (std::size_t k = 0; k < limits.size(); ++k)
      h += limit_cells(numbers, key + ".gpe_limit." + std::to_string(k), limits[k]);
    h += value_cell(numbers, key + ".work_per_rev_L", joule) + "</tr>\n";
  }
  return h + "</table>\n</section>\n";
}

}  // namespace wheelset::figures::report
