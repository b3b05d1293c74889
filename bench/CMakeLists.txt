# Benchmarks. Built with -DWHEELSET_BUILD_BENCH=ON; run by bench/compare
# and bench/run-micro. They measure, they do not assert: targets are judged from their
# output (docs/performance.md), never by timed unit tests.
find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Odeint, for the side-by-side comparison

add_executable(bench_micro micro.cpp)
target_link_libraries(bench_micro PRIVATE wheelset_core benchmark::benchmark benchmark::benchmark_main)

add_executable(bench_compare compare.cpp floor_rk4.cpp)
target_link_libraries(bench_compare PRIVATE wheelset_core Boost::headers)

# Wear: the paper's wear case per 1,000 km; bench/wear_bench
add_executable(bench_wear wear_bench.cpp)
target_link_libraries(bench_wear PRIVATE wheelset_core benchmark::benchmark benchmark::benchmark_main)

# Sweeps: the per-point cost of a map, and rank 0's throughput under mpirun (docs/scaling.md)
if(TARGET wheelset_mpi)
  add_executable(bench_sweep sweep_bench.cpp)
  target_link_libraries(bench_sweep PRIVATE wheelset_core wheelset_mpi)
  target_include_directories(bench_sweep PRIVATE ${PROJECT_SOURCE_DIR}/apps)
  target_compile_definitions(bench_sweep PRIVATE WHEELSET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# The track vertical model against the rigid one (docs/model.md §17.7)
add_executable(bench_vertical vertical_bench.cpp)
target_link_libraries(bench_vertical PRIVATE wheelset_core benchmark::benchmark benchmark::benchmark_main)
# The stability map on the scalar path and in SIMD lanes per Highway target (docs/performance.md)
add_executable(bench_lanes lanes_bench.cpp)
target_link_libraries(bench_lanes PRIVATE wheelset_core)
# The variational equations' trial step, scalar against the lanes per target (docs/performance.md)
add_executable(bench_variational_lanes variational_lanes_bench.cpp)
target_link_libraries(bench_variational_lanes PRIVATE wheelset_core)
# The map's runs one by one with their step counts, by how each ended (docs/performance.md)
add_executable(bench_map_profile map_profile.cpp)
target_link_libraries(bench_map_profile PRIVATE wheelset_core)
# the contact table of the geometry layer (docs/model.md §26)
add_executable(bench_geometry geometry_bench.cpp)
target_link_libraries(bench_geometry PRIVATE wheelset_core benchmark::benchmark benchmark::benchmark_main)
# the equations of motion on the profiles' contact table against the cone (docs/model.md §27)
add_executable(bench_profiles profile_bench.cpp)
target_link_libraries(bench_profiles PRIVATE wheelset_analysis benchmark::benchmark benchmark::benchmark_main)
# The car's trial step against one wheelset's, scalar and in the lanes, for callgrind (bench/vehicle-step)
add_executable(bench_vehicle_step vehicle_step.cpp)
target_link_libraries(bench_vehicle_step PRIVATE wheelset_core)
