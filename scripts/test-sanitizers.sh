#!/usr/bin/env bash
# Builds the library, the CLI and the tests with AddressSanitizer and
# UndefinedBehaviorSanitizer in ${SAN_BUILD_DIR:-build-asan} and runs the whole test suite
# there, without the Python module (a sanitized module would need the sanitizer runtime
# preloaded into python3) and without the MPI front end (Open MPI's own allocations would be
# reported as leaks). Any sanitizer report aborts the test that triggered it, so ctest fails.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SAN_BUILD_DIR:-$root/build-asan}
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# -O1 -g1: half the compile time of -O2 -g (measured on src/input/scenario_file.cpp, 21.5 s ->
# 10.2 s of CPU), still line numbers in every sanitizer report, and -O1 is what ASan's
# documentation suggests for its speed.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DCMAKE_CXX_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="$san" -DWHEELSET_BUILD_PYTHON=OFF -DWHEELSET_WITH_MPI=OFF >/dev/null
cmake --build "$build" -j "$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Left out, because none of our instrumented code runs in them: the install check (it builds
# a consumer project), reference.selftest (the Python reference checked against itself), the
# report checks (Python and chromium reading the sanitized `paper --quick` output, which
# report.paper_quick has already produced under the sanitizers) and the architecture checks
# (scripts reading the sources). Also sweeps.interrupt.map: a map killed and resumed through
# the Python driver, 111 s under the sanitizers against 6 s without; the same interrupt and
# resume code runs instrumented in CliInterrupt.MapKeepsTheFinishedPoints (1.2 s).
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" \
      -E '^(install\.|reference\.selftest$|report\.(html|chromium|contact_table)$|architecture\.|sweeps\.interrupt\.map$)' "$@"
