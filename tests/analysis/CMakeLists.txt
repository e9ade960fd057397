# Tests of the measurement library against known results (label: analysis).
foreach(t slab_volume rdf neighbours spherical_harmonics wigner3j bond_order crystal
          displacement distribution psd power_law stft)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.cpp)
    granular_test(analysis_${t} analysis ${t}_test.cpp)
    target_include_directories(analysis_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endforeach()
