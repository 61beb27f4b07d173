# notation: the score language front end (lexer, recursive-descent parser, validator,
# canonical printer) from text to messages::Program. Depends on messages and body/skeleton.
add_library(labansim_notation
  lexer.cpp
  parser.cpp
  parse_instructions.cpp
  parse_parts.cpp
  parse_programs.cpp
  printer.cpp
  source_map.cpp
  validator.cpp
  validate_instructions.cpp
  validate_kneel.cpp
  validate_progression_agents.cpp
  score.cpp
  words.cpp
)
target_include_directories(labansim_notation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(labansim_notation PUBLIC labansim_messages PRIVATE labansim_warnings)
