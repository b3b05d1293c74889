#include "wheelset/figures/report_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "report_text.hpp"
#include "wheelset/figures/plot_dir.hpp"
#include "wheelset/units/units.hpp"
#include "wheelset/model/parameters.hpp"
#include "wheelset/io/atomic_file.hpp"

namespace wheelset::figures {

namespace fs = std::filesystem;
using report::json;

namespace {

using report::esc;
using report::number_text;

// A figure of the study: its manifest entry and its path relative to the report.
struct Item {
  PlottedFigure f;
  std::string rel;  // directory of the figure relative to the report ("fig5_map/figures")
};

std::vector<Item> collect(const fs::path& root) {
  std::vector<Item> items;
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); ++it) {
    const auto& p = it->path();
    if (it->is_directory(ec) && p.filename() == "checkpoint") {
      it.disable_recursion_pending();
      continue;
    }
    if (p.filename() == "figures.json") dirs.push_back(p.parent_path());
  }
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs)
    for (const PlottedFigure& f : read_manifest(d.string()))
      items.push_back({f, fs::relative(d, root).generic_string()});
  return items;
}

bool exists(const fs::path& root, const std::string& rel) {
  std::error_code ec;
  return fs::is_regular_file(root / rel, ec);
}

std::string figure_html(const fs::path& root, const Item& it, const std::string& label) {
  const std::string base = it.rel + "/" + it.f.name;
  const std::string id = report::figure_anchor(it.rel, it.f.name);
  std::string h = "<figure id=\"" + esc(id) + "\">\n";
  if (exists(root, base + ".png")) {
    h += "  <a href=\"" + esc(base + ".svg") + "\"><img src=\"" + esc(base + ".png") + "\" alt=\"" + esc(it.f.title) +
         "\" loading=\"eager\"></a>\n";
  } else {
    h += "  <p class=\"missing\">This figure could not be rendered (see study.json, figure_errors).</p>\n";
  }
  h += "  <figcaption><b>" + esc(label) + "</b> " + esc(it.f.caption) + "<br><span class=\"files\">";
  std::vector<std::pair<std::string, std::string>> links;
  if (exists(root, base + ".svg")) links.push_back({"SVG", base + ".svg"});
  if (exists(root, base + ".gp")) links.push_back({"gnuplot script", base + ".gp"});
  for (const std::string& d : it.f.data)
    if (exists(root, it.rel + "/" + d)) links.push_back({"data " + d, it.rel + "/" + d});
  for (std::size_t i = 0; i < links.size(); ++i)
    h += std::string(i ? " &middot; " : "") + "<a href=\"" + esc(links[i].second) + "\">" + esc(links[i].first) + "</a>";
  h += "</span></figcaption>\n</figure>\n";
  return h;
}

// The page head, title and the introduction with the navigation.
std::string head_html(const json& j, const std::string& study) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>wheelset: the paper's study (" + esc(study) + ")</title>\n";
  h += "<style>\n"
       "body{font-family:DejaVu Sans,Arial,sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\n"
       "h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}\n"
       "table{border-collapse:collapse;margin:1em 0;font-size:.92em}td,th{border:1px solid #bbb;padding:.3em .5em;"
       "vertical-align:top;text-align:left}th{background:#f0f0f0}\n"
       "figure{margin:1.5em 0;padding:.5em;border:1px solid #ddd}figure img{max-width:100%;height:auto;display:block}\n"
       "figcaption{font-size:.92em;margin-top:.4em}.files{font-size:.85em;color:#555}\n"
       ".agrees{background:#e6f4e6}.differs{background:#fdecea}.notcomparable{background:#f4f4f4}\n"
       ".missing{color:#a00}code{background:#f4f4f4;padding:0 .2em}\n"
       "</style>\n</head>\n<body>\n";
  h += "<h1>Dynamics and wear of a railway wheelset with eccentric wheels: the paper's study</h1>\n";
  h += "<p>Computed by <code>wheelset paper</code> (wheelset " + esc(j.value("wheelset_version", "")) + ", " +
       esc(study) + " study";
  if (j.contains("timings_s") && j["timings_s"].contains("total"))
    h += ", " + number_text(j["timings_s"]["total"].get<double>(), 3) + " s on " + std::to_string(j.value("threads", 1)) +
         " threads";
  h += "). It reproduces Figs. 5-9 of the source paper with the model of <code>docs/model.md</code> "
       "and compares every number and claim of the paper with what this model computes. Every figure links to its "
       "SVG, its data (CSV, in the units of its axes) and its gnuplot script; <code>wheelset plot DIR</code> "
       "re-renders all of them from the saved data.</p>\n";
  h += "<nav><a href=\"#summary\">Answers</a> &middot; <a href=\"#parameters\">Parameters</a> &middot; <a href=\"#figures\">Figures</a> &middot; "
       "<a href=\"#comparison\">Paper vs model</a> &middot; <a href=\"#choices\">Choices</a> &middot; "
       "<a href=\"#supplementary\">Supplementary figures</a> &middot; <a href=\"#files\">Files</a></nav>\n";
  return h;
}

// "moment_of_inertia" -> "moment of inertia"
std::string dimension_name(std::string_view dimension) {
  std::string s(dimension);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

std::string parameters_html(const json& j) {
  std::string h = "<section id=\"parameters\">\n<h2>Parameters</h2>\n<p>docs/model.md §2 (the paper's Table 1 with its "
       "corrections), SI units. Every run of the study uses these; the eccentricities e_L, e_R and the phase beta "
       "are set per figure as stated in its title.</p>\n<table>\n<tr><th>name</th><th>value</th><th>quantity</th><th>meaning</th></tr>\n";
  const json input = j.value("input", json::object());
  const json par = input.value("parameters", json::object());
  for (const ParameterInfo& info : parameter_table()) {
    const std::string k(info.name);
    const std::string v = par.contains(k) && par[k].is_number()
                              ? number_text(par[k].get<double>(), 8) + " " + units::si_unit(info.dimension)
                              : "-";
    h += "<tr><td>" + esc(k) + "</td><td>" + esc(v) + "</td><td>" + esc(dimension_name(info.dimension)) + "</td><td>" +
         esc(std::string(info.meaning)) + "</td></tr>\n";
  }
  // the contact model (docs/model.md §14): words, not a quantity
  const json contact = input.value("contact", json::object());
  auto word = [&](const char* key) { return contact.contains(key) ? contact[key].dump() : std::string("\"?\""); };
  h += "<tr><td>contact</td><td>creep_law " + esc(word("creep_law")) + ", patch " + esc(word("patch")) + ", spin " +
       esc(word("spin")) + "</td><td>(no unit)</td><td>contact model of every run: the creep law, the contact patch and "
       "the spin creepage (docs/model.md §14; docs/contact.md)</td></tr>\n";
  h += "</table>\n</section>\n";
  return h;
}

// The paper's figures, in its order; shown collects those found.
std::string paper_figures_html(const fs::path& root, const std::vector<Item>& items, std::vector<const Item*>& shown) {
  struct Want {
    std::string label, rel, name;
  };
  const std::vector<Want> wanted = {
      {"Fig. 5.", "fig5_map/figures", "stability_map"},
      {"Fig. 6.", "figures", "fig6_bifurcation"},
      {"Fig. 7.", "figures", "fig7_psd"},
      {"Fig. 8a.", "fig8_work/figures", "work_bars"},
      {"Fig. 8b.", "fig8_work/figures", "work_polar"},
      {"Fig. 9a.", "fig9_wear/figures", "wear_load"},
      {"Fig. 9b.", "fig9_wear/figures", "egg"},
      {"Fig. 9c.", "fig9_wear/figures", "harmonics"},
  };
  std::string h = "<section id=\"figures\">\n<h2>Figures</h2>\n";
  for (const Want& w : wanted) {
    const auto it = std::find_if(items.begin(), items.end(),
                                 [&](const Item& i) { return i.rel == w.rel && i.f.name == w.name; });
    if (it != items.end()) {
      h += figure_html(root, *it, w.label);
      shown.push_back(&*it);
    } else {
      h += "<p class=\"missing\">" + esc(w.label) + " was not produced (see study.json, figure_errors).</p>\n";
    }
  }
  h += "</section>\n";
  return h;
}

std::string claims_html(const json& j) {
  std::string h = "<section id=\"comparison\">\n<h2>The paper states / this model computes</h2>\n"
       "<p>Every number and claim of the paper's results section, against this model's value. Where they differ, the "
       "last column says why, as far as it is known (docs/model.md §9 lists the paper's errata).</p>\n"
       "<p>The last column is this model with the soft primary suspension of docs/stability.md §8 (s_x = 0.3 MN/m, "
       "s_y = 0.1 MN/m per axle box instead of Table 1's): the likely reading of the paper's stiffnesses, under which "
       "the model shows the behaviour of the paper's Fig. 6. The verdict compares the paper with the Table 1 column.</p>\n"
       "<table>\n<tr><th>quantity</th><th>the paper states</th><th>this model computes (Table 1)</th><th>verdict</th>"
       "<th>why</th><th>this model, soft primary suspension</th></tr>\n";
  for (const json& c : j.value("claims", json::array())) {
    std::string verdict = c.value("verdict", "");
    std::string cls = verdict;
    cls.erase(std::remove(cls.begin(), cls.end(), ' '), cls.end());
    h += "<tr class=\"" + esc(cls) + "\" id=\"claim-" + esc(c.value("id", "")) + "\"><td>" + esc(c.value("quantity", "")) +
         "</td><td>" + esc(c.value("paper", "")) + "</td><td>" + esc(c.value("model", "")) + "</td><td>" + esc(verdict) +
         "</td><td>" + esc(c.value("why", "")) + "</td><td>" + esc(c.value("soft_suspension", "")) + "</td></tr>\n";
  }
  h += "</table>\n</section>\n";
  return h;
}

std::string choices_html(const json& j, const std::string& study) {
  std::string h = "<section id=\"choices\">\n<h2>Choices this study makes</h2>\n<ul>\n";
  const json ch = j.value("choices", json::object());
  h += "<li>The paper does not state the phase angle beta of Figs. 5-7: the study uses beta = " +
       number_text(ch.value("map_beta_deg", 45.0), 4) + " deg, the case of its Fig. 8.</li>\n";
  h += "<li>Fig. 6 \"with GPE\" uses e_L = e_R = " + number_text(ch.value("fig6_gpe_mm", 1.0), 3) + " mm; Fig. 7 uses e_L = e_R = " +
       number_text(ch.value("fig7_gpe_mm", 0.2), 3) + " mm (the paper does not state them).</li>\n";
  h += "<li>v_cr of e = 0 is the Hopf point of the centred wheelset; for e != 0 the speed at which a Floquet "
       "multiplier of the forced response leaves the unit circle; v_lim by continuation of the hunting cycle and by a "
       "ramp-down (docs/model.md §10.1, §10.2).</li>\n";
  h += "<li>The stability map classes and safety flags are those of docs/model.md §10.3 and §10.4; the GPE limit is the largest "
       "GPE with no instability, no flange contact and no flag.</li>\n";
  h += "<li>The " + esc(study) + " study: " +
       (study == "quick" ? std::string("coarse grids and short runs (<code>wheelset paper --quick</code>); run "
                                       "<code>wheelset paper</code> for the full grids.")
                         : std::string("full grids (<code>wheelset paper</code>).")) +
       "</li>\n</ul>\n</section>\n";
  return h;
}

// Every figure of the study that is not one of the paper's.
std::string supplementary_html(const fs::path& root, const std::vector<Item>& items,
                               const std::vector<const Item*>& shown) {
  std::string h = "<section id=\"supplementary\">\n<h2>Supplementary figures</h2>\n<p>Every other figure of the study's results: "
       "root locus and largest real part, the continued hunting cycle, the single bifurcation diagrams, time series "
       "and phase portraits of the runs at 25 m/s (their spectra are Fig. 7), and, beyond the paper, the GPE tolerance over "
       "every mounting phase and the violation probability of a shop tolerance (docs/model.md §16).</p>\n";
  int n = 0;
  for (const Item& it : items) {
    bool done = false;
    for (const Item* s : shown) done = done || (s->rel == it.rel && s->f.name == it.f.name);
    if (done) continue;
    std::string label = "S";  // appended, not "S" + ...: GCC 12 warns falsely (-Wrestrict) on that
    label += std::to_string(++n) + " (" + it.rel + ").";
    h += figure_html(root, it, label);
  }
  h += "</section>\n";
  return h;
}

std::string files_html(const fs::path& root) {
  std::string h = "<section id=\"files\">\n<h2>Files</h2>\n<ul>\n";
  h += "<li><a href=\"study.json\">study.json</a>: every number computed, the claims, the choices and timings</li>\n";
  const std::vector<std::pair<std::string, std::string>> dirs = {
      {"stability", "linear stability of e = 0: eigen.csv, branch.csv, summary.json"},
      {"fig5_map", "stability map: map.csv, gpe_limit.csv, summary.json"},
      {"fig6_bifurcation/e0", "bifurcation without GPE: bifurcation.csv, poincare.csv, branch.csv"},
      {"fig6_bifurcation/gpe", "bifurcation with GPE: bifurcation.csv, poincare.csv"},
      {"fig7_psd/e0", "run at 25 m/s without GPE: timeseries.csv, summary.json"},
      {"fig7_psd/gpe", "run at 25 m/s with GPE: timeseries.csv, summary.json"},
      {"fig8_work", "wear run (Fig. 8): frictional_work.csv, wear_history.csv, profiles.csv, summary.json"},
      {"fig9_wear", "wear run (Fig. 9): wear_history.csv, profiles.csv, profile_snapshots.csv, summary.json"},
      {"tolerance", "GPE tolerance over every phase: tolerance.csv, tolerance_phases.csv, summary.json"},
      {"tolerance/monte_carlo", "violation probability of the shop tolerance: mc_samples.csv, mc_probability.csv"}};
  for (const auto& [d, what] : dirs) {
    std::error_code ec;
    if (!fs::is_directory(root / d, ec)) continue;
    h += "<li><code>" + esc(d) + "/</code>: " + esc(what) + " (";
    bool first = true;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(root / d, ec))
      if (e.is_regular_file(ec)) files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
      h += std::string(first ? "" : ", ") + "<a href=\"" + esc(d + "/" + f) + "\">" + esc(f) + "</a>";
      first = false;
    }
    h += ")</li>\n";
  }
  h += "</ul>\n</section>\n";
  return h;
}

json read_study_json(const fs::path& root) {
  std::ifstream in(root / "study.json");
  if (!in) throw std::runtime_error((root / "study.json").string() + ": cannot open (run `wheelset paper` first)");
  json j;
  try {
    j = json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error((root / "study.json").string() + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error((root / "study.json").string() + ": not a JSON object");
  return j;
}

}  // namespace

void write_report_html(const std::string& dir) {
  const fs::path root(dir);
  const json j = read_study_json(root);
  const std::vector<Item> items = collect(root);
  const std::string study = j.value("study", "full");
  std::vector<const Item*> shown;
  const auto has_file = [&](const std::string& rel) { return exists(root, rel); };
  const auto has_figure = [&](const std::string& anchor) {
    return std::any_of(items.begin(), items.end(),
                       [&](const Item& i) { return report::figure_anchor(i.rel, i.f.name) == anchor; });
  };
  std::string h = head_html(j, study) + report::summary_html(j, has_file, has_figure) +
                  report::contact_table_html(j) + report::beyond_paper_html(j) + parameters_html(j);
  h += paper_figures_html(root, items, shown);
  h += claims_html(j) + choices_html(j, study);
  h += supplementary_html(root, items, shown);
  h += files_html(root) + "</body>\n</html>\n";
  io::write_file_atomically((root / "report.html").string(), h);
}

}  // namespace wheelset::figures
