# One library per room; arrows run one way (each room links only rooms listed before it):
#   model                      scene types, polynomials, regulators, channels, stability, U2
#   spinup, portrait, dynamics the numerics, each linking model alone
#   figure                     the figure core: plain-data figures, styles, views, text, Image
#   plot                       figure builders: results of the numerics -> figures
#   render, vector, io         GL renderer and Cairo vector writer (figure core only); files
#   pipeline                   scene -> inputs of each computation, scene -> figures, requests
#   sweep                      parameter studies: requests, points, tidy tables, shards
#   regress                    image-hash regression testing
#   cli                        the gyrophase executable
set(gyrophase_modules model spinup portrait dynamics figure plot render vector io pipeline sweep
    regress cli)
if(GYROPHASE_PYTHON)
  list(APPEND gyrophase_modules python)
endif()
foreach(module ${gyrophase_modules})
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt" AND NOT module IN_LIST GYROPHASE_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
