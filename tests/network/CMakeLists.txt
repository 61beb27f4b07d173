# The network as a whole: determinism over threads and reruns, the step answers, and the
# stepping fixture (one message at a time).
file(GLOB LABANSIM_NETWORK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(LABANSIM_NETWORK_TESTS AND TARGET labansim_network)
  labansim_add_test(network_tests SOURCES ${LABANSIM_NETWORK_TESTS}
    LIBS labansim_network labansim_notation)
endif()
