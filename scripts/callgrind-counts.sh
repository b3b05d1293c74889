#!/usr/bin/env bash
# Instruction counts (valgrind --tool=callgrind, total Ir) of fixed workloads, for comparing
# two builds independently of machine load: a dopri5 run with GPE, a fixed-step RK4 run
# through flange contact, and a short wear run.
#   bash scripts/callgrind-counts.sh BUILD/wheelset
set -euo pipefail
bin=$(readlink -f "$1")
cd "$(dirname "$0")/.."
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
count() {
  local name=$1; shift
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.out" "$bin" "$@" >/dev/null 2>"$tmp/err"
  local ir
  ir=$(grep -E "^(summary|totals):" "$tmp/cg.out" | head -1 | awk '{print $2}')
  printf "%-28s %15s Ir\n" "$name" "$ir"
}
# the integration alone (one output row per second): no formatting cost in the count
cat > "$tmp/compute.toml" <<'TOML'
[parameters]
e_L = "0.2 mm"
e_R = "0.2 mm"
beta = "45 deg"
[run]
speed = "25 m/s"
duration = "20 s"
[initial]
y = "1 mm"
[integrator]
method = "dopri5"
rtol = 1e-9
[output]
interval = "1 s"
TOML
count run_dopri5_compute_only run "$tmp/compute.toml" --out "$tmp/d" --quiet --no-progress
count run_dopri5_gpe run examples/paper_v25_e02_beta45.toml --out "$tmp/a" --quiet --no-progress
count run_rk4_flange run examples/flange_contact_rk4.toml --out "$tmp/b" --quiet --no-progress
cat > "$tmp/wear.toml" <<'TOML'
[parameters]
e_L = "0.4 mm"
e_R = "0.4 mm"
beta = "180 deg"
[integrator]
method = "dopri5"
rtol = 1e-9
atol = 1e-13
[wear]
distance = "2000 km"
TOML
count wear_2000km wear "$tmp/wear.toml" --out "$tmp/c" --quiet --no-progress
