# The gyrophase executable: thin glue, one file per subcommand (<name>_command.cpp), each
# registered in main.cpp.
file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(gyrophase ${cli_sources})
target_link_libraries(gyrophase PRIVATE CLI11::CLI11 gyrophase_io gyrophase_warnings)
foreach(lib gyrophase_spinup gyrophase_portrait gyrophase_dynamics gyrophase_figure gyrophase_plot
            gyrophase_render gyrophase_vector gyrophase_pipeline gyrophase_sweep gyrophase_regress)
  if(TARGET ${lib})
    target_link_libraries(gyrophase PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(gyrophase PRIVATE GYROPHASE_VERSION="${PROJECT_VERSION}")
