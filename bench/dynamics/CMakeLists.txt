add_executable(bench_dynamics long_run_bench.cpp validation_bench.cpp erk_comparison_bench.cpp)
target_link_libraries(bench_dynamics PRIVATE gyrophase_dynamics gyrophase_pipeline gyrophase_io SUNDIALS::arkode SUNDIALS::nvecserial benchmark::benchmark
                                             benchmark::benchmark_main gyrophase_warnings)
# The long-run σ drift from the orbit, beside the 10⁴-period integration of BM_LongRun.
target_sources(bench_dynamics PRIVATE orbit_drift_bench.cpp)
