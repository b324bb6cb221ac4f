# The Python module `gyrophase` (pybind11): scenes, the spin-up analysis, portraits, orbits,
# simulations, drift and figures as Python objects with numpy arrays (module.cpp). Built when
# Debian's python3-dev and pybind11-dev are found (GYROPHASE_PYTHON); tests in tests/python.
pybind11_add_module(gyrophase_python MODULE module.cpp)
set_target_properties(gyrophase_python PROPERTIES OUTPUT_NAME gyrophase)
target_compile_definitions(gyrophase_python PRIVATE GYROPHASE_VERSION="${PROJECT_VERSION}")
target_link_libraries(gyrophase_python PRIVATE gyrophase_pipeline gyrophase_sweep gyrophase_io gyrophase_regress
                                               gyrophase_warnings)
install(TARGETS gyrophase_python
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
