#pragma once
// `--plot` for any command (docs/figures.md): after a command has written its results to
// DIR, render every figure of DIR with gnuplot (io/plot_dir.hpp). A command adds the flag
// with add_plot_flag() and, after success, returns plot_after(DIR, quiet) as its exit code.

#include <string>

#include <CLI/CLI.hpp>

namespace wheelset::app {

// Adds the flag --plot (figures after the results, off by default) bound to `plot`.
CLI::Option* add_plot_flag(CLI::App* command, bool& plot);

// Before a command runs: 0 if gnuplot can be found, else prints the one-line reason and
// returns 2 (so that a long computation does not end in a missing plotter).
int plot_preflight();

// Renders the figures of dir and prints what it wrote (unless quiet). Returns 0, or 2 if
// gnuplot is missing, or 1 if a figure could not be drawn (each reason on stderr).
int plot_after(const std::string& dir, bool quiet);

}  // namespace wheelset::app
