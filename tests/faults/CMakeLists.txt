# Bad input and faults (label: faults): each suite is one ctest test, one
# process, since its cases share files made once and count what they tried.
set(FAULTS_TESTS bad_input faults fuzz_regressions outputs checkpoint initial_geometry scene_refusals
                 analysis_settings scene_mismatch)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR} ${FAULTS_TESTS})
foreach(t ${FAULTS_TESTS})
  add_executable(faults_${t} ${t}_test.cpp)
  target_link_libraries(faults_${t} PRIVATE granular_run GTest::gtest_main)
  target_include_directories(faults_${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(faults_${t} PRIVATE
    GRANULAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GRANULAR_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(faults_${t} initialise shear measure-gr measure-order spectra)
  add_test(NAME faults_${t} COMMAND faults_${t})
  set_tests_properties(faults_${t} PROPERTIES LABELS faults FIXTURES_REQUIRED stability_table)
endforeach()
