# granular_stage: scenes, the stage contract, progress; uses granular_io, nlohmann-json, valijson, CLI11.
file(GLOB GRANULAR_STAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(granular_stage STATIC ${GRANULAR_STAGE_SOURCES})
target_include_directories(granular_stage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granular_stage PUBLIC granular_io Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE valijson CLI11::CLI11)
target_compile_definitions(granular_stage PUBLIC JSON_DIAGNOSTICS=1)
# The scene schema is embedded at build time.
file(READ ${GRANULAR_SCHEMA} GRANULAR_SCHEMA_TEXT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/schema_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp @ONLY)
# The version lives in one generated file, so a new commit recompiles only it.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/version_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version_text.cpp @ONLY)
target_sources(granular_stage PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp ${CMAKE_CURRENT_BINARY_DIR}/version_text.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GRANULAR_SCHEMA})

# GCC 12 reports false -Wrestrict/-Warray-bounds inside the nlohmann and
# valijson headers (GCC bug 105329); our own code there stays warning-checked
# by the other flags.
set_source_files_properties(src/scene.cpp src/scene_match.cpp PROPERTIES COMPILE_OPTIONS "-Wno-restrict;-Wno-array-bounds")
