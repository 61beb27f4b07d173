labansim_add_test(app_tests SOURCES run_command_test.cpp LIBS labansim_support nlohmann_json::nlohmann_json)
add_dependencies(app_tests labansim)
