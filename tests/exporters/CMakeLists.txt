file(GLOB LABANSIM_EXPORTERS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(LABANSIM_EXPORTERS_TESTS AND TARGET labansim_exporters)
  # contact_outputs_test reads the monitor's constants (kGravity) and runs the binary.
  labansim_add_test(exporters_tests SOURCES ${LABANSIM_EXPORTERS_TESTS}
                    LIBS labansim_exporters labansim_monitor)
  # The BVH read-back test runs Node on bvh_readback.mjs with three.js, which
  # scripts/setup.sh --test installs into <build dir>/node (npm ci from this folder's lock file).
  target_compile_definitions(exporters_tests PRIVATE
    LABANSIM_NODE_DIR="${PROJECT_BINARY_DIR}/node"
    LABANSIM_EXPORTERS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
