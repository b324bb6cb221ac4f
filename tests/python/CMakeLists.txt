# The Python module with pytest (Debian's python3-pytest): oracles shared with the C++ tests,
# numpy shapes and dtypes, errors, a figure's pixel hash against the CLI's.
add_test(NAME Python.Module
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_gyrophase.py)
set_tests_properties(Python.Module PROPERTIES
  LABELS python TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:gyrophase_python>;GYROPHASE_BINARY=$<TARGET_FILE:gyrophase>;GYROPHASE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
