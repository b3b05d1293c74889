// The section of report.html beyond the paper's wheelset: the study's answers on real
// profiles (study.json numbers.real_profiles, docs/model.md §27), on an irregular track
// (numbers.irregular_track, §28) and under a car (numbers.car, §29), each against the paper's
// model of the stages before, in a table whose value cells carry their numbers exactly, and
// a sentence on what changes, written from the same numbers.
#include <cmath>
#include <cstddef>
#include <string>

#include "report_text.hpp"

namespace wheelset::figures::report {

namespace {

constexpr ShownUnit hertz{"Hz", 1.0};

std::string text_of(const json& numbers, const std::string& key) {
  const json* v = at_path(numbers, key);
  return v != nullptr && v->is_string() ? v->get<std::string>() : std::string();
}

double number_of(const json& numbers, const std::string& key) {
  const json* v = at_path(numbers, key);
  return v != nullptr && v->is_number() ? v->get<double>() : std::nan("");
}

// What limits a tolerance: its criterion, "at e = 0" where none is admissible.
std::string why_cell(const json& numbers, const std::string& key) {
  const json* any = at_path(numbers, key + ".any");
  std::string why = text_of(numbers, key + ".limited_by");
  if (why == "search_end") why = "none up to the search's 3 mm";
  else if (any != nullptr && any->is_boolean() && !any->get<bool>()) why += " at e = 0";
  return "<td>" + esc(why) + "</td>";
}

// "x mm (criterion)" in a sentence, or "none (criterion at e = 0)".
std::string tolerance_text(const json& numbers, const std::string& key) {
  const double e = number_of(numbers, key + ".e_tol");
  const std::string why = text_of(numbers, key + ".limited_by");
  if (!std::isfinite(e)) return "none (" + why + " at e = 0)";
  return number_text(e * 1e3, 4) + " mm (" + (why == "search_end" ? std::string("none up to 3 mm") : why) + ")";
}

// The index of the entry of `list` (a dotted path to an array of objects with "speed") at
// `speed`, or -1.
int index_at_speed(const json& numbers, const std::string& list, double speed) {
  const json* a = at_path(numbers, list);
  if (a == nullptr || !a->is_array()) return -1;
  for (std::size_t i = 0; i < a->size(); ++i)
    if ((*a)[i].is_object() && (*a)[i].value("speed", std::nan("")) == speed) return static_cast<int>(i);
  return -1;
}

std::string profiles_html(const json& n) {
  if (at_path(n, "real_profiles") == nullptr) return "";
  std::string h =
      "<h3 id=\"real_profiles\">Real profiles: S1002 on UIC60 1:40</h3>\n<p>The centred wheelset and the GPE tolerance "
      "over every phase (docs/model.md §16.1, the tolerance stage's search) on the contact table of S1002 on UIC60 "
      "inclined 1:40, gauge 1435 mm, flange-back distance 1360 mm, table step 0.05 mm, each contact's Hertz patch "
      "(docs/model.md §26, §27), the paper's other parameters, against the paper's cone of conicity 0.05 (the "
      "stages before). The frictional work is the first wear step of the Fig. 8 case (25 m/s, e = 0.2 mm, beta = 45 "
      "deg) on each geometry.</p>\n<table>\n<tr><th>quantity</th><th>paper's cone</th><th>limited by</th>"
      "<th>S1002 / UIC60 1:40</th><th>limited by</th></tr>\n";
  h += "<tr id=\"profiles-v_cr\"><td>linear critical speed of e = 0</td>" + value_cell(n, "v_cr_e0", metre_per_second) +
       "<td></td>" + value_cell(n, "real_profiles.v_cr", metre_per_second) + "<td></td></tr>\n";
  h += "<tr id=\"profiles-frequency\"><td>hunting frequency at v_cr</td>" +
       value_cell(n, "hunting_frequency_hz_e0", hertz) + "<td></td>" +
       value_cell(n, "real_profiles.hunting_frequency_hz", hertz) + "<td></td></tr>\n";
  const json* list = at_path(n, "real_profiles.allowable");
  for (std::size_t i = 0; list != nullptr && list->is_array() && i < list->size(); ++i) {
    const std::string mine = "real_profiles.allowable." + std::to_string(i);
    const double v = number_of(n, mine + ".speed");
    const int k = index_at_speed(n, "tolerance.allowable", v);
    const int kc = index_at_speed(n, "real_profiles.cone_allowable", v);
    const std::string cone = k >= 0 ? "tolerance.allowable." + std::to_string(k)
                                    : "real_profiles.cone_allowable." + std::to_string(kc);
    // the cone's tolerance is the paper's model's answer (labelled so, as in the summary)
    h += "<tr id=\"profiles-tolerance-" + std::to_string(i) + "\"><td>the paper's model vs. real profiles: GPE "
         "tolerance over every phase at " +
         number_text(v, 4) + " m/s</td>" + value_cell(n, cone + ".e_tol", millimetre) + why_cell(n, cone) +
         value_cell(n, mine + ".e_tol", millimetre) + why_cell(n, mine) + "</tr>\n";
  }
  h += "<tr id=\"profiles-work\"><td>frictional work per revolution, left wheel, Fig. 8 case</td>" +
       value_cell(n, "fig8.work_per_rev_L", joule) + "<td></td>" + value_cell(n, "real_profiles.work_per_rev_L", joule) +
       "<td></td></tr>\n</table>\n";
  const double v0 = number_of(n, "v_cr_e0"), v1 = number_of(n, "real_profiles.v_cr");
  const double w0 = number_of(n, "fig8.work_per_rev_L"), w1 = number_of(n, "real_profiles.work_per_rev_L");
  const int k100 = index_at_speed(n, "real_profiles.allowable", 100.0);
  const int c100 = index_at_speed(n, "tolerance.allowable", 100.0);
  h += "<p id=\"real_profiles_sentence\">What changes on real profiles: the linear critical speed falls from " +
       number_text(v0, 4) + " m/s on the cone to " + number_text(v1, 4) +
       " m/s on S1002 / UIC60 1:40, whose equivalent conicity (0.23 at 2 mm, docs/model.md §27.7) is some four "
       "times the cone's 0.05";
  if (k100 >= 0 && c100 >= 0)
    h += "; at 100 m/s the GPE tolerance over every phase is " +
         tolerance_text(n, "real_profiles.allowable." + std::to_string(k100)) + " against the cone's " +
         tolerance_text(n, "tolerance.allowable." + std::to_string(c100));
  if (std::isfinite(w0) && std::isfinite(w1))
    h += "; the frictional work of the Fig. 8 case is " + number_text(w1, 4) + " J per revolution instead of " +
         number_text(w0, 4) + " J (" + number_text(100.0 * (w1 / w0 - 1.0), 3) + " %)";
  return h + ".</p>\n";
}

std::string irregular_html(const json& n) {
  const json* levels = at_path(n, "irregular_track.levels");
  if (levels == nullptr || !levels->is_array() || levels->size() != 2) return "";
  const std::string N = number_text(number_of(n, "irregular_track.realisations"), 3);
  std::string h =
      "<h3 id=\"irregular_track\">The track model on an irregular track</h3>\n<p>The GPE tolerance over every phase "
      "on the track model (docs/model.md §16.1, §21) on the perfect track (the track model's stage) and on ERRI B176 "
      "low and high level tracks (docs/model.md §28.1, wavelengths 1-120 m, seed 1), each point's stability judged "
      "on the ideal track and its safety on " + N + " realisation(s) (common to every point; runs of " +
      number_text(number_of(n, "irregular_track.settle"), 3) + " s to settle and a window of " +
      number_text(number_of(n, "irregular_track.window"), 3) + " s, 5 phases and one refinement) by the largest 2 m "
      "sliding mean of Y/Q and SumY, wheel lift and the unloading dQ/Q &lt;= 0.6 (docs/model.md §28.8): few "
      "realisations, so a tolerance here is one draw of the track's (the smallest of N draws lies below the "
      "5 % quantile with probability " + number_text(100.0 * number_of(n, "irregular_track.confidence_q5"), 3) +
      " %), not an acceptance statistic.</p>\n<table>\n<tr><th>speed</th><th>perfect track</th><th>limited by</th>"
      "<th>ERRI low</th><th>limited by</th><th>ERRI high</th><th>limited by</th></tr>\n";
  const json* speeds = at_path(n, "irregular_track.speeds");
  std::string first_speed;
  for (std::size_t i = 0; speeds != nullptr && speeds->is_array() && i < speeds->size(); ++i) {
    const double v = (*speeds)[i].get<double>();
    const int k = index_at_speed(n, "track_model.tolerance.allowable", v);
    const std::string perfect = "track_model.tolerance.allowable." + std::to_string(k);
    h += "<tr id=\"irregular-" + std::to_string(i) + "\"><td>" + number_text(v, 4) + " m/s</td>" +
         value_cell(n, perfect + ".e_tol", millimetre) + why_cell(n, perfect);
    for (int level = 0; level < 2; ++level) {
      const std::string key = "irregular_track.levels." + std::to_string(level) + ".allowable." + std::to_string(i);
      h += value_cell(n, key + ".e_tol", millimetre) + why_cell(n, key);
    }
    h += "</tr>\n";
    if (i == 0)
      first_speed = "at " + number_text(v, 4) + " m/s (the wheel-on-track bounce resonance) the tolerance is " +
                    tolerance_text(n, perfect) + " on the perfect track, " +
                    tolerance_text(n, "irregular_track.levels.0.allowable.0") + " on ERRI low and " +
                    tolerance_text(n, "irregular_track.levels.1.allowable.0") + " on ERRI high";
  }
  h += "</table>\n<figure id=\"irregular_track-figure\"><img src=\"irregular_track/figures/irregular_track_tolerance.png\" "
       "alt=\"GPE tolerance on perfect and irregular tracks\"><figcaption>The GPE tolerance over every phase on the "
       "track model over speed, on the perfect track and on ERRI B176 low and high level tracks "
       "(irregular_track/figures/irregular_track_tolerance.csv).</figcaption></figure>\n";
  return h + "<p id=\"irregular_track_sentence\">What changes on an irregular track: " + first_speed +
         ": the track's excitation adds to the GPE's in the wheel loads and guiding forces that the criteria "
         "judge (docs/model.md §28.8).</p>\n";
}

std::string car_html(const json& n) {
  const json* list = at_path(n, "car.allowable");
  if (list == nullptr || !list->is_array()) return "";
  std::string h =
      "<h3 id=\"car\">The wheelset under a car</h3>\n<p>The paper's wheelsets (docs/model.md §2), four of them in two "
      "bogies under a car body (Cooperrider's, the defaults of docs/model.md §29.4), on the rigid model and the cone, "
      "against the single wheelset of the tolerance stage: the GPE tolerance over every phase of every wheel "
      "(docs/model.md §29.10: the aligned phases of the single-wheel responses, from linearity below instability, "
      "and the same-phase and one-wheelset candidates of a grid of " +
      number_text(number_of(n, "car.beta_points"), 3) +
      " phases; runs of " + number_text(number_of(n, "car.settle"), 3) + " s to settle and a window of " +
      number_text(number_of(n, "car.window"), 3) +
      " s), every candidate assessed at the smallest limit found so far (again whenever it falls) and bisected "
      "only where it fails there: every candidate not bisected is admissible at the tolerance found, and on a bogie "
      "at 100 m/s the search gives the e_tol of bisecting every candidate bit for bit "
      "(tests/unit/test_paper_car_search.cpp).</p>\n<table>\n"
      "<tr><th>quantity</th><th>single wheelset</th><th>limited by</th><th>car</th><th>limited by</th></tr>\n";
  h += "<tr id=\"car-v_cr\"><td>linear critical speed of e = 0</td>" + value_cell(n, "v_cr_e0", metre_per_second) +
       "<td></td>" + value_cell(n, "car.v_cr", metre_per_second) + "<td>" + esc(text_of(n, "car.moves_most")) +
       " moves most</td></tr>\n";
  std::string at100;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string mine = "car.allowable." + std::to_string(i);
    const double v = number_of(n, mine + ".speed");
    const std::string single = "tolerance.allowable." + std::to_string(index_at_speed(n, "tolerance.allowable", v));
    h += "<tr id=\"car-tolerance-" + std::to_string(i) + "\"><td>the paper's model vs. the car: GPE tolerance over "
         "every phase at " + number_text(v, 4) + " m/s</td>" + value_cell(n, single + ".e_tol", millimetre) +
         why_cell(n, single) +
         value_cell(n, mine + ".e_tol", millimetre) + why_cell(n, mine) + "</tr>\n";
    if (i == 0)
      at100 = "; at " + number_text(v, 4) + " m/s the tolerance over every phase is " + tolerance_text(n, mine) +
              " under the car against " + tolerance_text(n, single) + " for the single wheelset";
  }
  h += "</table>\n";
  return h + "<p id=\"car_sentence\">What changes under a car: the linear critical speed falls from " +
         number_text(number_of(n, "v_cr_e0"), 4) + " m/s to " + number_text(number_of(n, "car.v_cr"), 4) +
         " m/s (in the car's hunting mode " + esc(text_of(n, "car.moves_most")) + " moves most)" + at100 +
         ".</p>\n";
}

}  // namespace

std::string beyond_paper_html(const json& study) {
  const json numbers = study.value("numbers", json::object());
  const std::string body = profiles_html(numbers) + irregular_html(numbers) + car_html(numbers);
  if (body.empty()) return "";
  return "<section id=\"beyond\">\n<h2>Beyond the paper's wheelset</h2>\n" + body + "</section>\n";
}

}  // namespace wheelset::figures::report
