gyrophase_add_test(test_figure SOURCES figure_test.cpp LIBS gyrophase_figure)
