# fuzz: libFuzzer targets (configure with clang and -DLABANSIM_FUZZ=ON; scripts/fuzz.sh builds
# and runs them, docs/language.md "Fuzzing" and docs/frontends.md "Fuzzing" have the runs). The
# sources under test are compiled once, with the coverage instrumentation and the sanitizers,
# into an object library every fuzzer links; one glob of the folders they read from, so that
# a new source file cannot be missing from a target.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LABANSIM_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
file(GLOB LABANSIM_FUZZ_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/support/*.cpp
  ${PROJECT_SOURCE_DIR}/body/*.cpp
  ${PROJECT_SOURCE_DIR}/messages/*.cpp
  ${PROJECT_SOURCE_DIR}/notation/*.cpp
  ${PROJECT_SOURCE_DIR}/frontends/*.cpp)
set(LABANSIM_FUZZ_FLAGS -g -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
add_library(labansim_fuzz_objects OBJECT ${LABANSIM_FUZZ_SOURCES})
target_include_directories(labansim_fuzz_objects PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(labansim_fuzz_objects PUBLIC GLM_FORCE_XYZW_ONLY)
target_compile_options(labansim_fuzz_objects PRIVATE ${LABANSIM_FUZZ_FLAGS}
  -fsanitize=fuzzer-no-link)
target_link_libraries(labansim_fuzz_objects PUBLIC Boost::headers glm::glm
  nlohmann_json::nlohmann_json labansim_warnings)
# The score's target, and the readers' from one source (the file name picks the reader).
add_executable(score_fuzzer score_fuzzer.cpp)  # the objects come with the link below
add_executable(gesture_fuzzer reader_fuzzer.cpp)
target_compile_definitions(gesture_fuzzer PRIVATE LABANSIM_FUZZ_FILE="fuzz.json")
add_executable(led_fuzzer reader_fuzzer.cpp)
target_compile_definitions(led_fuzzer PRIVATE LABANSIM_FUZZ_FILE="fuzz.lbn")
foreach(target score gesture led)
  target_include_directories(${target}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${target}_fuzzer PRIVATE ${LABANSIM_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target}_fuzzer PRIVATE labansim_fuzz_objects)
  set_target_properties(${target}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()

# The record reader (docs/record.md "Fuzzing"): the record file's reader on the objects above.
add_executable(record_fuzzer record_fuzzer.cpp ${PROJECT_SOURCE_DIR}/actors/record_file.cpp
  ${PROJECT_SOURCE_DIR}/actors/record_sink.cpp)
target_include_directories(record_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(record_fuzzer PRIVATE ${LABANSIM_FUZZ_FLAGS} -fsanitize=fuzzer)
target_link_options(record_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(record_fuzzer PRIVATE labansim_fuzz_objects xxhash)
set_target_properties(record_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
