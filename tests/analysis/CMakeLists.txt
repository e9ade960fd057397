# Tests of the measurement library against known results (label: analysis).
set(ANALYSIS_TESTS slab_volume rdf neighbours spherical_harmonics wigner3j bond_order crystal
                   displacement distribution psd power_law stft msd_record stages dense_crystal contact_value)
granular_listed(${CMAKE_CURRENT_SOURCE_DIR} ${ANALYSIS_TESTS})
list(TRANSFORM ANALYSIS_TESTS APPEND "_test.cpp" OUTPUT_VARIABLE sources)
granular_test(analysis_tests analysis ${sources})
# stages, dense_crystal and contact_value start the programs.
add_dependencies(analysis_tests initialise shear measure-gr measure-order spectra)
