# The measurement library (rdf, bond order, displacements, spectra) and its programs;
# uses granular_io and granular_stage, never the core (docs/ARCHITECTURE.md, "Libraries").
file(GLOB GRANULAR_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(granular_analysis STATIC ${GRANULAR_ANALYSIS_SOURCES})
target_include_directories(granular_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granular_analysis PUBLIC granular_io granular_stage PkgConfig::FFTW PkgConfig::GSL)
foreach(app measure-gr measure-order spectra)
  add_executable(${app} apps/${app}.cpp)
  target_link_libraries(${app} PRIVATE granular_analysis)
endforeach()
