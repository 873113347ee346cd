# Google Benchmark of the system-based simulator: one KVLCC2 L7 35 deg turning circle to 720 deg
# with converged metrics (target < 1 ms) and sweep throughput (target >= 2000 maneuvers/s on 2 cores).
add_executable(bench_maneuver bench_maneuver.cpp)
vtank_target_flags(bench_maneuver)
target_link_libraries(bench_maneuver PRIVATE vtank::maneuver benchmark::benchmark)
target_compile_definitions(bench_maneuver PRIVATE VTANK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
