# Polynomials, regulators, suspension channels, closed-loop stability; the CGAL root isolation
# lives in its own small library so that only one translation unit includes CGAL.
add_library(gyrophase_real_roots STATIC real_roots.cpp)
target_include_directories(gyrophase_real_roots PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_real_roots PRIVATE gyrophase_cgal gyrophase_warnings)

add_library(gyrophase_model STATIC
  polynomial.cpp
  regulator.cpp
  channel.cpp
  suspension.cpp
  stability.cpp
  validity.cpp
  energy.cpp
  state_space.cpp)
target_include_directories(gyrophase_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_model PUBLIC Eigen3::Eigen gyrophase_real_roots
                                      PRIVATE gyrophase_warnings)
