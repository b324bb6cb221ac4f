# Figure descriptions (plain data), their projection and text layout. No GL here.
add_library(gyrophase_figure STATIC figure.cpp view.cpp text_layout.cpp demo_figure.cpp)
target_include_directories(gyrophase_figure PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_figure
  PUBLIC Eigen3::Eigen
  PRIVATE Freetype::Freetype gyrophase_warnings)
