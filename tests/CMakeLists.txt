find_package(GTest REQUIRED)
include(GoogleTest)

# The source tree and this build's CLI, for the tests that read examples or run the CLI, in
# a generated header rather than on every test's compile line: only the files that include
# it differ between two checkouts, so ccache serves the rest of a new worktree's test build.
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/include/wheelset_test_paths.hpp"
     CONTENT "#pragma once\n#define WHEELSET_SOURCE_DIR \"${PROJECT_SOURCE_DIR}\"\n#define WHEELSET_BINARY \"$<TARGET_FILE:wheelset>\"\n")

# One GoogleTest executable per concern; each test case is registered with CTest.
function(wheelset_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wheelset_core GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include)
  add_dependencies(${name} wheelset)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# --- unit tests, by layer (docs/architecture.md) ---
# geometry: profiles, contact tables, equivalent conicity
wheelset_add_gtest(test_geometry unit/test_geometry.cpp unit/test_geometry_benchmark.cpp unit/test_geometry_cli.cpp)
# model
wheelset_add_gtest(test_contact unit/test_creep_force.cpp unit/test_flange_force.cpp unit/test_unbalance.cpp
  unit/test_kalker_table.cpp unit/test_kalker_linear.cpp unit/test_shen_hedrick_elkins.cpp
  unit/test_fastsim.cpp unit/test_polach.cpp)
wheelset_add_gtest(test_model unit/test_equations_of_motion.cpp unit/test_wheel_profile.cpp unit/test_wheel_angle.cpp unit/test_lift_times.cpp
  unit/test_contact_model.cpp)
# track irregularities: spectra, realisations, measured tracks, the response (docs/model.md §28)
wheelset_add_gtest(test_irregularity unit/test_irregularity_spectra.cpp unit/test_irregularity_response.cpp
                   unit/test_irregularity_runs.cpp unit/test_irregularity_realisations.cpp
                   unit/test_irregularity_lanes.cpp unit/test_irregularity_psd.cpp
                   unit/test_irregularity_flange.cpp unit/test_simulation_lanes.cpp)
target_link_libraries(test_irregularity PRIVATE nlohmann_json::nlohmann_json)
# the equations of motion on a contact table (docs/model.md §27): links only the layers it
# tests (analysis and below), so that it builds without the front ends
add_executable(test_profile_equations unit/test_profile_equations.cpp unit/test_table_patch.cpp)
target_link_libraries(test_profile_equations PRIVATE wheelset_analysis GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_profile_equations DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# the contact table on an irregular track (docs/model.md §28.5): the cone's limit, the linear
# response on S1002 / UIC60, the sweeps on N realisations
wheelset_add_gtest(test_profile_irregularity unit/test_profile_irregularity.cpp)
# [model] geometry = "profiles" where the scenario is read, the lookup on the table, symmetry
wheelset_add_gtest(test_profile_scenario unit/test_profile_scenario.cpp unit/test_contact_table_file.cpp)
# the track variant of the vertical model, against tests/reference/vertical_ref.py
wheelset_add_gtest(test_vertical unit/test_vertical.cpp)
target_link_libraries(test_vertical PRIVATE nlohmann_json::nlohmann_json)
# the bogie and the car (docs/model.md §29): limits, symmetry, kinematics, the SciPy reference
wheelset_add_gtest(test_vehicle unit/test_vehicle_model.cpp unit/test_vehicle_contact_table.cpp unit/test_vehicle_sweeps.cpp
                   unit/test_vehicle_irregularity.cpp unit/test_vehicle_bifurcation.cpp unit/test_vehicle_dytsi_creep.cpp
                   unit/test_vehicle_bifurcation_figure.cpp unit/test_vehicle_wear.cpp unit/test_vehicle_life.cpp)
wheelset_add_gtest(test_vehicle_track_realisations unit/test_vehicle_track_realisations.cpp)
# the bogie and the car on the track model (docs/model.md §29.16)
wheelset_add_gtest(test_vehicle_track_model unit/test_vehicle_track.cpp)
# checkpoint and --resume of a vehicle's wear run (docs/wear.md §5)
wheelset_add_gtest(test_vehicle_wear_resume unit/test_vehicle_wear_resume.cpp)
target_link_libraries(test_vehicle_track_model PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(test_vehicle PRIVATE nlohmann_json::nlohmann_json)
# the map, the tolerance and the unloading criterion on the track model
wheelset_add_gtest(test_track_map unit/test_track_map.cpp)
target_link_libraries(test_track_map PRIVATE nlohmann_json::nlohmann_json)
# integrate
wheelset_add_gtest(test_integrate unit/test_integrators.cpp unit/test_dispatch.cpp unit/test_breakpoints.cpp
                   unit/test_step_size_factor.cpp)
# analysis
wheelset_add_gtest(test_stability unit/test_stability_jacobian.cpp unit/test_stability_linear.cpp
  unit/test_stability_floquet.cpp unit/test_stability_nonlinear.cpp unit/test_stability_lyapunov.cpp
  unit/test_stability_map_lift.cpp)
wheelset_add_gtest(test_early_decision unit/test_early_decision.cpp)
wheelset_add_gtest(test_map_refinement unit/test_map_refinement.cpp)
wheelset_add_gtest(test_attractor_lanes unit/test_attractor_lanes.cpp)
# measured wheels' constant radius difference (docs/model.md §1.1): offset, mirror, lanes, profiles
wheelset_add_gtest(test_radius_difference unit/test_radius_difference.cpp unit/test_steady_state.cpp)
wheelset_add_gtest(test_psd unit/test_psd.cpp)
wheelset_add_gtest(test_enum_names unit/test_enum_names.cpp)
wheelset_add_gtest(test_safety_envelope unit/test_safety_envelope.cpp)
wheelset_add_gtest(test_gpe_tolerance unit/test_gpe_tolerance.cpp unit/test_predicted_phase_limit.cpp
                   unit/test_guided_phase_limit.cpp)
wheelset_add_gtest(test_sweep_lanes unit/test_sweep_lanes.cpp)
wheelset_add_gtest(test_track_lanes unit/test_track_lanes.cpp)
# the frictional work on worn wheels in the SIMD lanes, and the life map through them
wheelset_add_gtest(test_work_lanes unit/test_work_lanes.cpp)
# the profiles' contact table in the SIMD lanes against the scalar path (docs/model.md §27)
wheelset_add_gtest(test_table_lanes unit/test_table_lanes.cpp)
# the track model on the contact table in the SIMD lanes against the scalar path (docs/model.md §27.10)
wheelset_add_gtest(test_table_track_lanes unit/test_table_track_lanes.cpp)
# the bogie and the car in the SIMD lanes against the scalar path (docs/model.md §29.9)
wheelset_add_gtest(test_vehicle_lanes unit/test_vehicle_lanes.cpp)
# the variational equations of shooting and continuation in the SIMD lanes (bitwise)
wheelset_add_gtest(test_variational_lanes unit/test_variational_lanes.cpp)
# a fleet's table through the tolerance (docs/model.md §30)
wheelset_add_gtest(test_fleet unit/test_fleet_table.cpp unit/test_fleet.cpp unit/test_fleet_cli.cpp
                   unit/test_fleet_radii.cpp unit/test_fleet_realisations.cpp)
wheelset_add_gtest(test_creep_curve unit/test_creep_curve.cpp)
# wear (and the wear run of the study layer, killed and resumed)
wheelset_add_gtest(test_wear unit/test_wear_profile.cpp unit/test_wear_work.cpp unit/test_wear_loop.cpp
                   unit/test_wear_limits.cpp unit/test_wear_growth.cpp unit/test_wear_contact_filter.cpp
                   unit/test_wear_reprofiling.cpp unit/test_wear_newton_start.cpp)
wheelset_add_gtest(test_wear_resume unit/test_wear_resume.cpp)
# config and input: units, scenario files
wheelset_add_gtest(test_io unit/test_units.cpp unit/test_scenario.cpp unit/test_scenario_schema.cpp
                   unit/test_scenario_unbalance.cpp)
# results: number format, CSV reader, one round trip per file kind
wheelset_add_gtest(test_results unit/test_results.cpp unit/test_result_tables.cpp unit/test_csv_writer.cpp unit/test_number_format.cpp unit/test_results_scenario.cpp unit/test_results_tolerance.cpp)
# study: the sweeps' records, checkpoint and runner
wheelset_add_gtest(test_sweep_run unit/test_sweep_run.cpp unit/test_parameter_study.cpp)
# front end: the command line, its exit codes and signals
wheelset_add_gtest(test_cli unit/test_cli.cpp)
wheelset_add_gtest(test_timeseries_run unit/test_timeseries_run.cpp)
wheelset_add_gtest(test_cli_interrupt unit/test_cli_interrupt.cpp)
target_link_libraries(test_cli_interrupt PRIVATE nlohmann_json::nlohmann_json)

# These executables compile in batches of up to four files (CMake's unity build): a batch
# parses GoogleTest, Eigen and the library's headers once, about half the CPU of compiling
# its files one by one. A file-scope name must then be unique within its executable.
set_target_properties(test_geometry test_model test_profile_scenario test_vehicle test_integrate test_stability
                      test_radius_difference test_io test_results test_sweep_run
                      PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)

# --- independent SciPy reference (tests/reference) ---
# Its own self-test, then the C++ tool
# against it on four scenarios (the last with the Hertz patch), to 1e-6 relative (see tests/reference/README.md).
set(WHEELSET_PYTHON /usr/bin/python3 CACHE FILEPATH "Debian's python3 with numpy and scipy")
add_test(NAME reference.selftest
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/selftest_ref.py)
foreach(case ref_flange_contact ref_gpe_beta ref_large_gpe_high_speed ref_hertz_large_gpe)
  add_test(NAME reference.compare.${case}
           COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare_run.py
                   --wheelset $<TARGET_FILE:wheelset>
                   --scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${case}.toml
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/${case}
                   --rtol 1e-6)
  set_tests_properties(reference.compare.${case} PROPERTIES TIMEOUT 600)
endforeach()
# The whole track model (22 states, docs/model.md §17): the lateral model on the loads of the
# vertical chain, with contact loss and return of both wheels and a flange switch.
add_test(NAME reference.compare.ref_track_contact_loss
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare_run.py
                 --wheelset $<TARGET_FILE:wheelset>
                 --scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/ref_track_contact_loss.toml
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/ref_track_contact_loss --rtol 1e-6 --model track)
set_tests_properties(reference.compare.ref_track_contact_loss PROPERTIES TIMEOUT 600)

# A run on an ERRI track (docs/model.md §28): irregularity.csv's PSD and variance against the
# spectrum, summary.json's track statistics against NumPy's (tests/reference/irregularity_ref.py).
add_test(NAME reference.irregularity_erri_low
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/irregularity_ref.py
                 --wheelset $<TARGET_FILE:wheelset>
                 --scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/irregular_erri_low.toml
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/irregular_erri_low)
set_tests_properties(reference.irregularity_erri_low PROPERTIES TIMEOUT 600)
add_test(NAME reference.irregularity_fra5
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/irregularity_ref.py
                 --wheelset $<TARGET_FILE:wheelset>
                 --scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/irregular_fra5.toml
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/irregular_fra5)
set_tests_properties(reference.irregularity_fra5 PROPERTIES TIMEOUT 600)

# The equations of motion with every other creep law (and Polach's wet set), fixed and Hertz
# patch, spin off and on, against the same reference to 1e-6 (tests/reference/compare_laws.py).
foreach(law_case kalker_linear shen_hedrick_elkins polach:dry polach:wet fastsim)
  string(REPLACE ":" ";" law_parts ${law_case})
  list(GET law_parts 0 law)
  set(law_args --law ${law})
  set(law_name ${law})
  list(LENGTH law_parts law_part_count)
  if(law_part_count GREATER 1)
    list(GET law_parts 1 polach_set)
    list(APPEND law_args --polach-set ${polach_set})
    set(law_name ${law}_${polach_set})
  endif()
  add_test(NAME reference.eom_law.${law_name}
           COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare_laws.py
                   --wheelset $<TARGET_FILE:wheelset> ${law_args}
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/eom_law_${law_name} --rtol 1e-6)
  set_tests_properties(reference.eom_law.${law_name} PROPERTIES TIMEOUT 900)
endforeach()

# Reference of the single-patch creep laws (docs/model.md §4, §13): every law on three patch
# shapes over each creepage, spin included, and Kalker's table at its printed row.
add_test(NAME reference.contact_laws
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare_creep.py
                 --wheelset $<TARGET_FILE:wheelset> --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/contact_laws)
set_tests_properties(reference.contact_laws PROPERTIES TIMEOUT 600)

# SciPy reference of the wear model: frictional work of one steady revolution (Fig. 8
# case, round wheels), and two wear steps from out-of-round wheels, to 1e-6 relative.
foreach(case frictional_work wear_loop)
  add_test(NAME reference.wear_${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/wear_ref.py
                   --wheelset $<TARGET_FILE:wheelset>
                   --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/wear/ref_${case}.toml
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/wear_${case}
                   --rtol 1e-6)
  set_tests_properties(reference.wear_${case} PROPERTIES TIMEOUT 600)
endforeach()

# Independent reference of the rigid contact table (docs/model.md §26), SciPy splines and
# root finding on the Manchester benchmark's profile files: every grid row away from a jump to 1e-9.
add_test(NAME reference.geometry_contact_table
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/geometry_ref.py
                 --wheelset $<TARGET_FILE:wheelset> --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/geometry --tol 1e-9)

# Independent reference of the equations of motion on a contact table (docs/model.md §27):
# SciPy's PCHIP of `wheelset geometry`'s table and DOP853, against `wheelset run` with
# [model] geometry = "profiles" on S1002 / UIC60 1:40, on the tread, through the flange, and on
# the track model (vertical = "track", the Hertz loads of §17 as the vertical loads), each on
# the patch of each contact (§27.9; Shen-Hedrick-Elkins with spin too), and one on §2's patch.
add_test(NAME reference.profile_eom
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/profile_eom_ref.py
                 --wheelset $<TARGET_FILE:wheelset> --workdir ${CMAKE_CURRENT_BINARY_DIR}/reference/profile_eom --rtol 1e-6)
set_tests_properties(reference.profile_eom PROPERTIES TIMEOUT 900)

# --- packaging: install into a temporary prefix, build a find_package consumer ---
add_test(NAME install.find_package
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-install.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install.find_package PROPERTIES TIMEOUT 300)

# --- bad-input corpus (tests/bad_inputs): one CTest test per case ---
file(GLOB bad_input_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/*.toml)
foreach(case ${bad_input_cases})
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME bad_input.${case_name}
           COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/check_bad_input.py
                   --wheelset $<TARGET_FILE:wheelset> ${case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)
endforeach()
set(bad_cli_cases
  "missing_file|run {dir}/nope.toml --out {out}|nope.toml"
  "directory_as_scenario|run {dir} --out {out}|not a regular file"
  "output_cannot_be_created|run --out /proc/1/wheelset-out|/proc/1/wheelset-out"
  "wear_output_cannot_be_created|wear ${PROJECT_SOURCE_DIR}/examples/wear_measured_profile.toml --out /proc/1/wheelset-out|/proc/1/wheelset-out"
  "unknown_option|run --bogus|--bogus"
  "no_subcommand||subcommand is required"
  "wear_resume_without_checkpoint|wear --resume {dir}|no wear checkpoint"
  "wear_resume_missing_directory|wear --resume {dir}/nothing-here|nothing-here"
  "map_resume_without_checkpoint|map ${PROJECT_SOURCE_DIR}/examples/stability_gpe_map.toml --speeds 20:30:2 --gpe 0:1e-3:2 --resume {dir}|no sweep checkpoint"
  "tolerance_resume_missing_directory|tolerance ${PROJECT_SOURCE_DIR}/examples/stability_gpe_map.toml --speeds 20:30:2 --resume {dir}/nothing-here|no sweep checkpoint"
  "map_refine_negative|map ${PROJECT_SOURCE_DIR}/examples/stability_gpe_map.toml --speeds 20:30:2 --gpe 0:1e-3:2 --refine -1 --out {out}|--refine: must be >= 0"
  "map_refine_too_large|map ${PROJECT_SOURCE_DIR}/examples/stability_gpe_map.toml --speeds 20:30:3 --gpe 0:1e-3:3 --refine 2 --out {out}|--refine: at most 1 for a grid of 3 x 3 points"
  "map_refine_not_integer|map ${PROJECT_SOURCE_DIR}/examples/stability_gpe_map.toml --speeds 20:30:2 --gpe 0:1e-3:2 --refine 1.5 --out {out}|--refine"
  "bare_angle_on_command_line|map ${PROJECT_SOURCE_DIR}/examples/stability_gpe_map.toml --speeds 20:30:2 --gpe 0:1e-3:2 --beta 45 --out {out}|--beta: '45': a bare number is ambiguous for an angle"
  "unit_mismatch_on_command_line|stability ${PROJECT_SOURCE_DIR}/examples/stability_paper_defaults.toml --vcr-min 150kg --out {out}|--vcr-min: '150kg': '150kg' is not a speed"
  "wear_with_track_model|wear ${PROJECT_SOURCE_DIR}/examples/vertical_track_resonance.toml --out {out}|model.vertical: the wear model runs the rigid vertical model only"
  "life_newton_start_on_a_car|life ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_wear/newton_start_on_a_car.toml --gpe 0:1e-3:2 --beta '0 deg:90 deg:2' --out {out}|wear.newton_resettle: not built for a bogie or a car"
  "wear_reprofile_on_a_bogie|wear ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_wear/reprofile_on_a_bogie.toml --out {out}|wear.reprofile: reprofiling cycles run on the single wheelset only"
  "wear_newton_start_on_a_car|wear ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_wear/newton_start_on_a_car.toml --out {out}|wear.newton_resettle: not built for a bogie or a car"
  "wear_plot_on_a_bogie|wear ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_wear/bogie.toml --plot --out {out}|--plot: no figures are drawn for a bogie's or a car's wear"
  "wear_on_a_car_with_a_track_model|wear ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_wear/car_on_the_track_model.toml --out {out}|model.vertical: the wear model runs the rigid vertical model only"
  "life_on_a_car_with_a_track_model|life ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_wear/car_on_the_track_model.toml --gpe 0:1e-3:2 --beta '0 deg:90 deg:2' --out {out}|model.vertical: the wear model runs the rigid vertical model only"
  "tolerance_resume_on_a_bogie|tolerance ${PROJECT_SOURCE_DIR}/examples/cooperrider_bogie.toml --speeds 20:30:2 --resume {dir}|--resume: the tolerance search on a bogie or a car keeps no checkpoint"
  "fleet_on_a_car|fleet ${PROJECT_SOURCE_DIR}/examples/cooperrider_car.toml ${CMAKE_CURRENT_SOURCE_DIR}/fleet/no_max_speed.csv --speeds 20:30:2 --out {out}|model.vehicle"
  "stability_nonlinear_on_a_bogie|stability ${PROJECT_SOURCE_DIR}/examples/cooperrider_bogie.toml --nonlinear --out {out}|--nonlinear: not built for a bogie or a car"
  "creep_unknown_law|creep --law kalker --out {out}|--law: unknown creep law 'kalker'"
  "creep_bad_sweep|creep --sweep xi_z=0:1:3 --out {out}|--sweep: must be xi_x=A:B:n"
  "creep_sweep_count|creep --sweep xi_y=0:0.01:2.5 --out {out}|--sweep: n must be a whole number"
  "creep_negative_semi_axis|creep --semi-a -2mm --out {out}|--semi-a: must be > 0"
  "creep_poisson_out_of_table|creep --law kalker_linear --nu 0.6 --out {out}|contact.poisson must be in [0, 0.5]"
  "geometry_delta_r_missing|geometry --delta-r {dir}/nope.csv --out {out}|nope.csv: cannot open the Delta r file"
  "geometry_delta_r_with_scenario|geometry ${PROJECT_SOURCE_DIR}/examples/geometry_s1002_uic60_1in20.toml --delta-r ${CMAKE_CURRENT_SOURCE_DIR}/data/en15302/E1_delta_r.csv --out {out}|--delta-r takes no scenario"
  "gpe_bare_number_beside_unbalance|map ${PROJECT_SOURCE_DIR}/examples/stability_gpe_map.toml --speeds 20:30:2 --gpe '0.1:200 g m:2' --out {out}|--gpe: '0.1': a bare number is ambiguous for an unbalance"
  "tolerance_gpe_max_a_mass|tolerance ${PROJECT_SOURCE_DIR}/examples/stability_gpe_map.toml --speeds 20:30:2 --gpe-max '2 kg' --out {out}|--gpe-max: '2 kg': '2 kg' is not a length"
  "fleet_life_with_track_model|fleet ${PROJECT_SOURCE_DIR}/examples/vertical_track_resonance.toml ${CMAKE_CURRENT_SOURCE_DIR}/fleet/fleet.csv --speeds 110:190:3 --life --out {out}|model.vertical: the wear model runs the rigid vertical model only"
  "fleet_life_one_phase|fleet ${CMAKE_CURRENT_SOURCE_DIR}/fleet/life.toml ${CMAKE_CURRENT_SOURCE_DIR}/fleet/life.csv --speeds 20:30:3 --life --life-beta-points 1 --out {out}|--life-beta-points: must be >= 2"
  "fleet_no_speeds_no_max_speed|fleet ${CMAKE_CURRENT_SOURCE_DIR}/fleet/paper.toml ${CMAKE_CURRENT_SOURCE_DIR}/fleet/no_max_speed.csv --out {out}|no row gives max_speed, so there is no default speed grid"
  "bare_angle_in_param_study|stability ${PROJECT_SOURCE_DIR}/examples/stability_paper_defaults.toml --param beta=0:3:4 --out {out}|--param: '3': a bare number is ambiguous")
foreach(entry ${bad_cli_cases})
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 case_name)
  list(GET parts 1 case_args)
  list(GET parts 2 case_expect)
  add_test(NAME bad_input.cli.${case_name}
           COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/check_bad_input.py
                   --wheelset $<TARGET_FILE:wheelset> "--args=${case_args}" "--expect=${case_expect}")
endforeach()

# --- sweeps: kill -9 and --resume, and on MPI ranks (docs/scaling.md) ---
set(check_sweeps ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/check_sweeps.py --wheelset $<TARGET_FILE:wheelset>)
foreach(sweep map map_refined tolerance monte_carlo fleet fleet_life)
  add_test(NAME sweeps.resume.${sweep}
           COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/resume_${sweep} resume ${sweep})
  set_tests_properties(sweeps.resume.${sweep} PROPERTIES TIMEOUT 300)
endforeach()
# the SIMD lanes of the tolerance search and of Monte Carlo against --scalar (docs/performance.md)
foreach(sweep tolerance monte_carlo fleet_surface map_profiles tolerance_profiles monte_carlo_profiles
              map_profiles_track)
  add_test(NAME sweeps.scalar.${sweep}
           COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/scalar_${sweep} scalar ${sweep})
endforeach()
# the parameter study's flow maps in the variational lanes against --scalar (docs/stability.md)
add_test(NAME sweeps.scalar.parameter_study
         COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/scalar_parameter_study scalar parameter_study)
# the car's map, tolerance and map on the profiles' table in the vehicle's lanes against
# --scalar (docs/model.md §29.9, §29.10, §29.17)
foreach(sweep map_car monte_carlo_car tolerance_car map_car_profiles)
  add_test(NAME sweeps.scalar.${sweep}
           COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/scalar_${sweep} scalar ${sweep})
endforeach()
add_test(NAME sweeps.interrupt.map COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/interrupt interrupt)
set_tests_properties(sweeps.interrupt.map PROPERTIES TIMEOUT 300)
add_test(NAME sweeps.resume_refused COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/refuse refuse)
if(TARGET wheelset_mpi)
  # 1, 2 and 3 ranks on 2 cores: oversubscribed, so each runs alone
  foreach(sweep map map_refined tolerance monte_carlo fleet fleet_surface fleet_life)
    add_test(NAME mpi.ranks.${sweep}
             COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/ranks_${sweep} ranks ${sweep})
    add_test(NAME mpi.resume.${sweep}
             COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/mpi_resume_${sweep} resume ${sweep} --ranks 2)
    set_tests_properties(mpi.ranks.${sweep} mpi.resume.${sweep} PROPERTIES RUN_SERIAL ON TIMEOUT 300)
  endforeach()
  # the car's map and Monte Carlo over ranks (docs/model.md §29.9, §29.11): the vehicle's
  # points go through the same point runner as one wheelset's
  foreach(sweep map_car monte_carlo_car)
    add_test(NAME mpi.ranks.${sweep}
             COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/ranks_${sweep} ranks ${sweep})
    set_tests_properties(mpi.ranks.${sweep} PROPERTIES RUN_SERIAL ON TIMEOUT 300)
  endforeach()
  add_test(NAME mpi.interrupt.map
           COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/mpi_interrupt interrupt --ranks 2)
  set_tests_properties(mpi.interrupt.map PROPERTIES RUN_SERIAL ON TIMEOUT 300)
  add_test(NAME mpi.ranks.parameter_study
           COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/ranks_parameter_study ranks parameter_study)
  set_tests_properties(mpi.ranks.parameter_study PROPERTIES RUN_SERIAL ON TIMEOUT 300)
  add_test(NAME mpi.too_many_ranks
           COMMAND ${check_sweeps} --workdir ${CMAKE_CURRENT_BINARY_DIR}/sweeps/too_many_ranks too-many-ranks)
  set_tests_properties(mpi.too_many_ranks PROPERTIES RUN_SERIAL ON)
endif()

# --- examples: every examples/*.toml with the commands it documents, shortened ---
file(GLOB example_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.toml)
foreach(example ${example_scenarios})
  get_filename_component(example_name ${example} NAME_WE)
  add_test(NAME examples.${example_name}
           COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/examples/run_example.py
                   --wheelset $<TARGET_FILE:wheelset> --workdir ${CMAKE_CURRENT_BINARY_DIR}/examples ${example})
  set_tests_properties(examples.${example_name} PROPERTIES TIMEOUT 600)
endforeach()

# --- figures and report ---
# the paper's study: the car stage's search against the vehicle tolerance's (paper/car.cpp)
wheelset_add_gtest(test_paper unit/test_paper_car_search.cpp)
target_link_libraries(test_paper PRIVATE wheelset_paper)
# Figure writer, `wheelset plot`, `wheelset paper` and its report (docs/figures.md).
wheelset_add_gtest(test_figures unit/test_figures.cpp)
foreach(check render replot missing-gnuplot bad-results)
  add_test(NAME figures.${check}
           COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figures/check_figures.py
                   --wheelset $<TARGET_FILE:wheelset> --workdir ${CMAKE_CURRENT_BINARY_DIR}/figures ${check})
  set_tests_properties(figures.${check} PROPERTIES TIMEOUT 300)
endforeach()
add_test(NAME report.paper_quick
         COMMAND $<TARGET_FILE:wheelset> paper --quick --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/paper_quick)
set_tests_properties(report.paper_quick PROPERTIES FIXTURES_SETUP paper_quick TIMEOUT 600)
add_test(NAME report.html
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report/check_report.py --docs ${PROJECT_SOURCE_DIR}/docs
                 --dir ${CMAKE_CURRENT_BINARY_DIR}/paper_quick)
add_test(NAME report.chromium
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report/check_chromium.py
                 --dir ${CMAKE_CURRENT_BINARY_DIR}/paper_quick --workdir ${CMAKE_CURRENT_BINARY_DIR}/report_chromium)
add_test(NAME report.contact_table
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report/check_contact_table.py
                 --dir ${CMAKE_CURRENT_BINARY_DIR}/paper_quick)
set_tests_properties(report.html PROPERTIES FIXTURES_REQUIRED paper_quick TIMEOUT 300)
set_tests_properties(report.contact_table PROPERTIES FIXTURES_REQUIRED paper_quick TIMEOUT 300)
set_tests_properties(report.chromium PROPERTIES FIXTURES_REQUIRED paper_quick TIMEOUT 300 SKIP_RETURN_CODE 77)

# --- architecture (docs/architecture.md): no #include runs from a layer to one above it;
# no source file over 600 lines, no function over 120 lines ---
add_test(NAME architecture.layers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layer_rule.sh
                 ${PROJECT_SOURCE_DIR} "${WHEELSET_LAYERS}")
add_test(NAME architecture.sizes
         COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_sizes.py ${PROJECT_SOURCE_DIR})
# The SIMD lanes' target code calls only sin, sqrt, cbrt (a table's Hertz patch) and the grid refresh: the physics templates
# reach it by inlining (docs/architecture.md, "Physics for the scalar path and the lanes").
# Read from lane_step.cpp's object with objdump; GCC's x86-64 code only, whose inlining
# -fno-ipa-sra keeps (CMakeLists.txt); other compilers and targets are not checked.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_OBJDUMP)
  add_test(NAME architecture.lane_calls.self_test
           COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_lane_calls.py --self-test)
  add_test(NAME architecture.lane_calls
           COMMAND ${WHEELSET_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_lane_calls.py ${CMAKE_OBJDUMP}
                   "$<JOIN:$<TARGET_OBJECTS:wheelset_lanes>,:>")
endif()
