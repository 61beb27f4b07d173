# labansim: movement notation simulator after Badler, O'Rourke, Smoliar, Weber (1978).
# One library target per top-level folder; dependencies run one way:
#   support <- body <- messages <- actors <- monitor, progression <- network <- serve <- app
#                      messages <- notation <- frontends (readers of other notations) <- app
#                                                                  exporters <- serve, app
cmake_minimum_required(VERSION 3.25)
project(labansim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LABANSIM_WERROR "Treat warnings as errors (CI)" OFF)
option(LABANSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LABANSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LABANSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(LABANSIM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
set(LABANSIM_SKIP_PARTS "" CACHE STRING "Parts (folders) to leave out of the build, for working on a subset")

add_library(labansim_warnings INTERFACE)
target_compile_options(labansim_warnings INTERFACE -Wall -Wextra)
if(LABANSIM_WERROR)
  target_compile_options(labansim_warnings INTERFACE -Werror)
endif()
if(LABANSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Boost.Fiber and Boost.Context linked statically: the fiber runtime's thread-local look-ups
# (`context::active()`, on every message) then need no __tls_get_addr call through the shared
# library (docs/performance.md, "Fifth round").
option(LABANSIM_STATIC_BOOST "Link Boost.Fiber and Boost.Context statically" ON)
set(Boost_USE_STATIC_LIBS ${LABANSIM_STATIC_BOOST})
find_package(Boost 1.74 REQUIRED COMPONENTS fiber context)
find_package(glm REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# labansim_folder_library(NAME DEPS...): the library of a folder whose sources are every .cpp
# in it (actors, monitor, progression, network, exporters).
function(labansim_folder_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN} PRIVATE labansim_warnings)
endfunction()

# The architecture, bottom to top. A folder joins the build when it has a CMakeLists.txt.
foreach(part support body messages notation frontends actors monitor progression network exporters serve app)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST LABANSIM_SKIP_PARTS)
    add_subdirectory(${part})
  endif()
endforeach()
if(LABANSIM_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

if(LABANSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(LABANSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
