cmake_minimum_required(VERSION 3.20)
project(granular_shear VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the physics tests run millions of collisions.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANULAR_NATIVE "Compile for this CPU (-march=native)" OFF)
option(GRANULAR_TESTS "Build the test suite" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra)
if(GRANULAR_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# HDF5 linked statically, and no library a program does not call: libhdf5.so pulls in libcurl and
# some 25 libraries behind it, whose pages fault in at every start (21 ms a start, 11 ms without;
# docs/PERFORMANCE.md, "make test's build"). Debian's libhdf5-dev has the archive.
set(HDF5_USE_STATIC_LIBRARIES ON)
find_package(HDF5 REQUIRED COMPONENTS C)
add_link_options(-Wl,--as-needed)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(valijson REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)

# The version every output file records (git describe, or the project version).
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE GRANULAR_GIT_VERSION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GRANULAR_GIT_VERSION)
  set(GRANULAR_GIT_VERSION ${PROJECT_VERSION})
endif()

# The schema is compiled in, so a program never depends on where it is run from.
set(GRANULAR_SCHEMA ${CMAKE_SOURCE_DIR}/config/scene.schema.json)

# A unity build: this many sources a translation unit, so the headers and templates they share
# (nlohmann-json above all) are compiled once a batch (docs/PERFORMANCE.md, "make test's build");
# 1 while editing one source. For the libraries granular_io, granular_stage, granular_run and
# granular_analysis, and the multi-source test executables (tests/CMakeLists.txt). Not for
# granular_core and the engines (granular_run's shear_rule_*.cpp): their hot code keeps the
# translation units it was benchmarked in, and the engines compile side by side.
set(GRANULAR_UNITY_BATCH 8 CACHE STRING "sources compiled as one translation unit")

add_subdirectory(engine)
add_subdirectory(analysis)
foreach(t granular_io granular_stage granular_run granular_analysis)
  set_target_properties(${t} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${GRANULAR_UNITY_BATCH})
endforeach()

# nlohmann-json (scene.hpp includes it, so nearly every source parses it),
# Eigen and the standard headers, compiled once into one precompiled header
# for the libraries from granular_stage on and their programs. The holder has
# their definitions (JSON_DIAGNOSTICS changes json's layout).
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/granular_pch.cpp CONTENT "// holds the libraries' precompiled header\n")
add_library(granular_pch OBJECT ${CMAKE_BINARY_DIR}/granular_pch.cpp)
target_link_libraries(granular_pch PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(granular_pch PRIVATE JSON_DIAGNOSTICS=1)
target_precompile_headers(granular_pch PRIVATE
  <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry>
  <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <functional> <limits>
  <optional> <sstream> <string> <vector>)
foreach(t granular_stage granular_run granular_analysis initialise shear measure-gr measure-order spectra
          engine-bench model-bench)
  target_precompile_headers(${t} REUSE_FROM granular_pch)
endforeach()
# Not the valijson sources: no faster with it, and GCC then reports false
# -Wstringop-overflow inside the standard headers.
set_source_files_properties(engine/stage/src/scene.cpp engine/stage/src/scene_match.cpp
                            DIRECTORY engine/stage PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

if(GRANULAR_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
