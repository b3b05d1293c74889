// `wheelset plot DIR`: re-renders every figure of the results saved in DIR (and its
// subdirectories) with gnuplot, from the saved data alone; no simulation runs.
// docs/figures.md lists the figures drawn from each command's output.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "plot_after.hpp"
#include "sweep_runs.hpp"
#include "wheelset/figures/plot_dir.hpp"
#include "wheelset/figures/report_html.hpp"

namespace wheelset::app {

namespace {

struct PlotCommandOptions {
  std::string dir;
  bool no_recursive = false;
  bool quiet = false;
};

int plot_directory_command(const std::string& dir, bool recursive, bool quiet) {
  figures::PlotOptions po;
  po.recursive = recursive;
  figures::PlotResult r;
  try {
    r = figures::plot_directory(dir, po);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  for (const std::string& e : r.errors) std::fprintf(stderr, "wheelset: plot: %s\n", e.c_str());
  if (!quiet)
    for (const std::string& n : r.notes) std::fprintf(stderr, "wheelset: plot: note: %s\n", n.c_str());
  if (r.result_dirs.empty()) {
    std::fprintf(stderr,
                 "wheelset: error: %s: no results to plot (looked for timeseries.csv, analysis.json, eigen.csv, "
                 "bifurcation.csv, map.csv, frictional_work.csv, wear_history.csv, figures/figures.json)\n",
                 dir.c_str());
    return exit_input_error;
  }
  // a `wheelset paper` directory: its report is rebuilt from the saved study too
  std::error_code ec;
  bool report = false;
  if (std::filesystem::is_regular_file(std::filesystem::path(dir) / "study.json", ec)) {
    try {
      figures::write_report_html(dir);
      report = true;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "wheelset: plot: %s\n", e.what());
      r.errors.push_back(e.what());
    }
  }
  if (!quiet) {
    if (report) std::printf("wheelset plot: rebuilt %s/report.html\n", dir.c_str());
    std::printf("wheelset plot: %zu figures from %zu result directories\n", r.figures.size(), r.result_dirs.size());
    for (const figures::PlottedFigure& f : r.figures)
      std::printf("  %-15s %s/%s.{png,svg,gp}\n", f.kind.c_str(), f.dir.c_str(), f.name.c_str());
  }
  return r.errors.empty() ? exit_ok : 1;
}

}  // namespace

CLI::Option* add_plot_flag(CLI::App* command, bool& plot) {
  return command->add_flag("--plot", plot,
                           "Also render the figures of the results (gnuplot: PNG, SVG, script and data in "
                           "OUT/figures; docs/figures.md)");
}

int plot_preflight() {
  try {
    figures::find_gnuplot();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheelset: error: %s\n", e.what());
    return exit_input_error;
  }
  return exit_ok;
}

int plot_after(const std::string& dir, bool quiet) { return plot_directory_command(dir, false, quiet); }

void run_command_with_figures(CLI::App* command, const bool& plot, const bool& quiet,
                              std::function<int()> run, std::function<std::string()> out_dir) {
  command->callback([&plot, &quiet, run = std::move(run), out_dir = std::move(out_dir)]() {
    int code = plot ? plot_preflight() : exit_ok;
    if (code == exit_ok) code = run();
    // under mpirun only the writer (rank 0) has the files to draw
    if (code == exit_ok && plot && point_distributor().writes()) code = plot_after(out_dir(), quiet);
    if (code != exit_ok) throw CLI::RuntimeError(code);
  });
}

void register_plot(CLI::App& app) {
  auto o = std::make_shared<PlotCommandOptions>();
  CLI::App* c = app.add_subcommand(
      "plot",
      "Render the figures of saved results with gnuplot (docs/figures.md), without recomputing: for\n"
      "every directory under DIR holding the output of run, analyze, stability, bifurcation, map, wear or\n"
      "paper, writes DIR/figures/NAME.png, NAME.svg, NAME.gp (the script, to restyle) and NAME.csv (the\n"
      "data in the units of the axes), and figures.json (the list with captions). Exit 0 when every\n"
      "figure was drawn, 1 if some could not be, 2 if gnuplot is missing or DIR holds no results.");
  c->add_option("dir", o->dir, "Directory with results")->required()->check(CLI::ExistingDirectory);
  c->add_flag("--no-recursive", o->no_recursive, "Only DIR itself, not its subdirectories");
  c->add_flag("--quiet,-q", o->quiet, "Print nothing but errors");
  c->callback([o]() {
    const int code = plot_directory_command(o->dir, !o->no_recursive, o->quiet);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace wheelset::app
