# granular_run: what the stages do (worlds, packing, recording, checkpoints, shear); uses core, io and stage.
file(GLOB GRANULAR_RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(granular_run STATIC ${GRANULAR_RUN_SOURCES})
target_include_directories(granular_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granular_run PUBLIC granular_core granular_io granular_stage)
# The engines: one translation unit each, compiled side by side (top CMakeLists.txt, GRANULAR_UNITY_BATCH).
file(GLOB GRANULAR_ENGINE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/shear_rule_*.cpp)
set_source_files_properties(${GRANULAR_ENGINE_SOURCES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
