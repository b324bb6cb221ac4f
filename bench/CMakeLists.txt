# Google Benchmark suites: one executable per module, added as modules land.
foreach(module spinup portrait dynamics render vector)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
