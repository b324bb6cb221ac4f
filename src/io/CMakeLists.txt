# Files in, files out: scene files (TOML), PNG, JSON/CSV writers, atomic output, video.
# Every .cpp here belongs to the library (one concept per file pair).
file(GLOB io_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(gyrophase_io STATIC ${io_sources})
target_include_directories(gyrophase_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_io
  PUBLIC gyrophase_model nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus PNG::PNG gyrophase_warnings)
gyrophase_embed(gyrophase_io NAMESPACE gyrophase_scenes
  FILES ${PROJECT_SOURCE_DIR}/assets/scenes/default.toml)
# Writers of results (JSON) need the numerics' result types.
foreach(lib gyrophase_spinup gyrophase_portrait gyrophase_dynamics)
  if(TARGET ${lib})
    target_link_libraries(gyrophase_io PUBLIC ${lib})
  endif()
endforeach()
target_link_libraries(gyrophase_io PRIVATE PkgConfig::FFmpeg Threads::Threads)
# png.h and video_writer.h take figure::Image (header-only, src/figure/image.h).
target_link_libraries(gyrophase_io PUBLIC gyrophase_figure)
