# GoogleTest suites through ctest. Labels: unit, physics, analysis, extremes,
# faults, fuzz. GRANULAR_TEST_PROPERTIES, when set by the caller, adds ctest
# properties to every test of the suite.
function(granular_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granular GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests)
  if(TARGET granular_analysis)
    target_link_libraries(${name} PRIVATE granular_analysis)
  endif()
  target_compile_definitions(${name} PRIVATE
    GRANULAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GRANULAR_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${GRANULAR_TEST_PROPERTIES} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
foreach(src ${UNIT_TESTS})
  get_filename_component(stem ${src} NAME_WE)
  granular_test(unit_${stem} unit ${src})
endforeach()

file(GLOB PHYSICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp)
foreach(src ${PHYSICS_TESTS})
  get_filename_component(stem ${src} NAME_WE)
  granular_test(physics_${stem} physics ${src})
endforeach()

add_subdirectory(extremes)
add_subdirectory(faults)
add_subdirectory(fuzz)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/CMakeLists.txt)
  add_subdirectory(analysis)
endif()
