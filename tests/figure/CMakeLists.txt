gyrophase_add_test(test_figure SOURCES figure_test.cpp plot_axes_test.cpp LIBS gyrophase_figure)
# Figure builders rendered and checked pixel by pixel (both backends).
gyrophase_add_test(test_figure_render SOURCES portrait_figure_test.cpp spinup_figure_test.cpp
  LIBS gyrophase_figure gyrophase_render gyrophase_io)
