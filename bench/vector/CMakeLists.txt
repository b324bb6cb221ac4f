add_executable(bench_vector vector_bench.cpp)
target_link_libraries(bench_vector PRIVATE gyrophase_vector gyrophase_pipeline gyrophase_io
                                           benchmark::benchmark gyrophase_warnings)
