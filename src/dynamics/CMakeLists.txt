# Dynamics: the averaged equations (docs/model.md §3) in vector form, RAII wrappers of SUNDIALS
# CVODE and ARKODE's ERKStep (Verner 9(8)), time histories with events. Only
# cvode_integrator.cpp, erk_integrator.cpp and serial_vector_ops.cpp include SUNDIALS headers.
add_library(gyrophase_dynamics STATIC
  averaged_equations.cpp
  cvode_integrator.cpp
  erk_integrator.cpp
  serial_vector_ops.cpp
  verner_9_8.cpp
  simulation.cpp
  stationary_regime.cpp
  full_rotor.cpp
  slow_estimate.cpp
  validation.cpp)
target_include_directories(gyrophase_dynamics PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_dynamics
  PUBLIC gyrophase_model
  PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint
          SUNDIALS::sunnonlinsolnewton gyrophase_warnings gyrophase_inner_loop)
