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
# The SIMD lanes are compiled for Highway's widest targets (AVX-512, AVX2) and its portable
# baseline only: SSE4 and SSSE3 lie between them in width and run the same code, and each
# target is a full compile of the lanes' kernels (lane_step.cpp took 65 s of CPU under the
# sanitizers for five targets). The test stage builds and checks all five.
hwy="-DHWY_DISABLED_TARGETS=6144"  # HWY_SSE4 | HWY_SSSE3 (hwy/detect_targets.h: 1 << 11, 1 << 12)
# -O1 -g1: half the compile time of -O2 -g (measured on src/input/scenario_file.cpp, 21.5 s ->
# 10.2 s of CPU), still line numbers in every sanitizer report, and -O1 is what ASan's
# documentation suggests for its speed.
# clang++ (Debian's clang, as the fuzz build): under the sanitizers it compiles our heaviest
# files in a third to a half of g++'s time (the lanes' kernels 81 -> 22 s, test_vertical.cpp
# 79 -> 43 s of CPU), and the suite then runs under a second compiler, whose checks differ
# from g++'s: the test stage is built with g++.
# -DWHEELSET_BUILD_FUZZ=ON: the same build holds the libFuzzer targets, which scripts/fuzz.sh
# then runs from here (FUZZ_BUILD_DIR) instead of compiling the library a third time.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$san $hwy" -DCMAKE_EXE_LINKER_FLAGS="$san" -DWHEELSET_BUILD_PYTHON=OFF -DWHEELSET_WITH_MPI=OFF \
      -DWHEELSET_BUILD_FUZZ=ON >/dev/null
cmake --build "$build" -j "$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Left out, because none of our instrumented code runs in them: the install check (it builds
# a consumer project), reference.selftest (the Python reference checked against itself), the
# report checks (Python and chromium reading the sanitized `paper --quick` output, which
# report.paper_quick has already produced under the sanitizers) and the architecture checks
# (scripts reading the sources).
# Left out because a lighter test runs the same code instrumented (each is 5-20 times slower
# under the sanitizers; CPU seconds measured in the sanitizer stage of `.ci/run` on 902d4c4):
# - sweeps.interrupt.map (111 s; 6 s without): a map killed and resumed through the Python
#   driver; the same interrupt and resume code runs in CliInterrupt.MapKeepsTheFinishedPoints.
# - ProfileEquations.KlingelWavelengthOnS1002UIC60 (130 s): a long run of the table's
#   right-hand side, which the other ProfileEquations tests and reference.profile_eom run.
# - VehicleTolerance.RandomWheelsWithinTheToleranceAreAdmissible (81 s): the vehicle search
#   runs in the other VehicleTolerance tests, the draws in MonteCarlo.*.
# - WearResume.SigkillAtChosenWearStepsThenResumeGivesIdenticalFiles (63 s): the kill and
#   resume code of SigkillAcrossReprofilingsThenResumeGivesIdenticalFiles (15 s).
# - sweeps.scalar.fleet_surface (62 s): lanes against the scalar path on the tolerance
#   machinery, which sweeps.scalar.tolerance and FleetCli.SurfaceFilesAreTheToleranceOfTheGrid run.
# - sweeps.resume.fleet (55 s): the fleet's resume, which sweeps.resume.fleet_life runs (11 s).
# - Fleet.KnownPhaseNeverLessAdmissible (57 s) and Fleet.LiftRegimeVerdictsEqualExactRuns
#   (39 s): the decision code of Fleet.PhaseDependentRegimeVerdictsEqualExactRuns (26 s).
# - FleetRadii.VerdictsEqualExactRunsWithSpreadRadii (68 s, 2bdaba6): the fleet's grouping by
#   radii, which FleetRadii.LifeIsTheWearRunOfTheRowsRadii (15 s) runs with the same decision code.
# - WearGrowth.EggCaseOorRunsAwayAfterItsSteadyGrowth (37 s): a long wear run, whose loop
#   WearResume.SigkillAcrossReprofilingsThenResumeGivesIdenticalFiles and
#   CliInterrupt.WearKeepsTheFinishedStepsAndResumesToTheSameFiles run.
# - Fleet.VerdictsDoNotDependOnThreads (26 s) and FleetCli.OneAndTwoThreadsGiveTheSameFile (25 s):
#   thread-count independence, which the sanitizers do not check; the point pool on two threads
#   runs instrumented in GpeToleranceInLanes.EqualsTheScalarPathOnAnyThreadCount and
#   IrregularityRealisations.ToleranceAndMonteCarloDoNotDependOnThreads.
# - FleetRealisations.VerdictsEqualExactRunsNearTheMargin (92 s, d69a7df): the fleet on track
#   realisations, whose code FleetCli.IrregularTrackRunsOnTheToleranceRealisation (20 s) and
#   IrregularityRealisations.ToleranceAndMonteCarloDoNotDependOnThreads run.
# - TablePatch.KlingelWavelengthOnEachContactsPatch (65 s, 73f22f3): a long run on the table's
#   patch, whose right-hand side the other TablePatch tests and reference.profile_eom run.
# - VehicleTrackRealisations.SweepsWithoutRealisationsAreSweepsOnOne (71 s, 73f22f3): the CLI's
#   map, tolerance and Monte Carlo of a bogie with and without realisations; the vehicle's point
#   on realisations runs instrumented in the other VehicleTrackRealisations tests.
# - sweeps.scalar.tolerance_car (43.6 s, 68e9b18): the car's whole tolerance search in the lanes
#   and with --scalar, byte for byte: the paths' equality, which the sanitizers do not check; the
#   vehicle's lane kernels run instrumented in test_vehicle_lanes, the search's queue in
#   sweeps.scalar.map_car and sweeps.scalar.monte_carlo_car.
# Every one of them runs in the test stage without the sanitizers.
skip='install\.|reference\.selftest$|report\.(html|chromium|contact_table)$|architecture\.'
skip+='|sweeps\.interrupt\.map$|ProfileEquations\.KlingelWavelengthOnS1002UIC60$'
skip+='|VehicleTolerance\.RandomWheelsWithinTheToleranceAreAdmissible$'
skip+='|WearResume\.SigkillAtChosenWearStepsThenResumeGivesIdenticalFiles$'
skip+='|sweeps\.scalar\.fleet_surface$|sweeps\.resume\.fleet$'
skip+='|Fleet\.KnownPhaseNeverLessAdmissible$|Fleet\.LiftRegimeVerdictsEqualExactRuns$'
skip+='|FleetRadii\.VerdictsEqualExactRunsWithSpreadRadii$|WearGrowth\.EggCaseOorRunsAwayAfterItsSteadyGrowth$'
skip+='|Fleet\.VerdictsDoNotDependOnThreads$|FleetCli\.OneAndTwoThreadsGiveTheSameFile$'
skip+='|FleetRealisations\.VerdictsEqualExactRunsNearTheMargin$'
skip+='|TablePatch\.KlingelWavelengthOnEachContactsPatch$|VehicleTrackRealisations\.SweepsWithoutRealisationsAreSweepsOnOne$'
skip+='|sweeps\.scalar\.tolerance_car$'
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -E "^($skip)" "$@"
