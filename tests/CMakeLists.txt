# GoogleTest suites through ctest. Labels: unit, physics, analysis, extremes,
# faults, fuzz, and long: the cases `make test` leaves to `make test-long`. GRANULAR_TEST_PROPERTIES, when set by the caller, adds ctest
# properties to every test of the suite.
function(granular_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granular_run GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE granular_analysis)
  target_compile_definitions(${name} PRIVATE
    GRANULAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GRANULAR_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${GRANULAR_TEST_PROPERTIES} DISCOVERY_TIMEOUT 60)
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

set(UNIT_TESTS apart cells collision_rules event_queue h5_growing h5_strings log_histogram neighbourhoods new_observer
    observers progress storage_order)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR}/unit ${UNIT_TESTS})
foreach(t ${UNIT_TESTS})
  granular_test(unit_${t}_test unit unit/${t}_test.cpp)
endforeach()

set(PHYSICS_TESTS cooling elastic_gas lees_edwards memory memory_long robustness single_collision stages)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR}/physics ${PHYSICS_TESTS})
# memory_long (shear's peak memory over 128 t*, 4000 grains): label long, make test-long's.
foreach(t ${PHYSICS_TESTS})
  set(label physics)
  if(t STREQUAL memory_long)
    set(label long)
  endif()
  granular_test(physics_${t}_test ${label} physics/${t}_test.cpp)
endforeach()

add_subdirectory(extremes)
add_subdirectory(faults)
add_subdirectory(fuzz)

add_subdirectory(analysis)
