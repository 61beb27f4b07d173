# The record's cost (docs/performance.md "The record"): app/'s record and trace code compiled in.
add_executable(record_bench record_bench.cpp ${PROJECT_SOURCE_DIR}/app/record_output.cpp
  ${PROJECT_SOURCE_DIR}/app/record_input.cpp ${PROJECT_SOURCE_DIR}/app/trace_output.cpp
  ${PROJECT_SOURCE_DIR}/app/run_command.cpp ${PROJECT_SOURCE_DIR}/app/progress_bar.cpp)
set_target_properties(record_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(record_bench PRIVATE LABANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LABANSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(record_bench PRIVATE labansim_network labansim_exporters labansim_frontends
  CLI11::CLI11 spdlog::spdlog benchmark::benchmark labansim_warnings)
