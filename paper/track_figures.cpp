// The figures of the track model's stage (docs/model.md §21), in figures/: the GPE limit
// over speed on the rigid and on the track model, and the dynamic wheel load amplitude per
// millimetre of GPE over speed. Their data come from the stage's result files
// (fig5_map/gpe_limit.csv, track_model/gpe_limit.csv, track_model/vertical_response.csv),
// their sentences from the stage's numbers.
#include <cmath>

#include "paper/stages.hpp"
#include "wheelset/figures/plot_dir.hpp"
#include "wheelset/results/map_csv.hpp"
#include "wheelset/results/vertical_response_csv.hpp"

namespace wheelset::paper {

namespace {

void render_track_gpe_limit(const fs::path& d_fig, const Context& c, const TrackStage& t) {
  const std::vector<sweeps::GpeLimit> rigid = results::read_gpe_limit_csv((c.out / dir_map / "gpe_limit.csv").string());
  const std::vector<sweeps::GpeLimit> track = results::read_gpe_limit_csv((c.out / dir_track / "gpe_limit.csv").string());
  figures::FigureData d{"track_gpe_limit.csv",
                   {"largest admissible GPE per speed [mm], beta = 45 deg; NaN: none admissible",
                    "rigid: fig5_map/gpe_limit.csv, track: track_model/gpe_limit.csv"},
                   {"speed_m_s", "gpe_limit_mm", "model"}, {}};
  for (int model = 0; model < 2; ++model)
    for (const sweeps::GpeLimit& l : model == 0 ? rigid : track)
      d.rows.push_back({l.speed, l.any ? l.gpe_limit * 1e3 : nan, double(model)});
  figures::write_figure_data(d_fig.string(), d);
  figures::Figure f{"track_gpe_limit", "stability_map", "GPE limit over speed: rigid contact and track against the track model",
               "", {}, 1000, 650};
  figures::FigurePanel p;
  p.x = {"speed v [m/s]", false, 0.0};
  p.y = {"GPE limit e_L = e_R [mm]", false, 0.0};
  p.settings.push_back("set key top right opaque box");
  p.series.push_back({d.file, "\"speed_m_s\":(column(\"model\") == 0 ? column(\"gpe_limit_mm\") : NaN)",
                      "linespoints pt 7 ps 0.6 lw 2 lc rgb '#1f77b4'",
                      "rigid model (paper, Fig. 5): lift, Y/Q, SumY, stability"});
  p.series.push_back({d.file, "\"speed_m_s\":(column(\"model\") == 1 ? column(\"gpe_limit_mm\") : NaN)",
                      "linespoints pt 5 ps 0.8 lw 2.5 lc rgb '#d62728'", "track model: the same and dQ/Q <= 0.6"});
  f.panels.push_back(p);
  f.caption = "The largest admissible GPE per speed (beta = 45 deg; Fig. 5's GPE grid at one of every " +
              std::to_string(t.stride) + " of its speeds) with the paper's rigid contact and track, and with " +
              "wheelset bounce and roll on Hertz contacts over a lumped ballasted track (docs/model.md §17, §21), " +
              "where the wheel unloading dQ/Q <= 0.6 is judged too. ";
  if (std::isfinite(t.min_ratio))
    f.caption += "Below v_cr the track model's limit is smallest against the rigid one at " + g(t.min_ratio_speed, 4) +
                 " m/s: " + g(t.min_ratio_track * 1e3, 3) + " mm instead of " + g(t.min_ratio_rigid * 1e3, 3) +
                 " mm (" + g(100.0 * t.min_ratio, 3) + " %), limited by " + to_string(t.min_ratio_by) + ".";
  if (std::isfinite(t.max_ratio) && t.max_ratio > 1.0)
    f.caption += " Above the resonance the track carries more: at " + g(t.max_ratio_speed, 4) + " m/s its limit is " +
                 g(t.max_ratio, 3) + " times the rigid one (or the grid's end), since the load amplitude per mm of " +
                 "GPE falls below the rigid model's m_w Omega^2 there (figure track_load_amplitude).";
  figures::render_and_record(f, {d.file}, d_fig.string(), true);
}

void render_load_amplitude(const fs::path& d_fig, const Context& c, const TrackStage& t) {
  const std::vector<LoadAmplitudePoint> load =
      results::read_vertical_response_csv((c.out / dir_track / "vertical_response.csv").string());
  figures::FigureData d{"track_load_amplitude.csv",
                   {"amplitude of the dynamic wheel load N - N0 per mm of GPE [kN/mm], e_L = e_R, the larger wheel",
                    "linear frequency response of the chain (docs/model.md §17.4), track_model/vertical_response.csv"},
                   {"speed_m_s", "rotation_Hz", "rigid_kN_per_mm", "in_phase_kN_per_mm", "anti_phase_kN_per_mm"}, {}};
  for (const LoadAmplitudePoint& a : load)
    d.rows.push_back({a.speed, a.rotation_frequency, a.rigid * 1e-6, a.in_phase * 1e-6, a.anti_phase * 1e-6});
  figures::write_figure_data(d_fig.string(), d);
  figures::Figure f{"track_load_amplitude", "param_study", "Dynamic wheel load per mm of GPE over speed", "", {}, 1000, 650};
  figures::FigurePanel p;
  p.x = {"speed v [m/s]", false, 0.0};
  p.y = {"load amplitude per GPE |N - N0| / e [kN/mm]", true};
  p.settings.push_back("set key top left opaque box");
  p.series.push_back({d.file, "\"speed_m_s\":\"rigid_kN_per_mm\"", "lines lw 2 dt 2 lc rgb '#1f77b4'",
                      "rigid model: m_w Omega^2"});
  p.series.push_back({d.file, "\"speed_m_s\":\"in_phase_kN_per_mm\"", "lines lw 2.5 lc rgb '#d62728'",
                      "track model, in phase (beta = 0): bounce"});
  p.series.push_back({d.file, "\"speed_m_s\":\"anti_phase_kN_per_mm\"", "lines lw 2 lc rgb '#2ca02c'",
                      "track model, anti-phase (beta = 180 deg): roll"});
  if (std::isfinite(t.peak_speed))
    p.settings.push_back(figures::vertical_marker(t.peak_speed, "peak " + g(t.peak_speed, 3) + " m/s"));
  f.panels.push_back(p);
  f.caption = "The amplitude of the dynamic wheel load per millimetre of GPE from the linear steady response of the "
              "wheelset on its Hertz contacts and the lumped track (docs/model.md §17.4, §21). The rigid model's "
              "unbalance enters the load directly and grows as v^2. ";
  if (std::isfinite(t.peak_speed))
    f.caption += "On the track the in-phase load peaks at " + g(t.peak_speed, 3) + " m/s, where the wheel rotation " +
                 "frequency " + g(t.peak_frequency, 3) + " Hz meets the wheelset-on-track bounce mode: " +
                 g(t.peak_load * 1e-6, 3) + " kN/mm, " + g(t.peak_load / t.peak_rigid, 3) +
                 " times the rigid model's " + g(t.peak_rigid * 1e-6, 3) + " kN/mm there.";
  figures::render_and_record(f, {d.file}, d_fig.string(), true);
}

}  // namespace

void render_track_figures(const fs::path& d_fig, const Context& c, const TrackStage& t, FigureTally& tally) {
  if (t.track.empty()) return;
  for (int k = 0; k < 2; ++k) {
    try {
      if (k == 0) render_track_gpe_limit(d_fig, c, t);
      else render_load_amplitude(d_fig, c, t);
      ++tally.figures;
    } catch (const std::exception& e) {
      tally.errors.push_back(std::string(k == 0 ? "track_gpe_limit: " : "track_load_amplitude: ") + e.what());
    }
  }
}

}  // namespace wheelset::paper
