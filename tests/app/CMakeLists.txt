labansim_add_test(app_tests SOURCES run_command_test.cpp progress_test.cpp
  ../../app/progress_bar.cpp LIBS labansim_messages labansim_support)
add_dependencies(app_tests labansim)
