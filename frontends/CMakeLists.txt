# frontends: readers of notations other than the score language, each into messages::Program
# (Microsoft LabanotationSuite gestures, LED .lbn scores), and the one entry point that picks
# the reader of a file. Depends on messages (and body's conventions through it), notation (the
# score language and the validator) and support; prints nothing.
add_library(labansim_frontends
  read_program.cpp
  json_tree.cpp
  numbers.cpp
  directions.cpp
  gesture_reader.cpp
  gesture_geometry.cpp
  gesture_compile.cpp
  led_score.cpp
  led_compile.cpp
  led_presigns.cpp
  led_turns.cpp
  led_contacts.cpp
)
target_include_directories(labansim_frontends PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(labansim_frontends PUBLIC labansim_messages labansim_notation labansim_support
  PRIVATE nlohmann_json::nlohmann_json labansim_warnings)
