file(GLOB LABANSIM_PROGRESSION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(LABANSIM_PROGRESSION_TESTS AND TARGET labansim_progression)
  labansim_add_test(progression_tests SOURCES ${LABANSIM_PROGRESSION_TESTS}
    LIBS labansim_network labansim_notation)
endif()
