labansim_add_test(robustness_tests SOURCES mutated_scores_test.cpp odd_bodies_test.cpp
  LIBS labansim_network labansim_notation)
# Issue 23: hostile and careless input through the real binary (hostile_support.hpp).
labansim_add_test(hostile_input_tests SOURCES budget_test.cpp leftovers_test.cpp
  silent_success_test.cpp messages_test.cpp)
add_dependencies(hostile_input_tests labansim)
