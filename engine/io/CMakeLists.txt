# granular_io: HDF5 files, content seals, the run file's layout, errors; uses HDF5 and OpenSSL, none of ours.
file(GLOB GRANULAR_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(granular_io STATIC ${GRANULAR_IO_SOURCES})
target_include_directories(granular_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HDF5_INCLUDE_DIRS})
target_link_libraries(granular_io PUBLIC ${HDF5_C_LIBRARIES} PRIVATE OpenSSL::Crypto)
target_compile_definitions(granular_io PUBLIC ${HDF5_DEFINITIONS})
