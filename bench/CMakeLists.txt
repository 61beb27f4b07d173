# Google Benchmark programs, one subfolder per part; figures go in docs/performance.md.
foreach(part body notation frontends actors monitor app run)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
