# One library per module; the data flow runs one way: model -> spinup -> portrait -> dynamics
# -> figure -> render; io and cli sit on top.
foreach(module model spinup portrait dynamics io figure render pipeline animation regress cli)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt" AND NOT module IN_LIST GYROPHASE_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
