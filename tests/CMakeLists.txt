find_package(GTest REQUIRED)
include(GoogleTest)

# The suites that link the engine share one precompiled header (tumble_precompile_headers in the
# top-level CMakeLists.txt), compiled once by a target of its own.
if(TUMBLE_PRECOMPILE_HEADERS)
  add_library(tumble_test_headers OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/precompiled.cpp)
  target_link_libraries(tumble_test_headers PRIVATE tumble::engine tumble_options GTest::gtest)
  tumble_precompile_headers(tumble_test_headers <gtest/gtest.h> <tumble/world.h>)
endif()

# One executable per suite keeps failures easy to place and lets ctest run suites in parallel.
function(tumble_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tumble::engine tumble_options GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  tumble_precompile_headers(${name} REUSE_FROM tumble_test_headers)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# The scene tests enumerate the demos' scene catalogue; a build without the demos still has it.
if(NOT TARGET tumble_scene_catalog)
  add_subdirectory(${PROJECT_SOURCE_DIR}/demos/catalog ${PROJECT_BINARY_DIR}/demos/catalog)
endif()

tumble_test_suite(tumble_unit_tests
  unit/mass_properties_test.cpp
  unit/quaternion_test.cpp
  unit/bad_input_test.cpp
  unit/body_id_test.cpp
  unit/mass_limits_test.cpp
  unit/invariant_test.cpp
)
target_link_libraries(tumble_unit_tests PRIVATE tumble_internal)

tumble_test_suite(tumble_dynamics_tests
  dynamics/forces_test.cpp
  dynamics/rotation_update_test.cpp
  dynamics/dzhanibekov_test.cpp
  dynamics/free_flight_test.cpp
  dynamics/linear_motion_test.cpp
  dynamics/world_collision_test.cpp
  dynamics/friction_test.cpp
  dynamics/impact_test.cpp
  dynamics/stacking_test.cpp
  dynamics/bounce_test.cpp
  dynamics/rolling_resistance_test.cpp
  dynamics/sleep_test.cpp
  dynamics/closed_box_test.cpp
  dynamics/step_limits_test.cpp
  dynamics/step_profile_test.cpp
  dynamics/friction_cone_test.cpp
  dynamics/elastic_chain_test.cpp
  dynamics/push_out_test.cpp
  dynamics/pile_rest_test.cpp
  dynamics/contact_cache_test.cpp
)
# dzhanibekov_test compares with the catalogue's RK4 reference for torque-free rotation.
target_link_libraries(tumble_dynamics_tests PRIVATE tumble_scene_catalog)
add_subdirectory(collision)
add_subdirectory(scenes)
# Benchmarks are programs run by hand (docs/benchmarks.md), never by ctest.
if(TUMBLE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(module)
# The viewer tests need the viewer, which is built only where GLFW, OpenGL and ImGui are found.
if(TARGET tumble-viewer)
  add_subdirectory(viewer)
endif()
