add_executable(bench_render render_bench.cpp)
target_link_libraries(bench_render PRIVATE gyrophase_render gyrophase_io benchmark::benchmark
                                           gyrophase_warnings)
# The default portrait from the scene to a PNG on disk, timed per phase.
add_executable(bench_portrait_png portrait_png_bench.cpp)
target_link_libraries(bench_portrait_png PRIVATE gyrophase_render gyrophase_pipeline gyrophase_io
                                                 benchmark::benchmark gyrophase_warnings)
# One animation frame, with and without the reused static layer.
add_executable(bench_frame frame_bench.cpp)
target_link_libraries(bench_frame PRIVATE gyrophase_render gyrophase_pipeline gyrophase_io
                                          benchmark::benchmark benchmark::benchmark_main
                                          gyrophase_warnings)
