#!/usr/bin/env bash
# Set-up command (a) of the README: installs what is missing, builds, and runs the main
# job with its built-in defaults: the paper's study (`wheelset paper`), whose report is
# ${OUT:-out}/paper/report.html. PAPER_ARGS=--quick gives the coarse version.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/wheelset paper --out "${OUT:-out}/paper" ${PAPER_ARGS:-}
