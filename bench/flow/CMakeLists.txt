# Flow-solver benchmark helpers (the comparison itself is flow_vs_openfoam.sh). Never a test.
if(NOT TARGET vtank::mesh)
  return()
endif()
add_executable(flow_mesh_export flow_mesh_export.cpp)
vtank_target_flags(flow_mesh_export)
target_link_libraries(flow_mesh_export PRIVATE vtank::mesh)
# Linear-solver micro-benchmark (SIMPLE-like p and U systems; docs/flow-performance.md).
add_executable(linear_solver_bench linear_solver_bench.cpp)
vtank_target_flags(linear_solver_bench)
target_link_libraries(linear_solver_bench PRIVATE vtank::linalg vtank::mesh)
