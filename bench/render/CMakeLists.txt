add_executable(bench_render render_bench.cpp)
target_link_libraries(bench_render PRIVATE gyrophase_render gyrophase_io benchmark::benchmark
                                           gyrophase_warnings)
