# GoogleTest suite, mirroring the source folders. Each tests/<part>/CMakeLists.txt adds its
# executables with labansim_add_test().
include(GoogleTest)

# labansim_add_test(NAME SOURCES... LIBS libs...)
function(labansim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main labansim_warnings)
  target_compile_definitions(${name} PRIVATE
    LABANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LABANSIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    LABANSIM_BINARY="$<TARGET_FILE:labansim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(part support body messages notation frontends actors monitor progression network exporters app robustness viewer serve)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST LABANSIM_SKIP_PARTS)
    add_subdirectory(${part})
  endif()
endforeach()
