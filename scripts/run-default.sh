#!/usr/bin/env bash
# Set-up command (a) of the README: installs what is missing, builds, and runs the main
# job with its built-in defaults. Results go to ${OUT:-out}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/wheelset run --out "${OUT:-out}/run"
