// `wheelset paper`: the stages of the study in order (paper/, one file per
// figure), each timed and each a point where a stop request ends the study; then the
// figures, study.json and report.html.
#include "paper/paper_study.hpp"

#include <algorithm>
#include <functional>
#include <thread>

#include "paper/stages.hpp"
#include "wheelset/figures/plot_dir.hpp"
#include "wheelset/figures/report_html.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/json_file.hpp"
#include "wheelset/results/parameters_json.hpp"

namespace wheelset {

namespace {

using paper::json;
namespace fs = std::filesystem;

// The stages before `stage` are written; this one's partial results are not.
PaperStudyResult interrupted_in(paper::Context& c, int stage, const std::string& name) {
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["study"] = c.quick ? "quick" : "full";
  j["status"] = "interrupted";
  j["interrupted"] = {{"stages_done", stage - 1}, {"stages", paper::stage_count}, {"stage", name}};
  j["numbers"] = c.numbers;
  c.timings["total"] = c.elapsed();
  j["timings_s"] = c.timings;
  io::write_json_file((c.out / "study.json").string(), j);
  PaperStudyResult r;
  r.study_json = (c.out / "study.json").string();
  r.interrupted = true;
  r.stages_done = stage - 1;
  r.stopped_in = name;
  r.wall_time_s = c.elapsed();
  return r;
}

json claims_json(const std::vector<paper::Claim>& claims, const paper::LinearStage& linear) {
  json jc = json::array();
  for (const paper::Claim& c : claims)
    jc.push_back({{"id", c.id}, {"quantity", c.quantity}, {"paper", c.paper}, {"model", c.model},
                  {"verdict", c.verdict}, {"why", c.why},
                  {"soft_suspension", paper::soft_suspension_value(c.id, linear)}});
  return jc;
}

json study_json(const paper::Context& c, const std::vector<paper::Claim>& claims, const paper::StudyStages& s,
               const paper::FigureTally& f) {
  json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["study"] = c.quick ? "quick" : "full";
  j["status"] = "complete";
  j["threads"] = c.threads;
  j["input"] = results::parameters_json(c.p0);
  j["choices"] = {{"map_beta_deg", paper::map_beta / paper::deg},
                  {"fig6_gpe_mm", paper::fig6_gpe * 1e3},
                  {"fig7_gpe_mm", paper::fig7_gpe * 1e3},
                  {"note", "the paper does not state beta for Figs. 5-7 nor the GPE of Figs. 6-7; docs/figures.md"}};
  j["numbers"] = c.numbers;
  j["claims"] = claims_json(claims, s.linear);
  j["figure_errors"] = f.errors;
  j["figure_notes"] = f.notes;
  return j;
}

struct Stage {
  const char* name;    // in study.json when stopped in it
  const char* timing;  // key of its wall time in study.json
  std::function<bool()> run;
};

}  // namespace

PaperStudyResult run_paper_study(const PaperStudyOptions& o) {
  paper::Context c(o);
  io::prepare_output_directory(c.out.string());
  figures::find_gnuplot();  // fail before hours of work, not after
  c.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  paper::StudyStages s;
  const Stage stages[] = {
      {"linear stability", "linear_stability", [&] { return paper::run_linear_stability(c, s.linear); }},
      {"Fig. 5 stability map", "fig5_map", [&] { return paper::run_fig5_map(c, s.linear, s.map); }},
      {"Fig. 6 bifurcation diagrams", "fig6_bifurcation",
       [&] { return paper::run_fig6_bifurcation(c, s.linear, s.bifurcation); }},
      {"Fig. 7 runs", "fig7_psd", [&] { return paper::run_fig7_psd(c, s.psd); }},
      {"Fig. 8 frictional work", "fig8_work", [&] { return paper::run_fig8_work(c, s.work); }},
      {"Fig. 9 wear", "fig9_wear", [&] { return paper::run_fig9_wear(c, s.wear); }},
      {"GPE tolerance over every phase", "tolerance", [&] { return paper::run_tolerance(c, s.tolerance); }},
      {"contact models", "contact_table", [&] { return paper::run_contact_table(c, s.contact); }},
      {"GPE limit on the track model", "track_model",
       [&] { return paper::run_track_model(c, s.linear, s.map, s.track); }},
  };
  int number = 0;
  for (const Stage& stage : stages) {
    ++number;
    if (c.stop_requested()) return interrupted_in(c, number, stage.name);
    const double ts = c.elapsed();
    if (!stage.run()) return interrupted_in(c, number, stage.name);
    c.timings[stage.timing] = c.elapsed() - ts;
  }
  const std::vector<paper::Claim> claims = paper::paper_claims(s);

  if (c.stop_requested()) return interrupted_in(c, paper::stage_count, "figures and report");
  c.progress(paper::stage_count, "figures and report", 0.0);
  const double ts = c.elapsed();
  const paper::FigureTally figures = paper::render_figures(c, s);
  json j = study_json(c, claims, s, figures);
  c.timings["figures"] = c.elapsed() - ts;
  c.timings["total"] = c.elapsed();
  j["timings_s"] = c.timings;
  const fs::path study = c.out / "study.json";
  io::write_json_file(study.string(), j);
  figures::write_report_html(c.out.string());
  c.progress(paper::stage_count, "figures and report", 1.0);
  PaperStudyResult r;
  r.study_json = study.string();
  r.report = (c.out / "report.html").string();
  r.figures = figures.figures;
  r.figure_errors = static_cast<int>(figures.errors.size());
  r.wall_time_s = c.elapsed();
  return r;
}

}  // namespace wheelset
