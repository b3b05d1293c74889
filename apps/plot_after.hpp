#pragma once
// `--plot` for any command (docs/figures.md): after a command has written its results to
// DIR, render every figure of DIR with gnuplot (io/plot_dir.hpp). A command adds the flag
// with add_plot_flag() and, after success, returns plot_after(DIR, quiet) as its exit code.

#include <functional>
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

// The one way a command runs once CLI11 has parsed it: with --plot, gnuplot is checked
// first (a long computation must not end in a missing plotter); then the command; then,
// if it succeeded and --plot was given, the figures of the directory out_dir() names.
// A non-zero exit code (commands.hpp) ends the program with that code.
void run_command_with_figures(CLI::App* command, const bool& plot, const bool& quiet,
                              std::function<int()> run, std::function<std::string()> out_dir);

}  // namespace wheelset::app
