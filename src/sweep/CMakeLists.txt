# Parameter studies (gyrophase sweep): the request and its points, the evaluation of a point
# through the pipeline, the tidy table, threads, shards and their parts, the scripts that run
# the shards on GNU parallel or Slurm. Knows nothing of the command line or of rendering.
file(GLOB sweep_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(gyrophase_sweep STATIC ${sweep_sources})
target_include_directories(gyrophase_sweep PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_sweep
  PUBLIC gyrophase_pipeline gyrophase_io nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads gyrophase_warnings)
