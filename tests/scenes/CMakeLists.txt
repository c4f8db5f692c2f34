tumble_test_suite(tumble_scene_tests
  scene_build_test.cpp
  scene_catalog_test.cpp
  scene_contents_test.cpp
  scene_errors_test.cpp
  scene_limits_test.cpp
  scene_names_test.cpp
  scene_round_trip_test.cpp
  scene_tutorial_test.cpp
  cli_terminal_text_test.cpp
  settings_doc_test.cpp
  ${PROJECT_SOURCE_DIR}/demos/settings_table.cpp
  ${PROJECT_SOURCE_DIR}/demos/terminal_text.cpp
)
target_link_libraries(tumble_scene_tests PRIVATE tumble_scene_catalog)
target_include_directories(tumble_scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
  ${PROJECT_SOURCE_DIR}/demos)
target_compile_definitions(tumble_scene_tests PRIVATE
  TUMBLE_SCENES_DIR="${PROJECT_SOURCE_DIR}/demos/scenes"
  TUMBLE_API_DOC="${PROJECT_SOURCE_DIR}/docs/api.md")
# The command-line tests run the real executable, so they exist only where it is built.
if(TARGET tumble)
  target_sources(tumble_scene_tests PRIVATE scene_cli_test.cpp)
  target_compile_definitions(tumble_scene_tests PRIVATE TUMBLE_CLI="$<TARGET_FILE:tumble>")
  add_dependencies(tumble_scene_tests tumble)
endif()

# The large scene files of scene_limits_test read in a few seconds; a read that hangs (parsing
# that is no longer linear, say) is stopped instead of stalling the run. The discovered tests exist
# only once ctest reads the list gtest_discover_tests wrote, so the timeout is set by a file that
# ctest reads after it, from that list (tumble_scene_tests_TESTS).
set(scene_limits_timeout ${CMAKE_CURRENT_BINARY_DIR}/scene_limits_timeout.cmake)
file(WRITE ${scene_limits_timeout}
  "foreach(test IN LISTS tumble_scene_tests_TESTS)\n"
  "  if(test MATCHES \"^SceneLimits\\\\.\")\n"
  "    set_tests_properties(\${test} PROPERTIES TIMEOUT 120)\n"
  "  endif()\n"
  "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${scene_limits_timeout})
