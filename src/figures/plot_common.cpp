#include "plot_common.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/json_file.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/results/sweep_summary_json.hpp"

namespace wheelset::figures::plot {

using json = nlohmann::json;

std::string fmtg(double v, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

bool file_present(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

json read_optional_json_object(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return nullptr;
  json j = io::read_json_file(path.string());  // names the file if unreadable or not JSON
  if (!j.is_object()) throw std::runtime_error(path.string() + ": not a JSON object");
  return j;
}

double number_at(const json& j, const char* key, double fallback) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return fallback;
  return j[key].get<double>();
}

ScenarioInfo read_scenario_info(const fs::path& summary) {
  ScenarioInfo i;
  const json j = read_optional_json_object(summary);
  if (j.is_null()) return i;
  // a run's or wear run's speed is part of its input, a sweep's (one speed) at the top
  if (j.contains("input") && j["input"].contains("run") && j["input"]["run"].contains("speed"))
    i.speed = number_at(j["input"]["run"], "speed");
  else i.speed = number_at(j, "speed");
  if (j.contains("scenario") && j["scenario"].is_object() && j["scenario"].contains("name") &&
      j["scenario"]["name"].is_string())
    i.name = j["scenario"]["name"].get<std::string>();
  if (j.contains("input")) {
    try {
      Scenario s;
      i.p = results::scenario_from_json(j["input"], std::move(s)).parameters;
    } catch (const std::exception& e) {
      throw std::runtime_error(summary.string() + ": " + e.what());
    }
    i.e_L = i.p.e_L;
    i.e_R = i.p.e_R;
    i.beta = i.p.beta;
  }
  i.have = true;
  return i;
}

std::string title_of(const ScenarioInfo& i, const std::string& what) {
  if (!i.have) return what;
  std::string t = what + ": " + scenario_label(i.speed, i.e_L, i.e_R, i.beta);
  if (!i.name.empty() && i.name != "default") t += " (" + i.name + ")";
  return t;
}

std::vector<std::string> speed_marks(const fs::path& summary) {
  std::vector<std::string> v;
  const json j = read_optional_json_object(summary);
  if (j.is_null()) return v;
  for (const results::SpeedMark& m : results::read_speed_marks(j)) v.push_back(vertical_marker(m.speed, m.label));
  return v;
}

void Plotter::add(const Figure& f, const std::vector<FigureData>& data) {
  try {
    if (!made_) {
      io::prepare_output_directory(fig_.string());
      made_ = true;
    }
    std::vector<std::string> files;
    for (const FigureData& d : data) {
      write_figure_data(fig_.string(), d);
      files.push_back(d.file);
    }
    if (o_.on_figure) o_.on_figure((fig_ / f.name).string());
    out_.figures.push_back(render_and_record(f, files, fig_.string(), false, o_.render));
  } catch (const GnuplotMissing&) {
    throw;
  } catch (const FigureError& e) {
    out_.errors.push_back(e.what());
  } catch (const std::exception& e) {
    out_.errors.push_back((fig_ / f.name).string() + ": " + e.what());
  }
}

FigureSeries data_series(const std::string& file, const std::string& using_spec, const std::string& style,
                         const std::string& title) {
  return FigureSeries{file, using_spec, style, title};
}

FigureSeries xy_series(const std::string& file, const std::string& x, const std::string& y, const std::string& style,
                       const std::string& title) {
  return FigureSeries{file, col(x) + ":" + col(y), style, title};
}

FigurePanel panel(const std::string& title, const std::string& x_label, const std::string& y_label) {
  FigurePanel p;
  p.title = title;
  p.x.label = x_label;
  p.y.label = y_label;
  return p;
}

std::string col(const std::string& name) { return "\"" + name + "\""; }

std::string where(const std::string& value_col, const std::string& flag_col, double value) {
  return "(column(\"" + flag_col + "\") == " + fmtg(value, 17) + " ? column(\"" + value_col + "\") : NaN)";
}

std::size_t stride_for(std::size_t n) {
  constexpr std::size_t max_plot_rows = 20000;
  return n > max_plot_rows ? (n + max_plot_rows - 1) / max_plot_rows : 1;
}

FigureData branch_figure_data(const std::string& file, const std::string& comment, const std::vector<double>& speed,
                              const std::vector<double>& amplitude, const std::vector<double>& stable) {
  FigureData d{file, {comment}, {"speed_m_s", "stable_mm", "unstable_mm"}, {}};
  for (std::size_t i = 0; i < speed.size(); ++i) {
    const bool change = (i > 0 && stable[i - 1] != stable[i]) || (i + 1 < speed.size() && stable[i + 1] != stable[i]);
    d.rows.push_back({speed[i], stable[i] > 0.5 || change ? amplitude[i] * 1e3 : nan,
                      stable[i] < 0.5 || change ? amplitude[i] * 1e3 : nan});
  }
  return d;
}

std::vector<double> sorted_unique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

double half_cell(const std::vector<double>& u, double x) {
  const auto it = std::lower_bound(u.begin(), u.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - u.begin());
  if (u.size() < 2) return 0.5;
  const double lo = k > 0 ? x - u[k - 1] : u[1] - u[0];
  const double hi = k + 1 < u.size() ? u[k + 1] - x : u[k] - u[k - 1];
  return 0.5 * std::min(lo, hi);
}

}  // namespace wheelset::figures::plot
