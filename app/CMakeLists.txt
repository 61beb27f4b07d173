# app: the labansim command line. The only place that prints to stdout.
# Each subcommand lives in its own *_command.cpp and is registered from main.cpp.
file(GLOB LABANSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(labansim ${LABANSIM_APP_SOURCES})
set_target_properties(labansim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(labansim PRIVATE labansim_body CLI11::CLI11 spdlog::spdlog labansim_warnings)
foreach(lib labansim_messages labansim_notation labansim_frontends labansim_actors labansim_monitor labansim_network labansim_exporters labansim_study labansim_serve)
  if(TARGET ${lib})
    target_link_libraries(labansim PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(labansim PRIVATE LABANSIM_VERSION="${PROJECT_VERSION}")
# `labansim serve` serves the viewer's files from the source tree unless --viewer says otherwise.
target_compile_definitions(labansim PRIVATE LABANSIM_VIEWER_DIR="${PROJECT_SOURCE_DIR}/viewer")
# `labansim render --png`: librsvg (Debian's librsvg2-dev) rasterises the SVG onto cairo.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
target_link_libraries(labansim PRIVATE PkgConfig::RSVG)
