# The viewer tests run tumble-viewer and `tumble run --png` for real on a private Xvfb server
# (Mesa's software OpenGL); .ci/install-deps installs xvfb and libgl1-mesa-dri.
find_package(PNG REQUIRED)
add_executable(tumble_viewer_tests
  viewer_test.cpp
  shape_mesh_test.cpp
  ${PROJECT_SOURCE_DIR}/demos/viewer/shape_mesh.cpp
  energy_history_test.cpp
  ${PROJECT_SOURCE_DIR}/demos/viewer/energy_history.cpp
  png_image.cpp
  viewer_process.cpp
  xvfb_display.cpp
)
target_link_libraries(tumble_viewer_tests PRIVATE tumble::engine tumble_options GTest::gtest_main PNG::PNG)
target_include_directories(tumble_viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/demos/viewer)
target_compile_definitions(tumble_viewer_tests PRIVATE
  TUMBLE_VIEWER="$<TARGET_FILE:tumble-viewer>"
  TUMBLE_CLI="$<TARGET_FILE:tumble>"
  TUMBLE_SCENES_DIR="${PROJECT_SOURCE_DIR}/demos/scenes")
add_dependencies(tumble_viewer_tests tumble-viewer tumble)
tumble_precompile_headers(tumble_viewer_tests REUSE_FROM tumble_test_headers)
# Mesa and GLFW keep allocations until exit, which LeakSanitizer would report as the viewer's.
gtest_discover_tests(tumble_viewer_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
