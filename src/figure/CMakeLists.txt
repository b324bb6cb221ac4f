# The figure core: plain-data figure descriptions (figure.h), colours, styles and page sizes,
# the orthographic view, text layout (FreeType), composition of figures, the demo figure, and
# the RGBA raster (image.h) that renderers produce. Renderers and writers link this alone.
add_library(gyrophase_figure STATIC
  figure.cpp view.cpp text_layout.cpp demo_figure.cpp figure_style.cpp compose.cpp
  layout_audit.cpp occlusion.cpp)
target_include_directories(gyrophase_figure PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_figure
  PUBLIC Eigen3::Eigen gyrophase_model
  PRIVATE Freetype::Freetype gyrophase_warnings)
