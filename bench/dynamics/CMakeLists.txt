add_executable(bench_dynamics long_run_bench.cpp orbit_drift_bench.cpp)
target_link_libraries(bench_dynamics PRIVATE gyrophase_dynamics gyrophase_pipeline gyrophase_io benchmark::benchmark
                                             benchmark::benchmark_main gyrophase_warnings)
