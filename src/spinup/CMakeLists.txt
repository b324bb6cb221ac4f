# Spin-up analysis: the spin torque Im N1(jΩ), stationary speeds, bands, closed forms.
add_library(gyrophase_spinup STATIC
  spin_torque.cpp
  spinup_analysis.cpp
  closed_forms.cpp)
target_include_directories(gyrophase_spinup PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gyrophase_spinup PUBLIC gyrophase_model PRIVATE gyrophase_warnings)
