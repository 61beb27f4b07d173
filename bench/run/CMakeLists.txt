# Whole runs of `labansim run` as a user runs it: a child process per run (bench/run/README.md).
add_executable(run_bench run_bench.cpp)
set_target_properties(run_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(run_bench PRIVATE LABANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             LABANSIM_BINARY="$<TARGET_FILE:labansim>")
target_link_libraries(run_bench PRIVATE benchmark::benchmark labansim_warnings)
add_dependencies(run_bench labansim)

# The record's cost (docs/performance.md "The record"): app/'s record and trace code compiled in.
set(LABANSIM_RECORD_BENCH_APP record_output record_input trace_output prepare_run input_file
    budget run_checks)
list(TRANSFORM LABANSIM_RECORD_BENCH_APP PREPEND ${PROJECT_SOURCE_DIR}/app/)
list(TRANSFORM LABANSIM_RECORD_BENCH_APP APPEND .cpp)
add_executable(record_bench record_bench.cpp ${LABANSIM_RECORD_BENCH_APP})
set_target_properties(record_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(record_bench PRIVATE LABANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LABANSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(record_bench PRIVATE labansim_network labansim_exporters labansim_frontends
  CLI11::CLI11 spdlog::spdlog benchmark::benchmark labansim_warnings)
