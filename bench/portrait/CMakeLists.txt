add_executable(bench_portrait portrait_bench.cpp)
target_link_libraries(bench_portrait PRIVATE gyrophase_portrait benchmark::benchmark_main
                                             gyrophase_warnings)
