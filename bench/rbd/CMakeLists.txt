add_executable(rbd_bench bench_rbd.cpp)
vtank_target_flags(rbd_bench)
target_link_libraries(rbd_bench PRIVATE vtank::rbd benchmark::benchmark)
