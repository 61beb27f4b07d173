file(GLOB LABANSIM_FRONTENDS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(LABANSIM_FRONTENDS_TESTS AND TARGET labansim_frontends)
  labansim_add_test(frontends_tests SOURCES ${LABANSIM_FRONTENDS_TESTS}
    LIBS labansim_frontends labansim_monitor labansim_progression labansim_network)
endif()
