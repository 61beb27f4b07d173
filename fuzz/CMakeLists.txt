# fuzz: libFuzzer targets (configure with clang and -DLABANSIM_FUZZ=ON; docs/language.md
# "Fuzzing" and docs/frontends.md "Fuzzing" have the commands). The sources under test are compiled into the fuzzer itself so
# that they carry the coverage instrumentation.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LABANSIM_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
add_executable(score_fuzzer
  score_fuzzer.cpp
  ${PROJECT_SOURCE_DIR}/support/diagnostic.cpp
  ${PROJECT_SOURCE_DIR}/body/skeleton.cpp
  ${PROJECT_SOURCE_DIR}/messages/rational.cpp
  ${PROJECT_SOURCE_DIR}/messages/stream.cpp
  ${PROJECT_SOURCE_DIR}/notation/lexer.cpp
  ${PROJECT_SOURCE_DIR}/notation/parser.cpp
  ${PROJECT_SOURCE_DIR}/notation/parse_instructions.cpp
  ${PROJECT_SOURCE_DIR}/notation/parse_parts.cpp
  ${PROJECT_SOURCE_DIR}/notation/parse_programs.cpp
  ${PROJECT_SOURCE_DIR}/notation/printer.cpp
  ${PROJECT_SOURCE_DIR}/notation/source_map.cpp
  ${PROJECT_SOURCE_DIR}/notation/validator.cpp
  ${PROJECT_SOURCE_DIR}/notation/validate_instructions.cpp
  ${PROJECT_SOURCE_DIR}/notation/validate_kneel.cpp
  ${PROJECT_SOURCE_DIR}/notation/validate_progression_agents.cpp
  ${PROJECT_SOURCE_DIR}/notation/score.cpp
  ${PROJECT_SOURCE_DIR}/notation/words.cpp
)
target_include_directories(score_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(score_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(score_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(score_fuzzer PRIVATE Boost::headers labansim_warnings)
set_target_properties(score_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The front ends' readers (docs/frontends.md "Fuzzing"): every source they run, the body data
# base's included (the gesture compiler reads its conventions).
file(GLOB LABANSIM_FUZZ_READERS
  ${PROJECT_SOURCE_DIR}/body/*.cpp
  ${PROJECT_SOURCE_DIR}/messages/*.cpp
  ${PROJECT_SOURCE_DIR}/notation/*.cpp
  ${PROJECT_SOURCE_DIR}/frontends/*.cpp)
foreach(reader gesture led)
  add_executable(${reader}_fuzzer ${reader}_fuzzer.cpp ${PROJECT_SOURCE_DIR}/support/diagnostic.cpp
    ${LABANSIM_FUZZ_READERS})
  target_include_directories(${reader}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${reader}_fuzzer PRIVATE GLM_FORCE_XYZW_ONLY)
  target_compile_options(${reader}_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(${reader}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${reader}_fuzzer PRIVATE Boost::headers glm::glm
    nlohmann_json::nlohmann_json labansim_warnings)
  set_target_properties(${reader}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()

# The record reader (docs/record.md "Fuzzing"): the codec, the file reader and what they use.
add_executable(record_fuzzer record_fuzzer.cpp ${PROJECT_SOURCE_DIR}/support/diagnostic.cpp
  ${PROJECT_SOURCE_DIR}/actors/record_file.cpp ${PROJECT_SOURCE_DIR}/actors/record_sink.cpp)
file(GLOB LABANSIM_FUZZ_RECORD ${PROJECT_SOURCE_DIR}/body/*.cpp ${PROJECT_SOURCE_DIR}/messages/*.cpp)
target_sources(record_fuzzer PRIVATE ${LABANSIM_FUZZ_RECORD})
target_include_directories(record_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(record_fuzzer PRIVATE GLM_FORCE_XYZW_ONLY)
target_compile_options(record_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(record_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(record_fuzzer PRIVATE Boost::headers glm::glm xxhash labansim_warnings)
set_target_properties(record_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
