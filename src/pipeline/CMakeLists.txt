# The one room that turns a scene into the inputs of each computation (the suspension and spin,
# U2's coefficients, the simulation problem, animation samples) and into figures. The numerics
# rooms never see a Scene's adapters; the commands and the golden sets share these.
add_library(gyrophase_pipeline STATIC
  scene_suspension.cpp scene_validity.cpp scene_energy.cpp scene_problem.cpp animation.cpp
  figure_request.cpp scene_figures.cpp scene_drift.cpp)
target_include_directories(gyrophase_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_pipeline
  PUBLIC gyrophase_plot gyrophase_render gyrophase_dynamics gyrophase_portrait gyrophase_spinup
  PRIVATE gyrophase_warnings)
