# The server under abuse (issue #18): `labansim serve` started as a user starts it, its clients
# on Boost.Beast.
if(TARGET labansim_serve)
  labansim_add_test(serve_tests SOURCES abuse_test.cpp
                    LIBS Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(serve_tests PRIVATE
    LABANSIM_VIEWER_NODE_DIR="${PROJECT_BINARY_DIR}/node-viewer")
endif()
