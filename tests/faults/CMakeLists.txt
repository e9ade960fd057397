# Bad input and faults (label: faults): each suite is one ctest test, one
# process, since its cases share files made once and count what they tried.
# They only start the programs and read files: compiled at -O0, with the
# -O0 precompiled header (tests/CMakeLists.txt).
set(FAULTS_TESTS bad_input faults fuzz_regressions outputs checkpoint initial_geometry scene_refusals
                 analysis_settings scene_mismatch)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR} ${FAULTS_TESTS})
foreach(t ${FAULTS_TESTS})
  granular_test_executable(faults_${t} ${t}_test.cpp)
  target_link_libraries(faults_${t} PRIVATE granular_extremes)
  target_compile_options(faults_${t} PRIVATE -O0)
  set_target_properties(faults_${t} PROPERTIES PRECOMPILE_HEADERS_REUSE_FROM granular_test_pch_O0)
  add_dependencies(faults_${t} initialise shear measure-gr measure-order spectra)
  add_test(NAME faults_${t} COMMAND faults_${t})
  set_tests_properties(faults_${t} PROPERTIES LABELS faults FIXTURES_REQUIRED stability_table)
endforeach()
# Its seconds here, so that ctest -j2 starts it among the first (tests/fuzz/CMakeLists.txt).
set_tests_properties(faults_faults PROPERTIES COST 22)
