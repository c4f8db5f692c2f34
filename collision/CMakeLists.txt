find_package(fcl 0.7 REQUIRED)
find_package(TBB REQUIRED)

add_library(tumble_collision
  src/aabb.cpp
  src/broadphase.cpp
  src/broadphase_grid.cpp
  src/closed_form.cpp
  src/collision_world.cpp
  src/collision_world_state.cpp
  src/fcl_adapter.cpp
  src/manifold.cpp
  src/manifold_build.cpp
  src/manifold_reduce.cpp
  src/narrow_phase.cpp
  src/pair_cache.cpp
  src/normal_refinement.cpp
  src/ray_cast.cpp
  src/separation_bound.cpp
  src/shape.cpp
  src/validation.cpp
  src/workers.cpp
)
add_library(tumble::collision ALIAS tumble_collision)
tumble_precompile_headers(tumble_collision <tumble/collision/collision_world.h>)
# Headers Tumble's own libraries share but callers never see (tumble/internal/*.h): the argument
# checks both word their errors with. Not installed, and linked through BUILD_INTERFACE only.
add_library(tumble_internal INTERFACE)
target_include_directories(tumble_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
set_target_properties(tumble_collision PROPERTIES EXPORT_NAME collision OUTPUT_NAME tumble_collision)
target_include_directories(tumble_collision PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(tumble_collision PUBLIC cxx_std_20)
# FCL (and libccd behind it) stay private: no public header includes them, and only
# src/fcl_adapter.cpp does. oneTBB likewise, behind src/workers.cpp.
target_link_libraries(tumble_collision
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:tumble_options> $<BUILD_INTERFACE:tumble_internal> fcl TBB::tbb)
