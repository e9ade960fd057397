# The engine in four libraries, each using only those before it:
#   core  (the simulation) and io (HDF5 files) use none of ours;
#   stage (scenes, the stage contract) uses io; run (the stages' work) uses all three.
# The analysis links io and stage alone. docs/ARCHITECTURE.md, "Libraries".
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(stage)
add_subdirectory(run)

foreach(app initialise shear)
  add_executable(${app} apps/${app}.cpp)
  target_link_libraries(${app} PRIVATE granular_run)
endforeach()

add_executable(engine-bench bench/engine_bench.cpp)
target_link_libraries(engine-bench PRIVATE granular_run CLI11::CLI11)
# What each collision law and observer costs (issue 6).
add_executable(model-bench bench/model_bench.cpp)
target_link_libraries(model-bench PRIVATE granular_run CLI11::CLI11)
