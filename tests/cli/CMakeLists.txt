# End-to-end tests of the gyrophase executable: exit statuses, messages, no partial output.
gyrophase_add_test(test_cli SOURCES cli_test.cpp figure_cli_test.cpp readme_options_test.cpp
                   file_cli_test.cpp scene_domain_cli_test.cpp drift_cli_test.cpp
                   validity_cli_test.cpp scene_set_cli_test.cpp sweep_cli_test.cpp
                   LIBS nlohmann_json::nlohmann_json gyrophase_io)
target_compile_definitions(test_cli PRIVATE GYROPHASE_BINARY="$<TARGET_FILE:gyrophase>")
add_dependencies(test_cli gyrophase)
