# Bullet for the speed-against-error benchmark, from the system's package (Debian libbullet-dev).
# The double-precision build is preferred: Tumble and the spec are double throughout, so a float
# Bullet would add its own rounding to every error the benchmark measures.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(TUMBLE_BENCH_BULLET QUIET IMPORTED_TARGET bullet-float64)
  if(NOT TUMBLE_BENCH_BULLET_FOUND)
    pkg_check_modules(TUMBLE_BENCH_BULLET QUIET IMPORTED_TARGET bullet)
  endif()
endif()
if(NOT TUMBLE_BENCH_BULLET_FOUND)
  message(STATUS "tumble_bench: Bullet not found (pkg-config bullet-float64 or bullet), left out")
  return()
endif()
message(STATUS
  "tumble_bench: Bullet ${TUMBLE_BENCH_BULLET_VERSION} (${TUMBLE_BENCH_BULLET_LIBRARIES})")

add_library(bench_bullet STATIC
  bullet_adapter.cpp
  bullet_settings.cpp
  bullet_shapes.cpp
  bullet_world.cpp)
target_include_directories(bench_bullet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# An imported target's include directories are SYSTEM, so Bullet's warnings stay out of ours; its
# BT_USE_DOUBLE_PRECISION travels with it to every file that includes Bullet.
target_link_libraries(bench_bullet PUBLIC bench_common PRIVATE PkgConfig::TUMBLE_BENCH_BULLET)

# bench_smoke's checks of this adapter's collision margins.
add_library(bench_bullet_checks STATIC bullet_checks.cpp)
target_include_directories(bench_bullet_checks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_bullet_checks PRIVATE bench_smoke_checks bench_bullet
  PkgConfig::TUMBLE_BENCH_BULLET)
