# The extremes matrix (label: extremes). Every case writes a row; the
# stability table, a cleanup fixture, runs after them all and writes
# <build>/STABILITY.md from docs/STABILITY.md: tests never write into the
# source tree. `make stability` writes docs/STABILITY.md.
set(GRANULAR_TEST_PROPERTIES FIXTURES_REQUIRED stability_table)
set(EXTREMES_TESTS density friction geometry long_run restitution velocity_restitution)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR} ${EXTREMES_TESTS})
# The 1e8-collision run costs more CPU than the rest of the matrix: label
# long, run by make test-long and make stability, not by make test.
foreach(t ${EXTREMES_TESTS})
  set(label extremes)
  if(t STREQUAL long_run)
    set(label long)
  endif()
  granular_test(extremes_${t}_test ${label} ${t}_test.cpp)
  add_dependencies(extremes_${t}_test initialise shear)
endforeach()
unset(GRANULAR_TEST_PROPERTIES)

add_executable(stability-table stability_table.cpp)
add_dependencies(test-programs stability-table)
add_test(NAME extremes_stability_table
         COMMAND stability-table ${CMAKE_BINARY_DIR}/stability-rows ${CMAKE_BINARY_DIR}/STABILITY.md
                 ${CMAKE_SOURCE_DIR}/docs/STABILITY.md)
set_tests_properties(extremes_stability_table PROPERTIES LABELS extremes FIXTURES_CLEANUP stability_table)
