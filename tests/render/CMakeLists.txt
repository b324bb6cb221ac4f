gyrophase_add_test(test_render SOURCES render_test.cpp sample_resolve_test.cpp
  LIBS gyrophase_render gyrophase_io)
gyrophase_add_test(test_render_budget SOURCES render_budget_test.cpp
  LIBS gyrophase_render)
gyrophase_add_test(test_renderer_in_background SOURCES renderer_in_background_test.cpp
  LIBS gyrophase_render)
# Its own binary: the heap reservation sets malloc's thresholds for the whole process.
gyrophase_add_test(test_huge_pages SOURCES huge_pages_test.cpp
  LIBS gyrophase_render)
