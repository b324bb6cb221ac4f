# Animations: the physics sampled at the frame times (portrait, stationary regime, spin-up),
# frames as figure descriptions, and their output (MP4, GIF, PNG frames).
add_library(gyrophase_animation STATIC animation.cpp frame_output.cpp)
target_include_directories(gyrophase_animation PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_animation
  PUBLIC gyrophase_figure gyrophase_dynamics gyrophase_portrait gyrophase_io
  PRIVATE gyrophase_warnings)
