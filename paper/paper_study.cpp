// `wheelset paper`: the stages of the study in order (paper/, one file per
// figure), each timed and each a point where a stop request ends the study; then the
// figures, study.json and report.html.
#include "paper/paper_study.hpp"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <functional>
#include <future>
#include <thread>
#include <vector>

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

// CPU time [s] of this process's threads (user + system) and of its waited-for children
// (gnuplot): the stages' cost when the host's other load makes wall times meaningless.
double cpu_seconds() {
  const auto seconds = [](const rusage& u) {
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  return seconds(self) + seconds(children);
}

// CPU time [s] of the calling thread alone.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// A stage of one thread that runs beside the main sequence on a context of its own; what
// it wrote (numbers, wall and CPU time) is joined into the study's context afterwards.
struct SideStage {
  const char* name;
  const char* timing;
  std::function<bool(paper::Context&)> run;
  json numbers = json::object();
  double wall_s = 0.0, cpu_s = 0.0;
  bool done = false;
};

// Runs side[first, last) in order on this thread, each on a fresh context like c's; stops
// at the first that is interrupted. Returns the CPU time [s] they took.
double run_side_stages(std::vector<SideStage>& side, std::size_t first, std::size_t last, const paper::Context& c,
                       const PaperStudyOptions& options) {
  const double cpu_start = thread_cpu_seconds();
  for (std::size_t k = first; k < last; ++k) {
    paper::Context x(options);
    x.threads = c.threads;
    x.p0 = c.p0;
    x.t0 = c.t0;
    if (x.stop_requested()) break;
    const double ts = x.elapsed(), cs = thread_cpu_seconds();
    side[k].done = side[k].run(x);
    side[k].wall_s = x.elapsed() - ts;
    side[k].cpu_s = thread_cpu_seconds() - cs;
    side[k].numbers = std::move(x.numbers);
    if (!side[k].done) break;
  }
  return thread_cpu_seconds() - cpu_start;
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
  json cpu = json::object();  // each stage's CPU time [s], beside its wall time
  const double cpu0 = cpu_seconds();

  // Stages 3-6 run one thread each and depend only on stage 1 (Fig. 6) or on nothing (Figs.
  // 7-9), so they run beside the stages 1 and 2 instead of after them, on a context of their
  // own: stage 1 runs one thread (the second core idles), stage 2 a pool that shares the
  // cores with them. Their numbers and timings are joined in the stages' order, so
  // study.json is as from the stages in sequence; each stage's results do not depend on
  // what runs beside it.
  PaperStudyOptions side_options = o;
  side_options.progress = nullptr;  // the stage lines come from this thread, in order
  std::vector<SideStage> side = {
      {"Fig. 6 bifurcation diagrams", "fig6_bifurcation", [&](paper::Context& x) {
         return paper::run_fig6_bifurcation(x, s.linear, s.bifurcation); }},
      {"Fig. 7 runs", "fig7_psd", [&](paper::Context& x) { return paper::run_fig7_psd(x, s.psd); }},
      {"Fig. 8 frictional work", "fig8_work", [&](paper::Context& x) { return paper::run_fig8_work(x, s.work); }},
      {"Fig. 9 wear", "fig9_wear", [&](paper::Context& x) { return paper::run_fig9_wear(x, s.wear); }},
  };
  // on one thread (-j 1) they run where their results are joined, after stage 1 and 2
  const std::launch beside = c.threads > 1 ? std::launch::async : std::launch::deferred;
  // Figs. 7-9 from the start, beside stage 1
  std::future<double> figs7_9 = std::async(beside, [&] { return run_side_stages(side, 1, 4, c, side_options); });
  const double ts1 = c.elapsed();
  const bool linear_done = paper::run_linear_stability(c, s.linear);
  c.timings["linear_stability"] = c.elapsed() - ts1;
  const double side_cpu_1 = figs7_9.get();
  cpu["linear_stability"] = cpu_seconds() - cpu0 - side_cpu_1;
  if (!linear_done) return interrupted_in(c, 1, "linear stability");
  if (c.stop_requested()) return interrupted_in(c, 2, "Fig. 5 stability map");
  // Fig. 6 beside stage 2
  const double cs2 = cpu_seconds();
  std::future<double> fig6 = std::async(beside, [&] { return run_side_stages(side, 0, 1, c, side_options); });
  const double ts2 = c.elapsed();
  const bool map_done = paper::run_fig5_map(c, s.linear, s.map);
  c.timings["fig5_map"] = c.elapsed() - ts2;
  const double side_cpu_2 = fig6.get();
  cpu["fig5_map"] = cpu_seconds() - cs2 - side_cpu_2;
  if (!map_done) return interrupted_in(c, 2, "Fig. 5 stability map");
  for (std::size_t k = 0; k < side.size(); ++k) {
    const int number = 3 + static_cast<int>(k);
    if (!side[k].done) return interrupted_in(c, number, side[k].name);
    c.progress(number, side[k].name, 1.0);
    for (auto& [key, value] : side[k].numbers.items()) c.numbers[key] = value;
    c.timings[side[k].timing] = side[k].wall_s;
    cpu[side[k].timing] = side[k].cpu_s;
  }

  const Stage stages[] = {
      {"GPE tolerance over every phase", "tolerance", [&] { return paper::run_tolerance(c, s.tolerance); }},
      {"contact models", "contact_table", [&] { return paper::run_contact_table(c, s.contact); }},
      {"GPE limit on the track model", "track_model",
       [&] { return paper::run_track_model(c, s.linear, s.map, s.track); }},
      {"real profiles", "real_profiles", [&] { return paper::run_real_profiles(c, s.profiles); }},
      {"irregular track", "irregular_track", [&] { return paper::run_irregular_track(c, s.track, s.irregular); }},
      {"the car", "car", [&] { return paper::run_car(c, s.car); }},
  };
  int number = 3 + static_cast<int>(side.size());
  for (const Stage& stage : stages) {
    ++number;
    if (c.stop_requested()) return interrupted_in(c, number, stage.name);
    const double ts = c.elapsed(), cs = cpu_seconds();
    if (!stage.run()) return interrupted_in(c, number, stage.name);
    c.timings[stage.timing] = c.elapsed() - ts;
    cpu[stage.timing] = cpu_seconds() - cs;
  }
  const std::vector<paper::Claim> claims = paper::paper_claims(s);

  if (c.stop_requested()) return interrupted_in(c, paper::stage_count, "figures and report");
  c.progress(paper::stage_count, "figures and report", 0.0);
  const double ts = c.elapsed(), cs = cpu_seconds();
  const paper::FigureTally figures = paper::render_figures(c, s);
  json j = study_json(c, claims, s, figures);
  c.timings["figures"] = c.elapsed() - ts;
  c.timings["total"] = c.elapsed();
  cpu["figures"] = cpu_seconds() - cs;
  cpu["total"] = cpu_seconds() - cpu0;
  j["timings_s"] = c.timings;
  j["timings_cpu_s"] = cpu;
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
