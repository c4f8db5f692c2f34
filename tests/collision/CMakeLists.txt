add_executable(tumble_collision_tests
  bad_input_test.cpp
  broadphase_test.cpp
  collision_state_test.cpp
  narrow_phase_test.cpp
  near_touching_test.cpp
  pair_cache_test.cpp
  manifold_update_test.cpp
  public_headers_test.cpp
  ray_cast_test.cpp
  speculative_motion_test.cpp
)
target_link_libraries(tumble_collision_tests PRIVATE tumble::collision tumble_options GTest::gtest_main)
target_include_directories(tumble_collision_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The collision suite builds without the engine, so it has a precompiled header of its own.
tumble_precompile_headers(tumble_collision_tests <gtest/gtest.h>
  <tumble/collision/collision_world.h>)
gtest_discover_tests(tumble_collision_tests DISCOVERY_TIMEOUT 60)
