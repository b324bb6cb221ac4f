# End-to-end tests of the gyrophase executable: exit statuses, messages, no partial output.
gyrophase_add_test(test_cli SOURCES cli_test.cpp figure_cli_test.cpp readme_options_test.cpp
                   file_cli_test.cpp scene_domain_cli_test.cpp drift_cli_test.cpp
                   validity_cli_test.cpp scene_set_cli_test.cpp sweep_cli_test.cpp
                   LIBS nlohmann_json::nlohmann_json gyrophase_io)
target_compile_definitions(test_cli PRIVATE GYROPHASE_BINARY="$<TARGET_FILE:gyrophase>")
add_dependencies(test_cli gyrophase)
# cmake --install into a temporary prefix and the installed files used from there.
add_test(NAME Install.PrefixHoldsAWorkingGyrophase
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(Install.PrefixHoldsAWorkingGyrophase PROPERTIES LABELS test_cli TIMEOUT 120)
