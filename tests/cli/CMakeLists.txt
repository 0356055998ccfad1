abrade_test(cli_bad_input unit SOURCES test_bad_input.cpp)
abrade_test(cli_commands unit SOURCES test_commands.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_bad_input abrade)
add_dependencies(cli_commands abrade)
