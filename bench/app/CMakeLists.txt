# Peak memory of whole runs of the command line (docs/performance.md "Memory of long runs").
add_executable(run_memory_bench run_memory_bench.cpp)
target_link_libraries(run_memory_bench PRIVATE benchmark::benchmark labansim_warnings)
target_compile_definitions(run_memory_bench PRIVATE LABANSIM_BINARY="$<TARGET_FILE:labansim>")
set_target_properties(run_memory_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(run_memory_bench labansim)
