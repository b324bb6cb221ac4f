# Figure descriptions (plain data), their projection and text layout, styles, 2D plot axes and
# the figure builders that turn numerics results (portrait, spin-up analysis) into figures.
# No GL here.
add_library(gyrophase_figure STATIC
  figure.cpp view.cpp text_layout.cpp demo_figure.cpp
  figure_style.cpp plot_axes.cpp portrait_figure.cpp spinup_figure.cpp
  compose.cpp animation_figures.cpp)
target_include_directories(gyrophase_figure PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The builders read the result types of the portrait solver and the spin-up analysis.
target_link_libraries(gyrophase_figure
  PUBLIC Eigen3::Eigen gyrophase_portrait gyrophase_spinup
  PRIVATE Freetype::Freetype gyrophase_warnings)
