#!/usr/bin/env bash
# Golden run: every example scenario (shortened where a full run takes minutes) and the
# paper's --quick study, into OUT. Run it with two builds and compare the trees with
# scripts/golden_compare.py: a refactoring must leave every result file byte-identical.
#   bash scripts/golden.sh BUILD/wheelset OUT
set -euo pipefail
bin=$(readlink -f "$1"); out=$2
cd "$(dirname "$0")/.."
mkdir -p "$out"
q=(--quiet --no-progress)
for f in flange_contact_rk4 paper_v25_centred paper_v25_e02_beta45 paper_v25_e04_beta180; do
  "$bin" run "examples/$f.toml" --out "$out/run_$f" "${q[@]}"
done
for f in wear_paper_v25_e04_beta180 wear_paper_v25_e02_beta45 wear_measured_profile; do
  "$bin" wear "examples/$f.toml" --out "$out/wear_$f" "${q[@]}"
done
"$bin" stability examples/stability_paper_defaults.toml --speeds 5:300:12 --out "$out/stability_defaults" "${q[@]}"
"$bin" stability examples/stability_soft_suspension.toml --speeds 5:100:6 --nonlinear --out "$out/stability_soft" "${q[@]}"
"$bin" bifurcation examples/stability_soft_suspension.toml --speeds 53:55:1 --settle 2 --window 1 --out "$out/bifurcation_soft" "${q[@]}"
"$bin" map examples/stability_gpe_map.toml --speeds 20:240:4 --gpe "0 mm:1 mm:3" --beta "${GOLDEN_BETA:-45 deg}" -j 2 --settle 1 --window 1 --out "$out/map" "${q[@]}"
"$bin" analyze "$out/run_paper_v25_e02_beta45" --from 1 --out "$out/analyze" --quiet
"$bin" paper --quick -j 2 --out "$out/paper" --quiet --no-progress
