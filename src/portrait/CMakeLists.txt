# The phase portrait on the kinetic-moment sphere (docs/model.md §4) of the energy U2
# (model/energy.h): its equilibria (secular equation, CGAL root isolation through
# gyrophase_model), separatrices, the Reeb graph of orbit families, and closed orbits with
# their periods and σ drift, and the long-run σ drift along one orbit.
add_library(gyrophase_portrait STATIC
  equilibria.cpp
  level_set.cpp
  taylor_flow.cpp
  orbit.cpp
  sides.cpp
  separatrix.cpp
  reeb_graph.cpp
  orbit_family.cpp
  orbit_drift.cpp
  portrait.cpp)
target_include_directories(gyrophase_portrait PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_portrait PUBLIC gyrophase_model Eigen3::Eigen
                                         PRIVATE gyrophase_warnings)
