# The viewer's tests (issue #18): the glTF export read back by the Khronos validator,
# three.js's GLTFLoader and Blender (skipped where Blender is absent); the browser test.
# Their npm packages (tests/viewer/package.json, pinned by its lock file) are installed by
# scripts/setup.sh --test into <build dir>/node-viewer.
if(TARGET labansim_exporters)
  labansim_add_test(gltf_tests SOURCES gltf_test.cpp blender_test.cpp render_test.cpp LIBS labansim_exporters)
  target_compile_definitions(gltf_tests PRIVATE
    LABANSIM_VIEWER_NODE_DIR="${PROJECT_BINARY_DIR}/node-viewer"
    LABANSIM_VIEWER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
if(TARGET labansim_serve)
  labansim_add_test(viewer_tests SOURCES browser_test.cpp LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(viewer_tests PRIVATE
    LABANSIM_VIEWER_NODE_DIR="${PROJECT_BINARY_DIR}/node-viewer"
    LABANSIM_VIEWER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
