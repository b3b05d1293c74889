#pragma once
// DIR/report.html of `wheelset paper` (docs/figures.md): the parameter table, every figure
// of the study with its caption and links to its SVG, data and script, the table "the
// paper states / this model computes" and the study's choices. Built from DIR/study.json
// and the figure manifests (DIR/**/figures/figures.json) alone, so `wheelset plot DIR`
// rebuilds it without recomputing. Plain HTML and CSS, no script, relative links only.

#include <string>

namespace wheelset::figures {

// Writes dir/report.html atomically; throws std::runtime_error if dir/study.json is
// missing or malformed.
void write_report_html(const std::string& dir);

}  // namespace wheelset::figures
