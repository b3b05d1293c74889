// The summary of answers that opens report.html: the critical speeds, the admissible GPE at
// named speeds and the growth of the out-of-roundness, each read from study.json's
// "numbers" and linked to its figure and data (docs/figures.md).
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "report_text.hpp"

namespace wheelset::figures::report {

const json* at_path(const json& numbers, const std::string& key) {
  const json* j = &numbers;
  std::size_t from = 0;
  while (j != nullptr && from <= key.size()) {
    const std::size_t dot = std::min(key.find('.', from), key.size());
    const std::string part = key.substr(from, dot - from);
    if (j->is_object() && j->contains(part)) j = &(*j)[part];
    else if (j->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos &&
             std::stoul(part) < j->size())
      j = &(*j)[std::stoul(part)];
    else
      j = nullptr;
    from = dot + 1;
  }
  return j;
}

std::string value_cell(const json& numbers, const std::string& key, const ShownUnit& unit) {
  const json* v = at_path(numbers, key);
  std::string h = "<td class=\"answer\" data-key=\"" + esc(key) + "\"";
  if (v == nullptr || !v->is_number() || !std::isfinite(v->get<double>())) return h + ">none found</td>";
  const double x = v->get<double>();
  return h + " data-value=\"" + number_text(x, 17) + "\">" + number_text(x * unit.scale, 4) + " " + unit.name +
         "</td>";
}

namespace {

constexpr ShownUnit hertz{"Hz", 1.0};
constexpr ShownUnit kilometre{"km", 1.0};                      // from km
constexpr ShownUnit micrometre_per_1000_km{"µm/1000 km", 1e9};  // from m/km
constexpr ShownUnit percent{"%", 1e2};                         // from a probability

// One answer: a row of the summary table.
struct Answer {
  std::string question;
  std::string key;  // dotted path below study.json's "numbers" (array elements by index)
  ShownUnit unit;
  std::string note;
  std::string figure_anchor, figure_label;
  std::vector<std::string> data;  // files relative to the report
};

std::string answer_row(const json& numbers, const Answer& a, const std::function<bool(const std::string&)>& has_file,
                       const std::function<bool(const std::string&)>& has_figure) {
  std::string h = "<tr><td>" + esc(a.question) + "</td>" + value_cell(numbers, a.key, a.unit) + "<td>" + esc(a.note) + "</td><td>";
  if (!a.figure_anchor.empty() && (a.figure_anchor.front() == '#' || has_figure(a.figure_anchor)))
    h += "<a href=\"#" + esc(a.figure_anchor.front() == '#' ? a.figure_anchor.substr(1) : a.figure_anchor) + "\">" +
         esc(a.figure_label) + "</a>";
  bool first = true;
  for (const std::string& d : a.data) {
    if (!has_file(d)) continue;
    h += std::string(first ? "<br>data: " : ", ") + "<a href=\"" + esc(d) + "\">" + esc(d) + "</a>";
    first = false;
  }
  return h + "</td></tr>\n";
}

std::string text_at(const json& numbers, const std::string& key) {
  const json* v = at_path(numbers, key);
  return v != nullptr && v->is_string() ? v->get<std::string>() : std::string("unknown");
}

std::vector<Answer> speed_answers(const json& n) {
  const std::vector<std::string> lin_data = {"stability/eigen.csv", "stability/summary.json"};
  const std::vector<std::string> bif_data = {"stability/branch.csv", "fig6_bifurcation/e0/bifurcation.csv"};
  return {
      {"linear critical speed v_cr (e = 0, Hopf point)", "v_cr_e0", metre_per_second,
       "the speed at which the centred wheelset's equilibrium loses stability (docs/model.md §10.1)",
       "stability-figures-root_locus", "root locus", lin_data},
      {"hunting frequency at v_cr", "hunting_frequency_hz_e0", hertz, "imaginary part of the critical eigenvalue / 2 pi",
       "stability-figures-root_locus", "root locus", lin_data},
      {"nonlinear critical speed v_lim (e = 0, continuation)", "v_lim_e0_continuation", metre_per_second,
       "lowest speed of the hunting cycle; the Hopf bifurcation is " + text_at(n, "hopf_criticality_e0") +
           " (docs/model.md §10.2)",
       "figures-fig6_bifurcation", "Fig. 6", bif_data},
      {"nonlinear critical speed v_lim (e = 0, ramp-down)", "v_lim_e0_ramp", metre_per_second,
       "lowest speed down to which a hunting motion persists when the speed is lowered (docs/stability.md §3)",
       "figures-fig6_bifurcation", "Fig. 6", bif_data},
      {"linear critical speed v_cr, soft primary suspension", "soft_suspension.v_cr", metre_per_second,
       "s_x = 0.3 MN/m, s_y = 0.1 MN/m (docs/stability.md §8): the likely reading of the paper's stiffnesses",
       "#comparison", "paper vs model", {}},
      {"nonlinear critical speed v_lim, soft primary suspension", "soft_suspension.v_lim_continuation", metre_per_second,
       "the Hopf bifurcation is " + text_at(n, "soft_suspension.hopf_criticality") + " (continuation)", "#comparison",
       "paper vs model", {}},
  };
}

// v_cr of the centred wheelset with each creep law of docs/model.md §13 (the paper's first).
std::vector<Answer> contact_law_answers(const json& n) {
  std::vector<Answer> out;
  const json* laws = at_path(n, "contact_laws");
  if (laws == nullptr || !laws->is_array()) return out;
  for (std::size_t i = 1; i < laws->size(); ++i) {  // row 0 is the paper's law: v_cr above
    const std::string key = "contact_laws." + std::to_string(i);
    out.push_back({"linear critical speed v_cr with the creep law " + text_at(n, key + ".label"), key + ".v_cr",
                   metre_per_second,
                   "e = 0, the same Hopf search as for the paper's law; the law on the paper's patch (docs/model.md §13, "
                   "§14; docs/contact.md)",
                   "figures-creep_laws", "creep laws compared", {"figures/creep_laws.csv"}});
  }
  return out;
}

std::string limit_reason(const std::string& limited_by) {
  if (limited_by == "grid_end") return "every GPE of the map's grid is admissible (the limit is at least this)";
  return "the next GPE of the grid is limited by " + limited_by;
}

std::vector<Answer> gpe_answers(const json& n) {
  std::vector<Answer> out;
  const json* limits = at_path(n, "map.gpe_limit_at_speeds");
  const json* beta = at_path(n, "map.beta");
  const std::string beta_text =
      beta != nullptr && beta->is_number() ? number_text(beta->get<double>() * 180.0 / std::numbers::pi, 3) + " deg" : "unknown";
  if (limits == nullptr || !limits->is_array()) return out;
  for (std::size_t i = 0; i < limits->size(); ++i) {
    const json& l = (*limits)[i];
    const std::string speed = l.contains("speed") && l["speed"].is_number() ? number_text(l["speed"].get<double>(), 4) : "?";
    out.push_back({"the paper's model (rigid contact and track): admissible GPE at " + speed + " m/s (beta = " +
                       beta_text + ")",
                   "map.gpe_limit_at_speeds." + std::to_string(i) + ".gpe_limit", millimetre,
                   "largest e_L = e_R with no instability, flange contact or safety flag up to it; " +
                       limit_reason(text_at(n, "map.gpe_limit_at_speeds." + std::to_string(i) + ".limited_by")) +
                       " (docs/model.md §10.4)",
                   "fig5_map-figures-stability_map", "Fig. 5", {"fig5_map/gpe_limit.csv", "fig5_map/map.csv"}});
  }
  return out;
}

// The tolerance over every phase and the violation probability of the shop tolerance at
// the named speeds (docs/model.md §16).
std::vector<Answer> tolerance_answers(const json& n) {
  std::vector<Answer> out;
  const json* allowable = at_path(n, "tolerance.allowable");
  const json* probability = at_path(n, "tolerance.violation_probability");
  const json* shop = at_path(n, "tolerance.shop_tolerance");
  if (allowable == nullptr || !allowable->is_array()) return out;
  auto speed_of = [](const json& row) {
    return row.is_object() && row.contains("speed") && row["speed"].is_number() ? number_text(row["speed"].get<double>(), 4)
                                                                               : std::string("?");
  };
  const std::vector<std::string> data = {"tolerance/tolerance.csv", "tolerance/tolerance_phases.csv"};
  for (std::size_t i = 0; i < allowable->size(); ++i) {
    const std::string key = "tolerance.allowable." + std::to_string(i);
    out.push_back({"the paper's model (rigid contact and track): allowable GPE at " + speed_of((*allowable)[i]) +
                       " m/s, any mounting phase",
                   key + ".e_tol",
                   millimetre,
                   "largest e_tol such that every e_L, e_R <= e_tol at every phase beta is admissible; binding: " +
                       text_at(n, key + ".limited_by") + " (" + text_at(n, key + ".worst_case") +
                       "); at beta = 45 deg alone the limit is the one of Fig. 5 (docs/model.md §16.1)",
                   "tolerance-figures-gpe_tolerance", "GPE tolerance", data});
  }
  const std::string shop_text =
      shop != nullptr && shop->is_number() ? number_text(shop->get<double>() * 1e3, 3) + " mm" : std::string("unknown");
  if (probability == nullptr || !probability->is_array()) return out;
  for (std::size_t i = 0; i < probability->size(); ++i) {
    const std::string key = "tolerance.violation_probability." + std::to_string(i);
    const json* hi = at_path(n, key + ".wilson_hi");
    out.push_back({"probability of a violated criterion at " + speed_of((*probability)[i]) + " m/s, shop tolerance " +
                       shop_text,
                   key + ".probability", percent,
                   "e_L, e_R uniform up to the tolerance, beta uniform; 95 % Wilson upper bound " +
                       (hi != nullptr && hi->is_number() ? number_text(hi->get<double>() * 1e2, 3) + " %" : "unknown") +
                       " (docs/model.md §16.2)",
                   "tolerance-monte_carlo-figures-violation_probability", "violation probability",
                   {"tolerance/monte_carlo/mc_probability.csv", "tolerance/monte_carlo/mc_samples.csv"}});
  }
  return out;
}

std::string number_at(const json& numbers, const std::string& key, double scale, int digits) {
  const json* v = at_path(numbers, key);
  return v != nullptr && v->is_number() ? number_text(v->get<double>() * scale, digits) : std::string("unknown");
}

// The study's first answers: the tolerance over every phase on the track model (docs/model.md
// §16.1, §21), at the speed where the rotation meets the bounce mode and at the speeds of the
// rigid tolerance, with the criterion that binds and the rotation frequency against the mode.
std::vector<Answer> track_tolerance_answers(const json& n) {
  std::vector<Answer> out;
  const json* allowable = at_path(n, "track_model.tolerance.allowable");
  if (allowable == nullptr || !allowable->is_array()) return out;
  const std::string bounce = number_at(n, "track_model.tolerance.bounce_frequency_hz", 1.0, 3);
  const std::vector<std::string> data = {"track_model/tolerance/tolerance.csv", "track_model/tolerance/tolerance_phases.csv",
                                         "track_model/vertical_response.csv"};
  for (std::size_t i = 0; i < allowable->size(); ++i) {
    const std::string key = "track_model.tolerance.allowable." + std::to_string(i);
    const json* res = at_path(n, key + ".resonance");
    const bool resonance = res != nullptr && res->is_boolean() && res->get<bool>();
    out.push_back({"allowable GPE at " + number_at(n, key + ".speed", 1.0, 4) + " m/s on the track model, any mounting phase" +
                       (resonance ? " (the wheel-on-track resonance)" : ""),
                   key + ".e_tol", millimetre,
                   "= " + number_at(n, key + ".unbalance_tol_g_m", 1.0, 4) +
                       " g m of static unbalance per wheel (U = m_w e, docs/model.md §5.1); binding: " +
                       text_at(n, key + ".limited_by") + " (" + text_at(n, key + ".worst_case") +
                       "); wheel rotation " + number_at(n, key + ".rotation_frequency_hz", 1.0, 3) +
                       " Hz against the bounce mode's " + bounce + " Hz (ratio " +
                       number_at(n, key + ".rotation_over_bounce", 1.0, 3) +
                       "): Hertz contacts on a lumped track, every e_L, e_R up to it at every phase admissible "
                       "(docs/model.md §16.1, §21)",
                   "figures-track_gpe_limit", "track model", data});
  }
  return out;
}

// The note of a stage's tolerance over every phase: its unbalance, what binds it, and where
// none is admissible or the search ended (docs/model.md §16.1).
std::string stage_tolerance_note(const json& n, const std::string& key, const std::string& what) {
  const json* any = at_path(n, key + ".any");
  const std::string why = text_at(n, key + ".limited_by");
  if (any != nullptr && any->is_boolean() && !any->get<bool>())
    return "no GPE is admissible: " + why + " at e = 0; " + what;
  if (why == "search_end") return "at least this: every GPE up to the search's end is admissible (" + why + "); " + what;
  return "= " + number_at(n, key + ".unbalance_tol_g_m", 1.0, 4) + " g m of static unbalance per wheel; binding: " +
         why + "; " + what;
}

// The stages beyond the paper's wheelset, as the study ran them (report_beyond.cpp has their
// sections): the tolerance over every phase on an irregular track (docs/model.md §28), on
// real profiles (§27) and under a car (§29), each at the stage's speeds.
std::vector<Answer> stage_answers(const json& n) {
  std::vector<Answer> out;
  auto add = [&](const std::string& list, const std::string& where, const std::string& what, const std::string& anchor,
                 const std::string& label, const std::vector<std::string>& data) {
    const json* a = at_path(n, list);
    if (a == nullptr || !a->is_array()) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string key = list + "." + std::to_string(i);
      out.push_back({"allowable GPE at " + number_at(n, key + ".speed", 1.0, 4) + " m/s " + where + ", any mounting phase",
                     key + ".e_tol", millimetre, stage_tolerance_note(n, key, what), anchor, label, data});
    }
  };
  const json* levels = at_path(n, "irregular_track.levels");
  for (std::size_t lv = 0; levels != nullptr && levels->is_array() && lv < levels->size(); ++lv) {
    const std::string key = "irregular_track.levels." + std::to_string(lv);
    add(key + ".allowable", "on the track model over an irregular track (" + text_at(n, key + ".irregularity") + ")",
        "ERRI B176, stability on the ideal track, safety on the study's realisations (docs/model.md §28, §16.1)", "#irregular_track", "irregular track",
        {"irregular_track/figures/irregular_track_tolerance.csv"});
  }
  add("real_profiles.allowable", "on real profiles (S1002 on UIC60 1:40)",
      "the profiles' contact table, each contact's Hertz patch, the paper's other parameters (docs/model.md §27, §16.1)", "#real_profiles", "real profiles", {});
  add("car.allowable", "under a car (every wheelset at the GPE)",
      "Cooperrider's car body and bogie frames on four of the paper's wheelsets, the rigid model and the cone, every "
      "wheel's phase (docs/model.md §29.10, §16.1)", "#car", "the car", {});
  return out;
}

std::vector<Answer> wear_answers(const json& n) {
  const json* o = at_path(n, "fig9.oor_growth_L");
  if (o == nullptr || !o->is_object()) return {};
  const json* threshold = at_path(*o, "threshold");
  const json* reached = at_path(*o, "threshold_reached_in_run");
  const std::string thr = threshold != nullptr && threshold->is_number()
                              ? number_text(threshold->get<double>() * 1e3, 3) + " mm"
                              : std::string("unknown");
  const std::vector<std::string> data = {"fig9_wear/wear_history.csv", "fig9_wear/summary.json"};
  return {
      {"growth of the out-of-roundness (left wheel, Fig. 9 case)", "fig9.oor_growth_L.mean_rate_per_km",
       micrometre_per_1000_km, "peak-to-peak out-of-roundness gained per distance run, mean over the wear run",
       "fig9_wear-figures-harmonics", "out-of-roundness harmonics", data},
      {"distance to an out-of-roundness of " + thr, "fig9.oor_growth_L.distance_to_threshold_km", kilometre,
       "a stated threshold below the reprofiling limit of the wear runs (limit_oor, docs/model.md §15), which the "
       "study's 100000 km run does not reach: this is the distance at which the peak-to-peak out-of-roundness "
       "of the left wheel reaches the stated threshold of " + thr + ", " +
           (reached != nullptr && reached->is_boolean() && reached->get<bool>()
                ? std::string("interpolated within the wear run")
                : std::string("extrapolated beyond the wear run with the rate of its last wear interval")),
       "fig9_wear-figures-harmonics", "out-of-roundness harmonics", data},
  };
}

}  // namespace

std::string summary_html(const json& study, const std::function<bool(const std::string&)>& has_file,
                         const std::function<bool(const std::string&)>& has_figure) {
  const json numbers = study.value("numbers", json::object());
  std::string h = "<section id=\"summary\">\n<h2>Answers</h2>\n<p>What the study computed, read from "
                  "<a href=\"study.json\">study.json</a> (\"numbers\"); each answer links to its figure and data.</p>\n"
                  "<table>\n<tr><th>question</th><th>answer</th><th>what it is</th><th>figure and data</th></tr>\n";
  // the realistic model's answer first, then the paper's model
  for (const std::vector<Answer>& group :
       {track_tolerance_answers(numbers), stage_answers(numbers), tolerance_answers(numbers), speed_answers(numbers),
        contact_law_answers(numbers), gpe_answers(numbers), wear_answers(numbers)})
    for (const Answer& a : group) h += answer_row(numbers, a, has_file, has_figure);
  h += "</table>\n</section>\n";
  return h;
}

}  // namespace wheelset::figures::report
