labansim_add_test(app_tests SOURCES run_command_test.cpp progress_test.cpp contact_run_test.cpp
  study_command_test.cpp
  signal_test.cpp
  ../../app/progress_bar.cpp LIBS labansim_messages labansim_support nlohmann_json::nlohmann_json)
add_dependencies(app_tests labansim)
labansim_add_test(record_cli_tests SOURCES record_cli_test.cpp LIBS labansim_actors)
add_dependencies(record_cli_tests labansim)
