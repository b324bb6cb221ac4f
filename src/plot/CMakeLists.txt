# Figure builders: the results of the numerics (portrait, spin-up analysis, animation states)
# drawn as figure descriptions, and the 2D plot axes they share. No GL, no files.
add_library(gyrophase_plot STATIC
  plot_axes.cpp orbit_choice.cpp portrait_inset.cpp portrait_figure.cpp portrait_projections.cpp portrait_curves.cpp portrait_items.cpp label_placement.cpp
  body_axes.cpp class_labels.cpp portrait_legend.cpp portrait_layout.cpp spinup_figure.cpp animation_figures.cpp
  category_fills.cpp atlas_legend.cpp atlas_figure.cpp)
target_include_directories(gyrophase_plot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_plot
  PUBLIC gyrophase_figure gyrophase_portrait gyrophase_spinup
  PRIVATE gyrophase_warnings)
