# CFD benchmarks (linalg/fv: fv_*, linalg_*; mesh: mesh_*). Append lines only.
add_executable(fv_poisson_bench fv_poisson_bench.cpp)
vtank_target_flags(fv_poisson_bench)
target_link_libraries(fv_poisson_bench PRIVATE vtank::fv)
add_executable(mesh_bench mesh_bench.cpp)
vtank_target_flags(mesh_bench)
target_link_libraries(mesh_bench PRIVATE vtank::mesh)
