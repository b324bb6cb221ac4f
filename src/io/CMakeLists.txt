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
  PRIVATE tomlplusplus::tomlplusplus PNG::PNG PkgConfig::FFmpeg Threads::Threads OpenSSL::Crypto
          gyrophase_warnings)
gyrophase_embed(gyrophase_io NAMESPACE gyrophase_scenes
  FILES ${PROJECT_SOURCE_DIR}/assets/scenes/default.toml)
