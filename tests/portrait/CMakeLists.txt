gyrophase_add_test(test_portrait
  SOURCES energy_test.cpp equilibria_test.cpp orbit_test.cpp portrait_test.cpp
          property_test.cpp options_test.cpp edges_test.cpp tracer_regression_test.cpp
          equilibria_precision_test.cpp orbit_drift_test.cpp
  LIBS gyrophase_portrait gyrophase_pipeline)
