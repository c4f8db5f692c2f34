tumble_test_suite(tumble_scene_tests
  scene_build_test.cpp
  scene_catalog_test.cpp
  scene_contents_test.cpp
  scene_errors_test.cpp
  scene_round_trip_test.cpp
  scene_tutorial_test.cpp
  cli_terminal_text_test.cpp
  ${PROJECT_SOURCE_DIR}/demos/terminal_text.cpp
)
target_include_directories(tumble_scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
  ${PROJECT_SOURCE_DIR}/demos)
target_compile_definitions(tumble_scene_tests PRIVATE
  TUMBLE_SCENES_DIR="${PROJECT_SOURCE_DIR}/demos/scenes")
# The command-line tests run the real executable, so they exist only where it is built.
if(TARGET tumble)
  target_sources(tumble_scene_tests PRIVATE scene_cli_test.cpp)
  target_compile_definitions(tumble_scene_tests PRIVATE TUMBLE_CLI="$<TARGET_FILE:tumble>")
  add_dependencies(tumble_scene_tests tumble)
endif()
