# The scene parser under libFuzzer (label: fuzz), compiled by clang++ since
# the main build is GCC: optional, only where clang links -fsanitize=fuzzer
# (Debian: clang and libclang-rt-14-dev). The corpus replay in
# tests/faults/fuzz_regressions_test.cpp runs everywhere.
find_program(GRANULAR_CLANGXX NAMES clang++ clang++-14)
set(GRANULAR_FUZZ OFF)
if(GRANULAR_CLANGXX)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
  file(WRITE ${probe} "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${GRANULAR_CLANGXX} -fsanitize=fuzzer ${probe} -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                  RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
  if(probe_result EQUAL 0)
    set(GRANULAR_FUZZ ON)
  endif()
endif()
message(STATUS "scene fuzzer (clang -fsanitize=fuzzer): ${GRANULAR_FUZZ}")

# The HDF5 inputs under a deterministic mutator (GCC, every build): 120 cases,
# about 10 s; GRANULAR_FUZZ_CASES=N build/bin/hdf5-fuzzer for a long campaign.
add_executable(hdf5-fuzzer hdf5_fuzz.cpp)
add_dependencies(test-programs hdf5-fuzzer)
target_link_libraries(hdf5-fuzzer PRIVATE granular_run)
target_include_directories(hdf5-fuzzer PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(hdf5-fuzzer PRIVATE GRANULAR_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(hdf5-fuzzer initialise shear measure-gr measure-order spectra)
add_test(NAME fuzz_hdf5_inputs COMMAND hdf5-fuzzer)
# COST (its seconds here): ctest -j2 starts the costliest tests first, so that none ends alone.
set_tests_properties(fuzz_hdf5_inputs PROPERTIES LABELS fuzz TIMEOUT 900 COST 10)

if(GRANULAR_FUZZ)
  set(fuzzer ${CMAKE_BINARY_DIR}/bin/scene-fuzzer)
  set(stage ${CMAKE_SOURCE_DIR}/engine/stage)
  set(io ${CMAKE_SOURCE_DIR}/engine/io)
  set(sources ${CMAKE_CURRENT_SOURCE_DIR}/scene_fuzzer.cpp ${stage}/src/scene.cpp ${stage}/src/scene_limits.cpp
              ${stage}/src/json_duplicates.cpp ${CMAKE_BINARY_DIR}/engine/stage/schema_text.cpp)
  add_custom_command(
    OUTPUT ${fuzzer}
    COMMAND ${GRANULAR_CLANGXX} -std=c++20 -O1 -gline-tables-only -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -DJSON_DIAGNOSTICS=1 -DVALIJSON_USE_EXCEPTIONS=1 -I${stage}/include -I${io}/include
            -isystem ${EIGEN3_INCLUDE_DIR} ${sources} -o ${fuzzer}
    DEPENDS ${sources} ${stage}/include/granular/scene.hpp ${stage}/include/granular/scene_limits.hpp
            ${stage}/include/granular/json_duplicates.hpp ${io}/include/granular/error.hpp
    COMMENT "clang++ scene-fuzzer (libFuzzer, ASan, UBSan)")
  add_custom_target(scene-fuzzer ALL DEPENDS ${fuzzer})
  add_dependencies(test-programs scene-fuzzer)
  # A fixed number of inputs and a fixed seed, so a clean build tries the same inputs on any
  # machine and a failure repeats with the same command: 80000, about 8 s on an idle core here
  # (make test is CPU-bound: each CPU-second of a test is half a second of its wall time).
  # A long campaign: the same command with -runs=-1 -max_total_time=3600 -seed=2.
  # New inputs go to the build tree, crashes to fuzz-artifacts/ (copy one into
  # tests/fuzz/regressions/ when fixed).
  add_test(NAME fuzz_scene_parser
           COMMAND ${CMAKE_COMMAND} -E env UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1
                   ${fuzzer} -runs=80000 -seed=1 -timeout=10 -rss_limit_mb=2048 -max_len=4096
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/scene.dict
                   -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz-artifacts/
                   ${CMAKE_BINARY_DIR}/fuzz-corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${CMAKE_SOURCE_DIR}/config/scenes)
  set_tests_properties(fuzz_scene_parser PROPERTIES LABELS fuzz TIMEOUT 600 COST 10)
  # --help prints the usage and stops (libFuzzer alone would take it for a corpus and fuzz).
  add_test(NAME fuzz_scene_fuzzer_help COMMAND ${fuzzer} --help)
  set_tests_properties(fuzz_scene_fuzzer_help PROPERTIES LABELS fuzz TIMEOUT 10
                       PASS_REGULAR_EXPRESSION "usage: scene-fuzzer" FAIL_REGULAR_EXPRESSION "INFO: Seed")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-corpus ${CMAKE_BINARY_DIR}/fuzz-artifacts)
endif()
