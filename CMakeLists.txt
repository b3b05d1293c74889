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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

# The physics and numerics: everything but the command-line front end.
add_library(wheelset_core
  src/model/parameters.cpp
  src/model/wheel_profile.cpp
  src/model/wheelset_model.cpp
  src/io/units.cpp
  src/io/scenario.cpp
  src/io/atomic_file.cpp
  src/io/timeseries_writer.cpp
  src/io/summary_json.cpp
  src/analysis/simulation.cpp
)
add_library(wheelset::core ALIAS wheelset_core)
target_include_directories(wheelset_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(wheelset_core
  PUBLIC Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(wheelset_core PUBLIC WHEELSET_VERSION="${PROJECT_VERSION}")

add_executable(wheelset
  apps/main.cpp
  apps/progress_bar.cpp
  apps/interrupt.cpp
  apps/command_run.cpp)
target_link_libraries(wheelset PRIVATE wheelset_core CLI11::CLI11 nlohmann_json::nlohmann_json)

if(WHEELSET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WHEELSET_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WHEELSET_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# --- stability and nonlinear dynamics (issue: stability; MODEL.md section 10) ---
target_sources(wheelset_core PRIVATE
  src/analysis/linear_stability.cpp
  src/analysis/variational.cpp
  src/analysis/floquet.cpp
  src/analysis/shooting.cpp
  src/analysis/psd.cpp
  src/analysis/poincare.cpp
  src/analysis/attractor.cpp
  src/analysis/continuation.cpp
  src/analysis/speed_ramp.cpp
  src/analysis/stability_map.cpp
  src/analysis/bifurcation.cpp
  src/analysis/lyapunov.cpp
)
target_sources(wheelset PRIVATE
  apps/command_stability.cpp
  apps/command_bifurcation.cpp
  apps/command_map.cpp
  apps/command_analyze.cpp)

# --- wear (issue: circumferential wear; MODEL.md section 8) ---
target_sources(wheelset_core PRIVATE
  src/wear/segment_work.cpp
  src/wear/profile_analysis.cpp
  src/wear/initial_profile.cpp
  src/wear/wear_loop.cpp
  src/wear/checkpoint.cpp
  src/wear/wear_run.cpp
)
target_sources(wheelset PRIVATE apps/command_wear.cpp)

# --- figures and the paper's study (issue: figures; docs/figures.md) ---
target_sources(wheelset_core PRIVATE
  src/io/figure.cpp
  src/io/plot_dir.cpp
  src/io/report_html.cpp
  src/analysis/paper_study.cpp
)
target_sources(wheelset PRIVATE apps/command_plot.cpp apps/command_paper.cpp)

# --- version and packaging (issue: robustness and packaging) ---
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
target_compile_definitions(wheelset PRIVATE WHEELSET_GIT_REVISION="${WHEELSET_GIT_REVISION}")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
find_package(Threads REQUIRED)
target_link_libraries(wheelset_core PUBLIC Threads::Threads)
set_target_properties(wheelset_core PROPERTIES EXPORT_NAME core OUTPUT_NAME wheelset)
install(TARGETS wheelset_core EXPORT wheelsetTargets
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
