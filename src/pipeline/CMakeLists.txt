# From a scene to a figure (numerics, then the figure builder): shared by the commands and the
# golden sets.
add_library(gyrophase_pipeline STATIC scene_figures.cpp)
target_include_directories(gyrophase_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_pipeline PUBLIC gyrophase_figure gyrophase_portrait gyrophase_spinup
                                          PRIVATE gyrophase_warnings)
