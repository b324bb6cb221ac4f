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

# The command line's reference, generated from its definition (cli_reference.h), and what
# `cmake --install` puts into the prefix: the binary, gyrophase(1), the bash completion, the
# scenes.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gyrophase.1 ${CMAKE_CURRENT_BINARY_DIR}/gyrophase.bash
  # (Leak checking off: under the asan preset a leak report at exit would fail the build.)
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          sh -c "'$<TARGET_FILE:gyrophase>' --man-page > gyrophase.1"
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          sh -c "'$<TARGET_FILE:gyrophase>' --bash-completion > gyrophase.bash"
  DEPENDS gyrophase
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "gyrophase(1) and the bash completion"
  VERBATIM)
add_custom_target(gyrophase_reference ALL
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/gyrophase.1 ${CMAKE_CURRENT_BINARY_DIR}/gyrophase.bash)
install(TARGETS gyrophase RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gyrophase.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gyrophase.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME gyrophase)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenes/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/gyrophase/scenes FILES_MATCHING PATTERN "*.toml")
