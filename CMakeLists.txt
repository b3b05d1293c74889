cmake_minimum_required(VERSION 3.25)
project(wheelset VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Dynamics and circumferential wear of a railway wheelset with eccentric wheels")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WHEELSET_BUILD_TESTS "Build the test suite" ON)
option(WHEELSET_BUILD_BENCH "Build the benchmarks" OFF)
option(WHEELSET_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(WHEELSET_BUILD_PYTHON "Build the Python module (pybind11, for /usr/bin/python3) if its packages are found" ON)
option(WHEELSET_WITH_MPI "Spread the sweeps over MPI ranks under mpirun if Open MPI (libopenmpi-dev) is found" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Threads REQUIRED)
# Google Highway (libhwy-dev, headers only): the SIMD lanes of the stability map
find_package(PkgConfig REQUIRED)
pkg_check_modules(hwy REQUIRED libhwy)

# The Python module (python/, docs/python.md): built when its Debian packages are found.
if(WHEELSET_BUILD_PYTHON)
  include(cmake/FindWheelsetPython.cmake)
endif()

# The library is a stack of layers (docs/architecture.md). Each layer is a target that
# links only the layers below it, and cmake/LayerCheck.cmake refuses, at configure time,
# any #include that runs from a layer to one above it.
include(cmake/LayerCheck.cmake)
set(WHEELSET_LAYERS units io geometry model integrate analysis lanes sweeps wear config input results figures study)
wheelset_check_layers("${WHEELSET_LAYERS}" "${PROJECT_SOURCE_DIR}")

function(wheelset_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(L_SOURCES)
    add_library(wheelset_${name} STATIC ${L_SOURCES})
    target_link_libraries(wheelset_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
    target_include_directories(wheelset_${name} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:include>)
    target_compile_definitions(wheelset_${name} PUBLIC WHEELSET_VERSION="${PROJECT_VERSION}")
    # the Python module links the layers into a shared object
    if(WHEELSET_PYTHON_FOUND)
      set_target_properties(wheelset_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endif()
  else()
    add_library(wheelset_${name} INTERFACE)
    target_link_libraries(wheelset_${name} INTERFACE ${L_PUBLIC})
    target_include_directories(wheelset_${name} INTERFACE
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:include>)
  endif()
  set_target_properties(wheelset_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(wheelset::${name} ALIAS wheelset_${name})
endfunction()

# parameters, profiles, contact mechanics, equations of motion, Jacobian
# physical quantities as users write them ("0.2 mm", "45 deg"): a base utility of every layer
wheelset_layer(units SOURCES src/units/units.cpp)
# the text of values: number format, enum names, CSV, JSON, atomic files, the background writer
wheelset_layer(io
  SOURCES src/io/atomic_file.cpp src/io/number_format.cpp src/io/csv.cpp src/io/background_csv_writer.cpp
          src/io/json_file.cpp src/io/text_file.cpp
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
# wheel and rail profiles, rigid contact tables, equivalent conicity (docs/model.md §21)
wheelset_layer(geometry
  SOURCES src/geometry/profile.cpp src/geometry/builtin_profiles.cpp src/geometry/profile_file.cpp
          src/geometry/contact_search.cpp src/geometry/contact_outline.cpp src/geometry/hertz.cpp src/geometry/kalker_table.cpp src/geometry/conicity.cpp
          src/geometry/contact_table_csv.cpp
  PUBLIC wheelset_units wheelset_io Eigen3::Eigen)
wheelset_layer(model
  SOURCES src/model/parameters.cpp src/model/wheel_profile.cpp src/model/wheelset_model.cpp
          src/model/contact_settings.cpp src/model/track/parameters.cpp
          src/model/lift_times.cpp src/model/wheel_angle.cpp src/model/contact_table_lookup.cpp
          src/model/profile_jacobian.cpp src/model/vehicle/vehicle_model.cpp
          src/model/irregularity/spectra.cpp src/model/irregularity/track_irregularity.cpp
          src/model/irregularity/measured_track.cpp src/model/contact/fastsim_strips.cpp
  PUBLIC wheelset_units wheelset_io wheelset_geometry Eigen3::Eigen)
# FASTSIM's strips in SIMD vectors, as the lanes below: one copy per Highway target, no FMA
# contraction, so that each strip rounds as the scalar loop does (model/contact/fastsim.hpp).
set_source_files_properties(src/model/contact/fastsim_strips.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off"
  INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}")
# steppers, error control, dense output, event location; know nothing of the model
wheelset_layer(integrate PUBLIC Eigen3::Eigen)
# one run and its analyses: time-domain runs, linear and nonlinear stability, signal analysis
wheelset_layer(analysis
  SOURCES
    src/analysis/simulation.cpp src/analysis/linear_stability.cpp src/analysis/variational.cpp
    src/analysis/vehicle_stability.cpp src/analysis/vehicle_simulation.cpp src/analysis/vehicle_attractor.cpp
    src/analysis/vehicle_bifurcation.cpp src/analysis/vehicle_bifurcation_diagram.cpp
    src/analysis/floquet.cpp src/analysis/shooting.cpp src/analysis/psd.cpp src/analysis/irregularity_psd.cpp src/analysis/track_statistics.cpp
    src/analysis/poincare.cpp src/analysis/attractor.cpp src/analysis/continuation.cpp
    src/analysis/speed_ramp.cpp src/analysis/bifurcation.cpp src/analysis/vertical_modes.cpp src/analysis/vertical_response.cpp
    src/analysis/lyapunov.cpp src/analysis/creep_curve.cpp src/analysis/nonlinear_critical_speed.cpp
    src/analysis/early_decision.cpp
  PUBLIC wheelset_model wheelset_integrate Threads::Threads)
# the ensemble engine: attractor and time-domain runs in SIMD lanes, one run per lane
wheelset_layer(lanes
  SOURCES src/lanes/lane_step.cpp src/lanes/attractor_lanes.cpp src/lanes/simulation_lanes.cpp src/lanes/work_lanes.cpp src/lanes/vehicle_lanes.cpp
          src/lanes/variational_batcher.cpp
  PUBLIC wheelset_analysis)
# The SIMD lanes (docs/performance.md): Highway re-includes lane_step.cpp once per target
# (from the source root), and no multiply-add may be contracted into an FMA there, so that
# a lane rounds as the scalar path does. Highway's headers only: lane_step.cpp picks the
# target itself, so nothing links libhwy.so (whose initialiser valgrind cannot run).
# -Wno-psabi: the physics templates take the lanes' vectors by value and are compiled
# without the target's instruction set (analysis/lane_vector-inl.hpp); GCC notes that such
# a function's calling convention changed in GCC 4.6, which does not matter for functions
# that are always inlined. -fno-ipa-sra: a lambda of those templates that IPA-SRA clones
# (the normal load's) is inlined into the target's code without its operators, which then
# stay calls; objdump -dr of the object shows only calls to sin and refresh when all is inlined
# (the test architecture.lane_calls checks it).
# -fno-tree-loop-distribute-patterns: the lanes' vectors are copied element by element
# (lanes/lane_vector-inl.hpp), and that loop must not become a block copy (rep movsq) again;
# on the track model's 22 states it is 7 % of a map's CPU time.
# All three are GCC's: clang (the fuzz build) has no IPA-SRA and refuses the options.
set_source_files_properties(src/lanes/lane_step.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;$<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>;$<$<CXX_COMPILER_ID:GNU>:-fno-ipa-sra>;$<$<CXX_COMPILER_ID:GNU>:-fno-tree-loop-distribute-patterns>"
  INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}")
# the sweeps over many runs: stability map and its refinement, GPE tolerance, Monte Carlo,
# parameter study, the point pool they share
wheelset_layer(sweeps
  SOURCES src/sweeps/stability_map.cpp src/sweeps/map_refinement.cpp src/sweeps/gpe_tolerance.cpp
          src/sweeps/predicted_phase_limit.cpp src/sweeps/guided_phase_limit.cpp src/sweeps/fleet.cpp
          src/sweeps/monte_carlo.cpp src/sweeps/parameter_study.cpp src/sweeps/point_searches_in_lanes.cpp
          src/sweeps/vehicle_points.cpp src/sweeps/vehicle_tolerance.cpp
          src/sweeps/track_realisations.cpp
  PUBLIC wheelset_lanes)
# frictional work per segment, worn profiles, the wear-dynamics loop
wheelset_layer(wear
  SOURCES src/wear/segment_work.cpp src/wear/profile_analysis.cpp src/wear/initial_profile.cpp
          src/wear/wear_loop.cpp src/wear/oor_growth.cpp src/wear/wear_end.cpp src/wear/growth_analysis.cpp
          src/wear/contact_filter.cpp src/wear/reprofiling.cpp src/wear/life_map.cpp
          src/wear/periodic_start.cpp src/wear/vehicle_segment_work.cpp src/wear/vehicle_wear.cpp
          src/wear/life_lanes.cpp
  PUBLIC wheelset_sweeps)
# the scenario and settings types, defaults, validation (no file format)
wheelset_layer(config SOURCES src/config/scenario.cpp PUBLIC wheelset_wear)
# scenario files (TOML), unit strings, measured profiles into config
wheelset_layer(input
  SOURCES src/input/scenario_schema.cpp src/input/scenario_keys.cpp src/input/scenario_keys_model.cpp src/input/scenario_keys_wear.cpp src/input/scenario_keys_geometry.cpp src/input/scenario_keys_track.cpp src/input/scenario_contact_table.cpp src/input/scenario_file.cpp src/input/profile_text.cpp src/input/creep_sweep_text.cpp src/input/range_text.cpp src/input/fleet_table.cpp src/input/scenario_keys_vehicle.cpp
  PUBLIC wheelset_config PRIVATE tomlplusplus::tomlplusplus)
# every result file: writers, readers, checkpoints
wheelset_layer(results
  SOURCES src/results/parameters_json.cpp src/results/timeseries_csv.cpp src/results/irregularity_csv.cpp src/results/irregularity_psd_csv.cpp
          src/results/track_statistics_json.cpp src/results/track_realisations_json.cpp
          src/results/summary_json.cpp src/results/vehicle_run.cpp src/results/vehicle_track_statistics.cpp src/results/vehicle_tolerance_csv.cpp src/results/vehicle_tolerance_summary.cpp src/results/vehicle_bifurcation_csv.cpp src/results/vehicle_wear_csv.cpp src/results/stability_summary_json.cpp src/results/wear_checkpoint.cpp src/results/vehicle_wear_checkpoint.cpp src/results/wear_csv.cpp
          src/results/growth_csv.cpp src/results/reprofiling_csv.cpp src/results/life_csv.cpp
          src/results/map_csv.cpp src/results/vertical_response_csv.cpp src/results/branch_csv.cpp src/results/bifurcation_csv.cpp src/results/poincare_csv.cpp
          src/results/creep_curve_csv.cpp src/results/creep_json.cpp src/results/eigen_csv.cpp src/results/floquet_csv.cpp src/results/parameter_study_csv.cpp src/results/sweep_summary_json.cpp src/results/analysis_csv.cpp
          src/results/scenario_toml.cpp src/results/scenario_keys_markdown.cpp src/results/wear_summary_json.cpp src/results/tolerance_csv.cpp
          src/results/monte_carlo_csv.cpp src/results/sweep_checkpoint.cpp src/results/table.cpp
          src/results/geometry_csv.cpp src/results/geometry_summary_json.cpp src/results/fleet_csv.cpp
  PUBLIC wheelset_input nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus)
# gnuplot figures and the HTML report, from result files
wheelset_layer(figures
  SOURCES src/figures/figure.cpp src/figures/manifest.cpp src/figures/plot_common.cpp src/figures/plot_dir.cpp
          src/figures/plot_run.cpp src/figures/plot_stability.cpp src/figures/plot_bifurcation.cpp src/figures/plot_vehicle_bifurcation.cpp
          src/figures/plot_map.cpp src/figures/plot_wear.cpp src/figures/plot_tolerance.cpp src/figures/plot_creep.cpp src/figures/plot_geometry.cpp
          src/figures/plot_life.cpp src/figures/report_html.cpp
          src/figures/report_summary.cpp src/figures/report_contact_table.cpp src/figures/report_beyond.cpp
          src/figures/fleet_report.cpp
  PUBLIC wheelset_results PRIVATE nlohmann_json::nlohmann_json)
# jobs that write result directories: the run's timeseries, the wear run with checkpoints,
# where a sweep's points run
wheelset_layer(study
  SOURCES src/study/wear_run.cpp src/study/wear_run_memory.cpp src/study/point_distributor.cpp src/study/timeseries_run.cpp src/study/vehicle_run.cpp src/study/vehicle_wear_run.cpp src/study/fleet_rows.cpp src/study/fleet_life.cpp src/study/sweep_track.cpp
  PUBLIC wheelset_figures PRIVATE nlohmann_json::nlohmann_json)

# The whole library, for front ends, tests and find_package(wheelset) consumers.
add_library(wheelset_core INTERFACE)
target_link_libraries(wheelset_core INTERFACE wheelset_study)
set_target_properties(wheelset_core PROPERTIES EXPORT_NAME core)
add_library(wheelset::core ALIAS wheelset_core)

# The paper's study (`wheelset paper`): a front end over the library, one file per stage;
# not part of the installed library.
add_library(wheelset_paper STATIC
  paper/paper_study.cpp paper/common.cpp paper/linear_stability.cpp paper/contact_laws.cpp paper/fig5_map.cpp
  paper/fig6_bifurcation.cpp paper/fig7_psd.cpp paper/wear_scenario.cpp
  paper/fig8_work.cpp paper/fig9_wear.cpp paper/tolerance.cpp paper/contact_table.cpp
  paper/track_model.cpp paper/track_tolerance.cpp paper/track_figures.cpp paper/claims.cpp paper/figures.cpp
  paper/real_profiles.cpp paper/irregular_track.cpp paper/car.cpp)
target_link_libraries(wheelset_paper PUBLIC wheelset_core PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(wheelset_paper PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The command line: one front end over the library.
add_executable(wheelset
  apps/main.cpp apps/progress_bar.cpp apps/interrupt.cpp apps/ignored_keys.cpp
  apps/command_run.cpp apps/command_wear.cpp
  apps/command_stability.cpp apps/command_bifurcation.cpp apps/command_map.cpp apps/command_tolerance.cpp apps/vehicle_tolerance_run.cpp apps/vehicle_bifurcation_run.cpp apps/vehicle_wear_run.cpp apps/command_fleet.cpp apps/sweep_runs.cpp
  apps/command_analyze.cpp apps/command_plot.cpp apps/command_paper.cpp apps/command_creep.cpp apps/command_life.cpp apps/command_keys.cpp
  apps/command_geometry.cpp)
target_link_libraries(wheelset PRIVATE wheelset_core wheelset_paper CLI11::CLI11 nlohmann_json::nlohmann_json)
# Compiled in batches of 8 files (a unity build): Debian's CLI11 (2.1) is header only and
# compiles its whole implementation into every file that includes it, which made the front
# end's 22 files a ninth of the build's CPU time. Names at file scope must therefore be
# unique across apps/.
set_target_properties(wheelset PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)

# The MPI front end (mpi/, docs/scaling.md): linked into `wheelset`, which starts MPI only
# when mpirun launched it.
if(WHEELSET_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not Open MPI's deprecated C++ bindings
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    add_library(wheelset_mpi STATIC mpi/mpi_distributor.cpp)
    target_link_libraries(wheelset_mpi PUBLIC wheelset_study MPI::MPI_CXX Threads::Threads)
    target_include_directories(wheelset_mpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/mpi)
    target_link_libraries(wheelset PRIVATE wheelset_mpi)
    target_compile_definitions(wheelset PRIVATE WHEELSET_WITH_MPI)
    message(STATUS "wheelset: MPI front end on (${MPI_CXX_LIBRARIES})")
  else()
    message(STATUS "wheelset: MPI not found (libopenmpi-dev); sweeps run on threads only")
  endif()
endif()

if(WHEELSET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WHEELSET_PYTHON_FOUND)
  add_subdirectory(python)
endif()
if(WHEELSET_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WHEELSET_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Version and packaging.
# git revision at configure time, shown by `wheelset --version`
set(WHEELSET_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=12 HEAD
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE _rev
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _rev)
    set(WHEELSET_GIT_REVISION "${_rev}")
  endif()
endif()
# on main.cpp alone, which prints it: the other files keep their compile line across commits
set_source_files_properties(apps/main.cpp PROPERTIES COMPILE_DEFINITIONS WHEELSET_GIT_REVISION="${WHEELSET_GIT_REVISION}")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS wheelset_core wheelset_units wheelset_io wheelset_geometry wheelset_model wheelset_integrate
                wheelset_analysis wheelset_lanes wheelset_sweeps wheelset_wear
                wheelset_config wheelset_input wheelset_results wheelset_figures wheelset_study
        EXPORT wheelsetTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/wheelset DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS wheelset RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES docs/wheelset.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(EXPORT wheelsetTargets NAMESPACE wheelset:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheelset)
configure_package_config_file(cmake/wheelsetConfig.cmake.in
  "${PROJECT_BINARY_DIR}/wheelsetConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheelset)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/wheelsetConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/wheelsetConfig.cmake" "${PROJECT_BINARY_DIR}/wheelsetConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheelset)
