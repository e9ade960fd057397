# granular_core: state, geometry, cells, neighbourhoods, events, collision rules, the engine; uses Eigen alone.
file(GLOB GRANULAR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(granular_core STATIC ${GRANULAR_CORE_SOURCES})
target_include_directories(granular_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granular_core PUBLIC Eigen3::Eigen)
