labansim_add_test(app_tests SOURCES run_command_test.cpp contact_run_test.cpp LIBS labansim_support)
add_dependencies(app_tests labansim)
