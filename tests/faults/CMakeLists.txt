# Bad input and faults (label: faults): one executable; each file's suites
# are one ctest test, one process (--gtest_filter), since their cases share
# files made once and count what they tried. A filter that selects nothing
# fails the test. They only start the programs and read files, so all nine
# compile as one translation unit at -O0, without a precompiled header: 9 s,
# against 23 for two batches and an -O0 header of their own.
set(FAULTS_TESTS bad_input faults fuzz_regressions outputs checkpoint initial_geometry scene_refusals
                 analysis_settings scene_mismatch)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR} ${FAULTS_TESTS})
list(TRANSFORM FAULTS_TESTS APPEND _test.cpp OUTPUT_VARIABLE FAULTS_SOURCES)
granular_test_executable(faults_tests ${FAULTS_SOURCES})
target_link_libraries(faults_tests PRIVATE granular_extremes)
target_compile_options(faults_tests PRIVATE -O0)
set_target_properties(faults_tests PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
if(GRANULAR_UNITY_BATCH GREATER 1)
  set_target_properties(faults_tests PROPERTIES UNITY_BUILD_BATCH_SIZE 0)  # 0: all in one
endif()
add_dependencies(faults_tests initialise shear measure-gr measure-order spectra)
# Each file's suites are read from its TEST and TEST_F lines, so an edit to it reconfigures.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FAULTS_SOURCES})
foreach(t ${FAULTS_TESTS})
  file(STRINGS ${t}_test.cpp declared REGEX "^TEST(_F)?\\(")
  list(TRANSFORM declared REPLACE "^TEST(_F)?\\(([A-Za-z0-9_]+),.*" "\\2.*")
  list(REMOVE_DUPLICATES declared)
  list(JOIN declared ":" filter)
  if(NOT filter)
    message(FATAL_ERROR "${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.cpp: no TEST or TEST_F line")
  endif()
  add_test(NAME faults_${t} COMMAND faults_tests --gtest_filter=${filter})
  set_tests_properties(faults_${t} PROPERTIES LABELS faults FIXTURES_REQUIRED stability_table
                       FAIL_REGULAR_EXPRESSION "Running 0 tests")
endforeach()
# Its seconds here, so that ctest -j2 starts it among the first (tests/fuzz/CMakeLists.txt).
set_tests_properties(faults_faults PROPERTIES COST 22)
