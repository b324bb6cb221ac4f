# Files in, files out: scene files (TOML), SHA-256 digests, atomic output, PNG, video and
# animation frames, JSON/CSV writers of the numerics' results. Rasters are the figure core's
# Image; io never links the figure builders or the renderer. toml_reader.cpp is the only user
# of toml++ (scene files here, golden-set manifests in regress read through it).
file(GLOB io_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(gyrophase_io STATIC ${io_sources})
target_include_directories(gyrophase_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_io
  PUBLIC gyrophase_model gyrophase_figure gyrophase_spinup gyrophase_portrait gyrophase_dynamics
         nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus PNG::PNG Threads::Threads OpenSSL::Crypto ${CMAKE_DL_LIBS}
          gyrophase_warnings)
# FFmpeg's headers only: its libraries are loaded at run time (ffmpeg_library.h).
target_include_directories(gyrophase_io SYSTEM PRIVATE
  $<TARGET_PROPERTY:PkgConfig::FFmpeg,INTERFACE_INCLUDE_DIRECTORIES>)
gyrophase_embed(gyrophase_io NAMESPACE gyrophase_scenes
  FILES ${PROJECT_SOURCE_DIR}/assets/scenes/default.toml)
