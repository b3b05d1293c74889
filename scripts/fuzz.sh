#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan on the whole library, libFuzzer's
# coverage on the readers) in ${FUZZ_BUILD_DIR:-build-fuzz}, or uses that directory as it
# is if it was configured with -DWHEELSET_BUILD_FUZZ=ON (CI's sanitizer build is), and runs
# each for ${FUZZ_RUNS:-400000} inputs (at most ${FUZZ_SECONDS:-300} s), seeded from examples/ and tests/, with the random seed
# ${FUZZ_SEED:-1}: the same commit tries the same inputs on every run, so a red fuzz stage
# is reproducible and belongs to the commit that brought it, not to chance. To explore
# new inputs, give another seed (FUZZ_SEED=0: libFuzzer picks one) and more runs. -reload=0:
# the corpus is not re-read from disk on a timer, which made two runs of a seed differ.
# The Python module and the MPI front end are not built there. Exits non-zero on any crash,
# leak, sanitizer report or timeout.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${FUZZ_SECONDS:-300}
runs=${FUZZ_RUNS:-400000}
seed=${FUZZ_SEED:-1}
if grep -qs '^WHEELSET_BUILD_FUZZ:BOOL=ON' "$build/CMakeCache.txt"; then
  # a build that already holds the fuzz targets (CI's sanitizer build, scripts/test-sanitizers.sh):
  # used as it is configured, so that the library is not compiled a third time
  :
else
  # The sanitizers everywhere; tests/fuzz/CMakeLists.txt adds libFuzzer's coverage to the readers.
  # -O1 -g1 as the sanitizer build (scripts/test-sanitizers.sh): half the compile time, line
  # numbers still in every report.
  san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
        -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$san" -DWHEELSET_BUILD_TESTS=OFF \
        -DWHEELSET_BUILD_FUZZ=ON -DWHEELSET_BUILD_PYTHON=OFF -DWHEELSET_WITH_MPI=OFF >/dev/null
fi
cmake --build "$build" --target fuzz_targets
status=0
for target in $(cat "$build/tests/fuzz/targets.txt"); do
  corpus=$(mktemp -d)
  seeds="$root/tests/fuzz/seeds/$target"
  [ -d "$seeds" ] && cp "$seeds"/* "$corpus"/ 2>/dev/null || true
  case $target in
    fuzz_scenario) cp "$root"/examples/*.toml "$root"/tests/scenarios/*.toml "$corpus"/ ;;
    fuzz_profile_csv) cp "$root"/examples/*.csv "$corpus"/ ;;
  esac
  echo "fuzz: $target, $runs inputs from seed $seed, at most ${seconds} s ($(ls "$corpus" | wc -l) seeds)"
  if ! "$build/tests/fuzz/$target" -seed="$seed" -runs="$runs" -reload=0 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -print_final_stats=1 "$corpus" > "$build/$target.log" 2>&1; then
    echo "fuzz: $target FAILED"; tail -40 "$build/$target.log"; status=1
  else
    grep -E "stat::number_of_executed_units|Done" "$build/$target.log" | tr '\n' ' '; echo
  fi
  rm -rf "$corpus"
done
exit $status
