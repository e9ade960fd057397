# GoogleTest suites through ctest. Labels: unit, physics, analysis, extremes,
# faults, fuzz, and long: the cases `make test` leaves to `make test-long`. GRANULAR_TEST_PROPERTIES, when set by the caller, adds ctest
# properties to every test of the suite.

# What ctest runs, and all tests/run_all.sh builds: the test executables, the
# programs they start, the fuzzers; not the benchmarks (build/bin/engine-bench).
add_custom_target(test-programs)
add_dependencies(test-programs initialise shear measure-gr measure-order spectra)

# The headers every suite parses (GoogleTest, nlohmann-json, Eigen, HDF5, the
# standard library), compiled once into one precompiled header that each test
# executable reuses: the definitions and flags must match the tests', so the
# holder links what they link and gets their definitions.
set(GRANULAR_TEST_DEFINITIONS GRANULAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GRANULAR_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp CONTENT "// holds the tests' precompiled header\n")
add_library(granular_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
target_link_libraries(granular_test_pch PRIVATE granular_run granular_analysis GTest::gtest)
target_compile_definitions(granular_test_pch PRIVATE ${GRANULAR_TEST_DEFINITIONS})
set(GRANULAR_TEST_HEADERS
  <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry> <hdf5.h>
  <algorithm> <array> <chrono> <cmath> <complex> <cstdint> <cstdlib> <filesystem> <fstream>
  <functional> <limits> <map> <numbers> <optional> <random> <set> <sstream> <string> <thread> <vector>)
target_precompile_headers(granular_test_pch PRIVATE ${GRANULAR_TEST_HEADERS})

# One test executable (one a folder: a link each, not one a file): its sources, the libraries, the shared precompiled header.
function(granular_test_executable name)
  granular_test_built(${name} ${ARGN})
  add_dependencies(test-programs ${name})
endfunction()

# The same, built by `make build` (and so `make test-long`) but not by test-programs.
function(granular_test_built name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granular_run granular_analysis GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE ${GRANULAR_TEST_DEFINITIONS})
  target_precompile_headers(${name} REUSE_FROM granular_test_pch)
  list(LENGTH ARGN sources)
  if(sources GREATER 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${GRANULAR_UNITY_BATCH})
    # In a batch each source is an included file, where GCC warns of a fixture in an anonymous
    # namespace (-Wsubobject-linkage, meant for headers); and GCC 12 inlines nlohmann-json's
    # initializer lists differently and reports a false -Warray-bounds inside std::map.
    target_compile_options(${name} PRIVATE -Wno-subobject-linkage -Wno-array-bounds)
  endif()
endfunction()

function(granular_test name label)
  granular_test_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${GRANULAR_TEST_PROPERTIES} DISCOVERY_TIMEOUT 60)
endfunction()

# A suite of the label long: make test neither builds nor runs it. One ctest test for the whole
# executable, declared at configure time (a discovered suite that was never built would be a
# failing <name>_NOT_BUILT test without the label).
function(granular_long_test name)
  granular_test_built(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS long TIMEOUT 3600 ${GRANULAR_TEST_PROPERTIES})
endfunction()

# Each folder lists its tests: a listed file that is missing stops the
# configure, and so does a *_test.cpp that no list names (none vanishes).
function(granular_listed dir)
  file(GLOB on_disk RELATIVE ${dir} CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  foreach(f ${on_disk})
    string(REGEX REPLACE "_test[.]cpp$" "" stem ${f})
    if(NOT stem IN_LIST ARGN)
      message(FATAL_ERROR "${dir}/${f}: no list in ${dir}/CMakeLists.txt or tests/CMakeLists.txt names it")
    endif()
  endforeach()
  foreach(t ${ARGN})
    if(NOT EXISTS ${dir}/${t}_test.cpp)
      message(FATAL_ERROR "${dir}/${t}_test.cpp: listed, but missing")
    endif()
  endforeach()
endfunction()

# The fuzzers first: Ninja starts targets in the order they are declared, and scene-fuzzer is one
# clang command of a minute that would otherwise end the build alone.
add_subdirectory(fuzz)

set(UNIT_TESTS apart cells collision_rules eta event_queue gap_profile h5_growing h5_strings log_histogram
    look_ahead neighbourhoods new_observer observers output_lock progress storage_order)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR}/unit ${UNIT_TESTS})
list(TRANSFORM UNIT_TESTS REPLACE "(.+)" "unit/\\1_test.cpp" OUTPUT_VARIABLE UNIT_TESTS_SOURCES)
granular_test(unit_tests unit ${UNIT_TESTS_SOURCES})

set(PHYSICS_TESTS cooling elastic_gas lees_edwards memory memory_long packing_store robustness single_collision
    stages)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR}/physics ${PHYSICS_TESTS})
# memory_long (shear's peak memory over 128 t*, 4000 grains): label long, make test-long's, in an
# executable of its own; the rest in one.
list(REMOVE_ITEM PHYSICS_TESTS memory_long)
list(TRANSFORM PHYSICS_TESTS REPLACE "(.+)" "physics/\\1_test.cpp" OUTPUT_VARIABLE PHYSICS_TESTS_SOURCES)
granular_test(physics_tests physics ${PHYSICS_TESTS_SOURCES})
granular_long_test(physics_memory_long_test physics/memory_long_test.cpp)

add_subdirectory(extremes)
add_subdirectory(faults)

add_subdirectory(analysis)
