gyrophase_add_test(test_plot
  SOURCES plot_axes_test.cpp label_placement_test.cpp class_labels_test.cpp orbit_choice_test.cpp
  portrait_map_test.cpp
  animation_figures_test.cpp
  LIBS gyrophase_plot)
# Figure builders rendered and checked pixel by pixel (both backends).
gyrophase_add_test(test_plot_render SOURCES portrait_figure_test.cpp spinup_figure_test.cpp
  layout_matrix_test.cpp portrait_inset_test.cpp spinup_layout_test.cpp atlas_figure_test.cpp
  LIBS gyrophase_plot gyrophase_pipeline gyrophase_render gyrophase_io)
