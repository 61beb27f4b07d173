# Whole runs of `labansim run` as a user runs it: a child process per run (bench/run/README.md).
add_executable(run_bench run_bench.cpp)
set_target_properties(run_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(run_bench PRIVATE LABANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             LABANSIM_BINARY="$<TARGET_FILE:labansim>")
target_link_libraries(run_bench PRIVATE benchmark::benchmark labansim_warnings)
add_dependencies(run_bench labansim)
