#!/usr/bin/env bash
# Set-up command (b) of the README: installs what is missing, builds, and runs the whole
# test suite (GoogleTest unit tests, SciPy reference comparisons, CLI checks) with CTest.
# Exits non-zero if anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j "$(nproc)" "$@"
