#pragma once
// `wheelset paper`: the journal study (seed paper, docs/model.md) end to end, from the
// library with config objects (no command line is run, no scenario text is written). One
// file per stage in paper/. It writes into one directory:
//   stability/          root locus, v_cr of e = 0, continuation branch (stability format)
//   fig5_map/           stability map over speed x GPE 0-3 mm (map format) + v_cr, v_lim
//   fig6_bifurcation/   e0/ and gpe/: bifurcation sweeps up and down (bifurcation format)
//   fig7_psd/           e0/ and gpe/: runs at 25 m/s (run format)
//   fig8_work/          wear run at 25 m/s, e = 0.2 mm, beta = 45 deg (wear format)
//   fig9_wear/          wear run at 25 m/s, e = 0.4 mm, beta = 180 deg (wear format)
//   figures/            the composite figures (fig6, fig7 comparisons)
//   study.json          every number computed, the paper's claims against them, timings
//   report.html         (figures/report_html.hpp)
// and renders every figure (figures/plot_dir.hpp). docs/figures.md describes the study and its
// choices (which GPE for Figs. 6-7, beta of the map).

#include <atomic>
#include <functional>
#include <string>

namespace wheelset {

struct PaperStudyOptions {
  std::string out_dir = "out/paper";
  bool quick = false;  // coarse grids and short runs (minutes instead of tens of minutes)
  int threads = 0;     // worker threads of the stability map (0: all cores)
  // Progress: (stage number 1..stages, stages, stage name, fraction of the stage done).
  std::function<void(int, int, const std::string&, double)> progress;
  // When *stop becomes true the study ends within the computation it runs: the stages
  // finished are kept, study.json says "interrupted" and in which stage (no report).
  const std::atomic<bool>* stop = nullptr;
};

struct PaperStudyResult {
  std::string study_json;  // path of study.json
  std::string report;      // path of report.html
  int figures = 0;         // figures rendered
  int figure_errors = 0;   // figures that could not be drawn (listed in study.json)
  double wall_time_s = 0.0;
  bool interrupted = false;  // stopped by PaperStudyOptions::stop
  int stages_done = 0;       // stages whose results are complete
  std::string stopped_in;    // name of the stage that was running
};

// Runs the study; throws std::runtime_error (I/O, gnuplot missing: figures::FigureError).
PaperStudyResult run_paper_study(const PaperStudyOptions& o);

}  // namespace wheelset
