// Stage 8 of the paper's study: the figures of every result directory (`wheelset plot`)
// and the two composites of the paper, Fig. 6 (both bifurcation diagrams) and Fig. 7
// (both spectra), in figures/.
#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>

#include "paper/stages.hpp"
#include "wheelset/figures/plot_dir.hpp"
#include "wheelset/sweeps/point_pool.hpp"

namespace wheelset::paper {

namespace {

// Fig. 6: the diagrams without and with GPE, one panel each.
void render_fig6(const fs::path& d_fig, const fs::path& d_bif, const StudyStages& s) {
  const LinearStage& L = s.linear;
  const BifurcationStage& B = s.bifurcation;
  std::vector<std::string> files;
  figures::Figure f6{"fig6_bifurcation", "bifurcation", "Fig. 6: bifurcation diagrams without and with GPE", "", {}, 1000, 1100};
  for (int k = 0; k < 2; ++k) {
    bool br = false;
    const std::string prefix = k == 0 ? "fig6_e0" : "fig6_gpe";
    for (const figures::FigureData& d : figures::bifurcation_figure_data((d_bif / (k == 0 ? "e0" : "gpe")).string(), prefix, br)) {
      figures::write_figure_data(d_fig.string(), d);
      files.push_back(d.file);
    }
    figures::FigurePanel p;
    p.title = k == 0 ? "without GPE (e = 0)" : "with GPE: " + figures::scenario_label(nan, fig6_gpe, fig6_gpe, map_beta);
    p.x = {"speed v [m/s]", false, B.sweep.front(), B.sweep.back()};
    p.y = {"lateral displacement y [mm]"};
    p.settings.push_back("set key top left opaque box");
    figures::add_bifurcation_series(p, prefix, "", br);
    // the markers' labels go in the key: v_lim and v_cr may lie a fraction of a m/s apart
    if (k == 0) {
      figures::add_keyed_vertical_marker(p, L.v_cr0, "v_cr = " + g(L.v_cr0, 5) + " m/s", 0);
      if (std::isfinite(L.v_lim0) && std::abs(L.v_lim0 - L.v_cr0) > 0.5)
        figures::add_keyed_vertical_marker(p, L.v_lim0, "v_lim = " + g(L.v_lim0, 5) + " m/s", 1);
    } else {
      if (std::isfinite(B.v_cr6)) figures::add_keyed_vertical_marker(p, B.v_cr6, "v_cr(e) = " + g(B.v_cr6, 5) + " m/s", 0);
      if (std::isfinite(B.v_lim6))
        figures::add_keyed_vertical_marker(p, B.v_lim6, "v_lim(e) = " + g(B.v_lim6, 5) + " m/s", 1);
    }
    f6.panels.push_back(p);
  }
  f6.caption = "Bifurcation diagrams over speed without GPE (top) and with e_L = e_R = " + g(fig6_gpe * 1e3, 2) +
               " mm, beta = 45 deg (bottom): max |y| after a sweep up from rest (filled) and down from a hunting "
               "state (open), Poincare section points (dots) and, for e = 0, the continued limit cycle (stable "
               "solid, unstable dashed). Verticals: v_cr and v_lim of each case, named in the key.";
  figures::render_and_record(f6, files, d_fig.string(), true);
}

// Fig. 7: both spectra in one panel.
void render_fig7(const fs::path& d_fig, const PsdStage& P) {
  const std::string at = "at " + g(paper_speed) + " m/s";
  figures::FigureData d{"fig7_psd.csv",
                   {"Welch PSD of the lateral acceleration " + at + " from t = 2 s (Hann, 50 % overlap, density)",
                    "without GPE: fig7_psd/e0, with GPE (0.2 mm, beta 45 deg): fig7_psd/gpe"},
                   {"frequency_Hz", "psd_e0", "psd_gpe"}, {}};
  for (std::size_t i = 1; i < P.sp0.frequency.size(); ++i)
    d.rows.push_back({P.sp0.frequency[i], P.sp0.density[i] > 0 ? P.sp0.density[i] : nan,
                      P.sp1.density[i] > 0 ? P.sp1.density[i] : nan});
  figures::write_figure_data(d_fig.string(), d);
  figures::Figure f7{"fig7_psd", "psd", "Fig. 7: PSD of the lateral acceleration, v = " + g(paper_speed) + " m/s, with and without GPE",
                "", {}, 1000, 650};
  figures::FigurePanel p;
  p.x = {"frequency [Hz]", false, 0.0, 100.0};
  // the decades above the noise floor only: below it the spectrum is the integrator's error
  const double floor_decade = std::pow(10.0, std::floor(std::log10(P.noise_floor)));
  double peak0 = 0.0;
  for (std::size_t i = 1; i < P.sp0.density.size(); ++i) peak0 = std::max(peak0, P.sp0.density[i]);
  p.y = {"PSD of lateral acceleration [(m/s^2)^2/Hz]", true, floor_decade};
  p.settings.push_back(figures::vertical_marker(P.f_rot, "wheel rotation " + g(P.f_rot, 4) + " Hz"));
  p.series.push_back({"fig7_psd.csv", "\"frequency_Hz\":\"psd_e0\"", "lines lw 1.5 lc rgb '#1f77b4'",
                      peak0 < P.noise_floor ? "without GPE (e = 0): below the noise floor" : "without GPE (e = 0)"});
  p.series.push_back({"fig7_psd.csv", "\"frequency_Hz\":\"psd_gpe\"", "lines lw 1.5 lc rgb '#ff7f0e'",
                      "with GPE: e_L = e_R = 0.2 mm, beta = 45 deg"});
  f7.panels.push_back(p);
  f7.caption = "Power spectral density of the lateral acceleration " + at + " from t = 2 s, without GPE (blue) and "
               "with e_L = e_R = 0.2 mm, beta = 45 deg (orange); RMS " + g(P.rms0, 3) + " and " + g(P.rms1, 3) +
               " m/s^2. The GPE forces the wheelset at the rotation frequency and its harmonics. Only the decades "
               "above the numerical noise floor " + g(P.noise_floor, 2) + " (m/s^2)^2/Hz are drawn (white noise of "
               "rtol = " + g(P.rtol, 2) + " times the larger RMS over 0 to fs/2); " +
               (peak0 < P.noise_floor ? std::string("the spectrum without GPE lies wholly below it (the wheelset "
                                                    "comes to rest), so it is not drawn.")
                                      : std::string("below it the spectra are numerical noise.")) +
               " The data file holds the whole spectra.";
  figures::render_and_record(f7, {"fig7_psd.csv"}, d_fig.string(), true);
}

// The creep laws compared: each law's lateral creep curve on the paper's patch, and the
// linear critical speed it gives the centred wheelset (in the key).
void render_creep_laws(const fs::path& d_fig, const LinearStage& L, const Parameters& p0) {
  if (L.laws.empty()) return;
  figures::FigureData d{"creep_laws.csv",
                   {"-Fy [kN] over the lateral creepage xi_y on the paper's patch (docs/model.md §2), xi_x = phi = 0",
                    "one column per creep law, in the order of study.json numbers.contact_laws"},
                   {"xi_y"}, {}};
  for (std::size_t k = 0; k < L.laws.size(); ++k) d.columns.push_back("law" + std::to_string(k));
  for (std::size_t i = 0; i < L.laws.front().curve.size(); ++i) {
    std::vector<double> row{L.laws.front().curve[i].xi_y};
    for (const LawResult& law : L.laws) row.push_back(-law.curve[i].Fy * 1e-3);
    d.rows.push_back(row);
  }
  figures::write_figure_data(d_fig.string(), d);
  figures::Figure f{"creep_laws", "creep", "Creep laws compared on the paper's patch", "", {}, 1000, 700};
  figures::FigurePanel p;
  p.x = {"lateral creepage xi_y [-]", false, 0.0, creep_curve_xi_max};
  p.y = {"lateral creep force -F_y [kN]", false, 0.0};
  p.settings.push_back("set key top left opaque box");
  const char* colours[] = {"'#1f77b4'", "'#ff7f0e'", "'#2ca02c'", "'#d62728'", "'#9467bd'", "'#8c564b'", "'#7f7f7f'"};
  for (std::size_t k = 0; k < L.laws.size(); ++k) {
    const LawResult& law = L.laws[k];
    const std::string v = law.lin.found ? "v_cr = " + g(law.lin.v_cr, 4) + " m/s" : "no v_cr below 1000 m/s";
    p.series.push_back({d.file, "\"xi_y\":\"law" + std::to_string(k) + "\"",
                        std::string(k == 0 ? "lines lw 3" : "lines lw 2 dt " + std::to_string(1 + k % 4)) +
                            " lc rgb " + colours[k % 7],
                        law.label + ": " + v});
  }
  f.panels.push_back(p);
  f.caption = "The lateral creep force of one wheel over the lateral creepage with each creep law of docs/model.md §13 "
              "on the paper's patch (a = " + g(p0.a * 1e3) + " mm, b = " + g(p0.b * 1e3) + " mm, N = " + g(p0.N0 * 1e-3) +
              " kN, mu = " + g(p0.mu) + "; Polach with its own "
              "friction mu0, at the paper's 25 m/s; spin creepage zero here), and in the key the linear critical "
              "speed of the centred wheelset with that law. Vermeulen-Johnson, Shen-Hedrick-Elkins and FASTSIM saturate at "
              "mu N = " + g(p0.mu * p0.N0 * 1e-3, 3) + " kN, Polach at its own, higher friction; Kalker's linear theory does not "
              "saturate. The slope at zero creepage sets v_cr: Kalker's "
              "coefficients are 14-18 % below Vermeulen-Johnson's (docs/model.md §13.2), Polach's reduction "
              "factors lower the slope further (docs/model.md §13.4).";
  figures::render_and_record(f, {d.file}, d_fig.string(), true);
}

// The study's own figures, in figures/ (one manifest, so drawn one after another).
FigureTally render_study_figures(const Context& c, const StudyStages& s) {
  FigureTally t;
  const fs::path d_bif = c.out / dir_bifurcation;
  const fs::path d_fig = c.out / "figures";
  fresh_dir(d_fig);
  try {
    render_fig6(d_fig, d_bif, s);
    ++t.figures;
  } catch (const std::exception& e) {
    t.errors.push_back(std::string("fig6_bifurcation: ") + e.what());
  }
  try {
    render_fig7(d_fig, s.psd);
    ++t.figures;
  } catch (const std::exception& e) {
    t.errors.push_back(std::string("fig7_psd: ") + e.what());
  }
  try {
    render_creep_laws(d_fig, s.linear, c.p0);
    if (!s.linear.laws.empty()) ++t.figures;
  } catch (const std::exception& e) {
    t.errors.push_back(std::string("creep_laws: ") + e.what());
  }
  render_track_figures(d_fig, c, s.track, t);
  render_irregular_figure(c, s.track, s.irregular, t);
  return t;
}

}  // namespace

// Each result directory's figures (its own figures/ and manifest) and the study's figures
// are independent jobs: they run on the study's threads, each job's gnuplot processes one
// after another, and their tallies are joined in the jobs' order, so that study.json and
// every file are those of one thread. The spectra's directories (the largest data, some
// 40 % of the time) are taken first.
FigureTally render_figures(const Context& c, const StudyStages& s) {
  figures::PlotOptions po;
  po.recursive = false;
  const fs::path d_bif = c.out / dir_bifurcation, d_psd = c.out / dir_psd;
  const std::vector<fs::path> dirs = {c.out / dir_linear, c.out / dir_map, d_bif / "e0", d_bif / "gpe",
                                      d_psd / "e0",       d_psd / "gpe",   c.out / dir_work, c.out / dir_wear,
                                      c.out / dir_track};
  const std::size_t jobs = dirs.size() + 1;  // the last: the study's own figures
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    if (dirs[i].parent_path() == d_psd) order.push_back(i);
  for (std::size_t i = 0; i < jobs; ++i)
    if (i == dirs.size() || dirs[i].parent_path() != d_psd) order.push_back(i);
  std::vector<FigureTally> tallies(jobs);
  std::vector<std::exception_ptr> failures(jobs);
  std::mutex progress_mutex;
  std::size_t done = 0;  // under progress_mutex
  sweeps::run_point_pool(jobs, c.threads, nullptr, [&](std::size_t k) {
    const std::size_t i = order[k];
    try {
      if (i == dirs.size()) {
        tallies[i] = render_study_figures(c, s);
      } else {
        const figures::PlotResult r = figures::plot_directory(dirs[i].string(), po);
        tallies[i].figures = static_cast<int>(r.figures.size());
        tallies[i].errors = r.errors;
        tallies[i].notes = r.notes;
      }
    } catch (...) {
      failures[i] = std::current_exception();  // gnuplot missing: rethrown below, as on one thread
    }
    const std::lock_guard<std::mutex> lock(progress_mutex);
    c.progress(stage_count, "figures: " + (i == dirs.size() ? std::string("figures") : fs::relative(dirs[i], c.out).string()),
               double(++done) / double(jobs + 1));
    return true;
  });
  FigureTally t;
  for (std::size_t i = 0; i < jobs; ++i) {
    if (failures[i]) std::rethrow_exception(failures[i]);
    t.figures += tallies[i].figures;
    t.errors.insert(t.errors.end(), tallies[i].errors.begin(), tallies[i].errors.end());
    t.notes.insert(t.notes.end(), tallies[i].notes.begin(), tallies[i].notes.end());
  }
  return t;
}

}  // namespace wheelset::paper
