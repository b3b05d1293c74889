# libFuzzer targets (clang only): configure with -DCMAKE_CXX_COMPILER=clang++
# -DWHEELSET_BUILD_FUZZ=ON and the sanitizers in CMAKE_CXX_FLAGS (scripts/test-sanitizers.sh
# does, so that CI's sanitizer build also holds the fuzz targets); scripts/fuzz.sh builds and
# runs them for a bounded time.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
set(fuzz_targets fuzz_scenario fuzz_profile_csv)
string(REPLACE ";" " " fuzz_target_names "${fuzz_targets}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/targets.txt" "${fuzz_target_names}\n")
# Coverage for libFuzzer in what the targets read: the scenario and profile readers (toml++
# is compiled into the input layer), the units, the settings and their validation, the
# profile's file formats and resampling. That is where the fuzzer must steer past the syntax.
# The physics (the contact search included) is not instrumented: its coverage would not guide
# a reader's inputs, and the same build runs the whole test suite, which would pay for the
# counters in every right-hand side.
foreach(layer units io config input)
  target_compile_options(wheelset_${layer} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
foreach(source geometry/profile.cpp geometry/profile_file.cpp geometry/builtin_profiles.cpp wear/initial_profile.cpp)
  set_source_files_properties("${PROJECT_SOURCE_DIR}/src/${source}" DIRECTORY "${PROJECT_SOURCE_DIR}"
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endforeach()
add_custom_target(fuzz_targets)
foreach(target ${fuzz_targets})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE wheelset_input)
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE ${fuzz_flags})
  add_dependencies(fuzz_targets ${target})
endforeach()
