# The extremes matrix (label: extremes). Every case writes a row; the
# stability table, a cleanup fixture, runs after them all and writes
# <build>/STABILITY.md from docs/STABILITY.md: tests never write into the
# source tree. `make stability` writes docs/STABILITY.md.
set(GRANULAR_TEST_PROPERTIES FIXTURES_REQUIRED stability_table)
set(EXTREMES_TESTS density friction geometry long_run restitution velocity_restitution)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR} ${EXTREMES_TESTS})
# The 1e8-collision run costs more CPU than the rest of the matrix: label
# long, run by make test-long and make stability, not by make test.
# long_run (1e8 collisions at phi 0.6): label long, an executable of its own; the rest in one.
list(REMOVE_ITEM EXTREMES_TESTS long_run)
list(TRANSFORM EXTREMES_TESTS APPEND "_test.cpp" OUTPUT_VARIABLE sources)
granular_test(extremes_tests extremes ${sources})
granular_long_test(extremes_long_run_test long_run_test.cpp)
foreach(t extremes_tests extremes_long_run_test)
  add_dependencies(${t} initialise shear)
  target_link_libraries(${t} PRIVATE granular_extremes)
endforeach()
unset(GRANULAR_TEST_PROPERTIES)

# The matrix's helpers (extremes.hpp), compiled once for every suite that writes rows.
add_library(granular_extremes STATIC extremes.cpp)
target_link_libraries(granular_extremes PUBLIC granular_run granular_analysis GTest::gtest)
target_include_directories(granular_extremes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(granular_extremes PRIVATE ${GRANULAR_TEST_DEFINITIONS})
target_precompile_headers(granular_extremes REUSE_FROM granular_test_pch)

add_executable(stability-table stability_table.cpp)
add_dependencies(test-programs stability-table)
add_test(NAME extremes_stability_table
         COMMAND stability-table ${CMAKE_BINARY_DIR}/stability-rows ${CMAKE_BINARY_DIR}/STABILITY.md
                 ${CMAKE_SOURCE_DIR}/docs/STABILITY.md)
set_tests_properties(extremes_stability_table PROPERTIES LABELS extremes FIXTURES_CLEANUP stability_table)
