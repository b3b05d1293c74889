// figures/figures.json, the manifest of a figures directory (what the HTML report reads),
// and the rendering of a figure into it; composite figures (the paper's comparisons,
// drawn from several results) are re-rendered from their saved script.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/figures/plot_dir.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/json_file.hpp"

namespace wheelset::figures {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string string_at(const json& e, const char* key, const fs::path& file) {
  if (!e.contains(key)) return {};
  if (!e[key].is_string()) throw std::runtime_error(file.string() + ": figure entry: \"" + key + "\" is not a string");
  return e[key].get<std::string>();
}

PlottedFigure manifest_entry(const json& e, const std::string& fig_dir, const fs::path& file) {
  if (!e.is_object()) throw std::runtime_error(file.string() + ": a figure entry is not an object");
  PlottedFigure f;
  f.kind = string_at(e, "kind", file);
  f.name = string_at(e, "name", file);
  f.title = string_at(e, "title", file);
  f.caption = string_at(e, "caption", file);
  if (e.contains("composite")) {
    if (!e["composite"].is_boolean()) throw std::runtime_error(file.string() + ": \"composite\" is not true or false");
    f.composite = e["composite"].get<bool>();
  }
  f.dir = fig_dir;
  if (e.contains("data")) {
    if (!e["data"].is_array()) throw std::runtime_error(file.string() + ": \"data\" is not a list of file names");
    for (const json& d : e["data"]) {
      if (!d.is_string()) throw std::runtime_error(file.string() + ": \"data\" is not a list of file names");
      f.data.push_back(d.get<std::string>());
    }
  }
  return f;
}

}  // namespace

std::vector<PlottedFigure> read_manifest(const std::string& fig_dir) {
  std::vector<PlottedFigure> v;
  const fs::path p = fs::path(fig_dir) / "figures.json";
  std::error_code ec;
  if (!fs::exists(p, ec)) return v;
  const json j = io::read_json_file(p.string());  // names the file if unreadable or not JSON
  if (!j.is_object() || !j.contains("figures") || !j["figures"].is_array())
    throw std::runtime_error(p.string() + ": no list \"figures\" (not a figures manifest)");
  for (const json& e : j["figures"]) {
    PlottedFigure f = manifest_entry(e, fig_dir, p);
    if (!f.name.empty()) v.push_back(f);
  }
  return v;
}

void write_manifest(const std::string& fig_dir, const std::vector<PlottedFigure>& figures) {
  nlohmann::ordered_json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["about"] = "figures of the results in the parent directory; re-render with `wheelset plot DIR` or `gnuplot NAME.gp`";
  j["figures"] = nlohmann::ordered_json::array();
  for (const PlottedFigure& f : figures)
    j["figures"].push_back({{"kind", f.kind},
                            {"name", f.name},
                            {"title", f.title},
                            {"caption", f.caption},
                            {"png", f.name + ".png"},
                            {"svg", f.name + ".svg"},
                            {"script", f.name + ".gp"},
                            {"data", f.data},
                            {"composite", f.composite}});
  io::write_file_atomically((fs::path(fig_dir) / "figures.json").string(), j.dump(2) + "\n");
}

PlottedFigure render_and_record(const Figure& f, const std::vector<std::string>& data, const std::string& fig_dir,
                                bool composite, const RenderOptions& o) {
  PlottedFigure pf{f.kind, f.name, f.title, f.caption, fig_dir, data, composite};
  if (f.panels.empty())
    run_gnuplot_script(fig_dir, f.name, o);  // a saved (composite) figure: its script as it is
  else
    render_figure(f, fig_dir, o);
  auto all = read_manifest(fig_dir);
  bool replaced = false;
  for (auto& e : all)
    if (e.name == pf.name) e = pf, replaced = true;
  if (!replaced) all.push_back(pf);
  write_manifest(fig_dir, all);
  return pf;
}

}  // namespace wheelset::figures
