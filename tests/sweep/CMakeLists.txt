# The sweep room: axes, grids, shards, the evaluation of points against closed forms,
# refinement, determinism across thread counts, parts.
gyrophase_add_test(test_sweep SOURCES sweep_axis_test.cpp sweep_run_test.cpp sweep_atlas_test.cpp
                   LIBS gyrophase_sweep)
