gyrophase_add_test(test_dynamics
  SOURCES orbit_drift_simulation_test.cpp
          averaged_equations_test.cpp cvode_integrator_test.cpp erk_integrator_test.cpp integrals_test.cpp
          spin_up_test.cpp stationary_regime_test.cpp free_body_test.cpp bad_input_test.cpp
          trajectory_output_test.cpp portrait_cross_test.cpp portrait_motion_test.cpp
          bounded_work_test.cpp full_rotor_test.cpp validation_test.cpp
  LIBS gyrophase_dynamics gyrophase_pipeline gyrophase_io)
gyrophase_add_test(test_serial_vector_ops SOURCES serial_vector_ops_test.cpp verner_9_8_test.cpp
  LIBS gyrophase_dynamics SUNDIALS::nvecserial)
