# Polynomials, regulators, suspension channels, closed-loop stability. The CGAL root isolation
# lives in its own small library so that only one translation unit includes CGAL; it refines
# roots with Polynomial's own evaluation, so the polynomial is a library below both.
add_library(gyrophase_polynomial STATIC polynomial.cpp)
target_include_directories(gyrophase_polynomial PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_polynomial PUBLIC Eigen3::Eigen PRIVATE gyrophase_warnings)

add_library(gyrophase_real_roots STATIC real_roots.cpp)
target_include_directories(gyrophase_real_roots PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_real_roots PUBLIC gyrophase_polynomial
                                           PRIVATE gyrophase_cgal gyrophase_warnings)

add_library(gyrophase_model STATIC
  regulator.cpp
  channel.cpp
  suspension.cpp
  stability.cpp
  validity.cpp
  energy.cpp
  state_space.cpp)
target_include_directories(gyrophase_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_model PUBLIC Eigen3::Eigen gyrophase_polynomial gyrophase_real_roots
                                      PRIVATE gyrophase_warnings gyrophase_inner_loop)
