file(GLOB LABANSIM_MONITOR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER LABANSIM_MONITOR_TESTS EXCLUDE REGEX "/contact_[^/]*_test\\.cpp$")
if(LABANSIM_MONITOR_TESTS AND TARGET labansim_monitor)
  labansim_add_test(monitor_tests SOURCES ${LABANSIM_MONITOR_TESTS} LIBS labansim_monitor)
endif()
# §5.2 contact processing: the steps, the compile, the delegates, and whole scores.
file(GLOB LABANSIM_CONTACT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/contact_*_test.cpp)
if(LABANSIM_CONTACT_TESTS AND TARGET labansim_network AND TARGET labansim_notation)
  # They run whole scores through the network (contact_run.hpp).
  labansim_add_test(contact_tests SOURCES ${LABANSIM_CONTACT_TESTS}
                    LIBS labansim_network labansim_notation)
endif()
