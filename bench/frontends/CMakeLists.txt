# Reading speed of the front ends (docs/performance.md "Reading gestures and LED scores").
add_executable(frontends_bench read_bench.cpp)
target_link_libraries(frontends_bench PRIVATE labansim_frontends benchmark::benchmark
  labansim_warnings)
target_compile_definitions(frontends_bench PRIVATE LABANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LABANSIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
set_target_properties(frontends_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
