// A stage of the paper's study beyond the paper: the GPE tolerance over every phase on the
// track model (docs/model.md §16.1, §21) on an irregular track, ERRI B176 low and high level
// (§28.1), against the perfect track's of the track model's stage. Each point's stability is
// judged on the ideal track and its safety (Y/Q, SumY as 2 m sliding means, lift, unloading)
// on a run from rest on each of a few realisations (§28.8: common random numbers, the point
// admissible if it holds on every one). The speeds: the bounce resonance and the first speed
// the rigid tolerance answers for (the quick study: the resonance alone). Writes
// irregular_track/<level>/ in the format of `wheelset tolerance`, and the figure of the three
// tracks' tolerances into irregular_track/figures/ (shown in the report's section beyond the paper).
#include <cmath>
#include <string>

#include "paper/stages.hpp"
#include "wheelset/figures/figure.hpp"
#include "wheelset/results/tolerance_csv.hpp"
#include "wheelset/results/unbalance.hpp"
#include "wheelset/study/sweep_track.hpp"
#include "wheelset/sweeps/guided_phase_limit.hpp"

namespace wheelset::paper {

namespace {

// The realisations every point runs on: few, since each adds a run of the track model per
// point (§28.8); the confidence they give is stated with them.
std::uint64_t realisations(const Context& c) { return c.quick ? 1 : 2; }

}  // namespace

bool run_irregular_track(Context& c, const TrackStage& perfect, IrregularTrackStage& r) {
  const int stage = irregular_track_stage;
  c.progress(stage, "irregular track", 0.0);
  fresh_dir(c.out / dir_irregular);
  Scenario s;
  s.source = "wheelset paper";
  s.parameters = with_gpe(c.p0, 0.0, map_beta);
  s.parameters.vertical.model = VerticalModel::Track;
  sweeps::ToleranceOptions& t = r.search;
  t = paper_tolerance_search(c);
  // the quick study's phase grid and runs in both studies: each point runs the track model
  // once more per realisation
  t.beta_points = 5, t.refine_levels = 1;
  t.point.attractor.settle = short_settle, t.point.attractor.window = short_window;
  if (std::isfinite(perfect.resonance_speed)) t.speeds.push_back(perfect.resonance_speed);
  if (!c.quick) t.speeds.push_back(tolerance_named_speeds[0]);
  t.point.track_realisations.count = realisations(c);
  json levels = json::array();
  const IrregularitySpectrum spectra[] = {IrregularitySpectrum::erri_low, IrregularitySpectrum::erri_high};
  for (std::size_t k = 0; k < 2; ++k) {
    Scenario sk = s;
    sk.parameters.irregularity.spectrum = spectra[k];
    study::fit_track_to_sweep(sk, t.speeds, t.point);
    const Parameters& p = sk.parameters;
    r.levels[k] = sweeps::guided_gpe_tolerance(p, t, [&](std::size_t done, std::size_t total) {
      c.progress(stage, "irregular track " + std::string(to_string(spectra[k])) + " (" + std::to_string(done) + "/" +
                            std::to_string(total) + " searches)",
                 (double(k) + double(done) / double(total)) / 2.0);
    });
    if (c.stop_requested() || r.levels[k].empty()) return false;
    const fs::path d = c.out / dir_irregular / to_string(spectra[k]);
    fresh_dir(d);
    results::write_tolerance_csv((d / "tolerance.csv").string(), r.levels[k], p.m_w);
    results::write_tolerance_phases_csv((d / "tolerance_phases.csv").string(), r.levels[k]);
    results::write_tolerance_summary_json((d / "summary.json").string(),
                                          {"wheelset paper", "paper-irregular-track", {}, t, sweeps::sumy_limit(p),
                                           c.threads, r.levels[k], p.m_w});
    levels.push_back({{"irregularity", to_string(spectra[k])},
                      {"seed", p.irregularity.seed},
                      {"first_realisation", p.irregularity.realisation},
                      {"length", p.irregularity.length},
                      {"wavelength_min", p.irregularity.wavelength_min},
                      {"wavelength_max", p.irregularity.wavelength_max},
                      {"allowable", tolerance_allowable_json(r.levels[k], p.m_w)}});
  }
  c.numbers["irregular_track"] = {
      {"model", "track (docs/model.md §17, §21)"},
      {"units", "SI: m, m/s"},
      {"realisations", t.point.track_realisations.count},
      {"statistic", to_string(t.point.track_realisations.statistic)},
      {"confidence_q5", sweeps::minimum_below_quantile_confidence(t.point.track_realisations.count, 0.05)},
      {"gpe_resolution", t.gpe_resolution},
      {"beta_points", t.beta_points},
      {"refine_levels", t.refine_levels},
      {"settle", t.point.attractor.settle},
      {"window", t.point.attractor.window},
      {"speeds", t.speeds},
      {"levels", levels}};
  return true;
}

// The tolerance over speed on the three tracks: the perfect track's from the track model's
// stage (track_model/tolerance/), ERRI low and high from this stage.
void render_irregular_figure(const Context& c, const TrackStage& perfect, const IrregularTrackStage& r,
                             FigureTally& tally) {
  if (r.levels[0].empty()) return;
  const fs::path d_fig = c.out / dir_irregular / "figures";
  try {
    fresh_dir(d_fig);
    figures::FigureData d{"irregular_track_tolerance.csv",
                          {"GPE tolerance over every phase on the track model [mm]; NaN: none admissible",
                           "track 0 perfect (track_model/tolerance/), 1 erri_low, 2 erri_high (irregular_track/)"},
                          {"speed_m_s", "e_tol_mm", "track"}, {}};
    const std::vector<sweeps::ToleranceResult>* tracks[] = {&perfect.tolerance, &r.levels[0], &r.levels[1]};
    for (int k = 0; k < 3; ++k)
      for (const sweeps::ToleranceResult& x : *tracks[k])
        d.rows.push_back({x.speed, x.any ? x.e_tol * 1e3 : nan, double(k)});
    figures::write_figure_data(d_fig.string(), d);
    figures::Figure f{"irregular_track_tolerance", "stability_map",
                      "GPE tolerance over every phase on the track model: perfect and irregular tracks", "", {}, 1000, 650};
    figures::FigurePanel p;
    p.x = {"speed v [m/s]", false, 0.0};
    p.y = {"GPE tolerance e_tol [mm]", false, 0.0};
    p.settings.push_back("set key top left opaque box");
    const char* styles[] = {"linespoints pt 7 ps 0.8 lw 2 lc rgb '#1f77b4'", "points pt 5 ps 1.4 lc rgb '#ff7f0e'",
                            "points pt 9 ps 1.6 lc rgb '#d62728'"};
    const char* labels[] = {"perfect track", "ERRI B176 low level", "ERRI B176 high level"};
    for (int k = 0; k < 3; ++k)
      p.series.push_back({d.file, "\"speed_m_s\":(column(\"track\") == " + std::to_string(k) + " ? column(\"e_tol_mm\") : NaN)",
                          styles[k], labels[k]});
    f.panels.push_back(p);
    f.caption = "The GPE tolerance over every mounting phase on the track model (docs/model.md §16.1, §21) on a perfect "
                "track and on ERRI B176 low and high level tracks (docs/model.md §28.1), each point judged on " +
                std::to_string(realisations(c)) + " realisation(s) by the largest 2 m sliding mean of Y/Q and SumY, "
                "wheel lift and unloading (docs/model.md §28.8).";
    // no manifest: the figure is the report's section's own, not a supplementary one
    figures::render_figure(f, d_fig.string());
    ++tally.figures;
  } catch (const std::exception& e) {
    tally.errors.push_back(std::string("irregular_track_tolerance: ") + e.what());
  }
}

}  // namespace wheelset::paper
