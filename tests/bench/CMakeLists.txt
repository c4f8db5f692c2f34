# Benchmarks: run by hand (docs/collision.md, docs/benchmarks.md), never by ctest.

# Speed of the collision pipeline, with Google Benchmark.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(tumble_collision_bench collision_bench.cpp)
  # The benchmark times the pipeline's stages one by one, so it reaches the library's private
  # headers (none of which include FCL).
  target_include_directories(tumble_collision_bench PRIVATE ${PROJECT_SOURCE_DIR}/collision/src)
  target_link_libraries(tumble_collision_bench PRIVATE tumble::collision tumble_options benchmark::benchmark)
else()
  message(STATUS "tumble_collision_bench: Google Benchmark not found, not built")
endif()

# Speed against error, Tumble beside the peer engines that are installed. A peer that is absent
# is left out with a message; the harness then runs the others.
add_library(bench_common INTERFACE)
target_include_directories(bench_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(bench_common INTERFACE Eigen3::Eigen tumble_scene_catalog tumble_options)

set(TUMBLE_BENCH_PEERS "")
foreach(peer bullet ode mujoco)
  add_subdirectory(${peer})
  if(TARGET bench_${peer})
    list(APPEND TUMBLE_BENCH_PEERS bench_${peer})
  endif()
endforeach()

# The adapters, the catalogue's scenes as specs, and one run of a scene: shared by the benchmark
# and its smoke program.
add_library(bench_harness STATIC
  common/adapters.cpp
  tumble/tumble_adapter.cpp
  tumble/tumble_presets.cpp
  harness/bench_scene.cpp
  harness/run.cpp
  harness/isolated.cpp)
target_include_directories(bench_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness
  ${CMAKE_CURRENT_SOURCE_DIR}/tumble)
target_compile_definitions(bench_harness PRIVATE TUMBLE_BENCH_TUMBLE_VERSION="${PROJECT_VERSION}")
target_link_libraries(bench_harness PUBLIC bench_common tumble::engine ${TUMBLE_BENCH_PEERS})

add_executable(tumble_bench
  harness/csv_output.cpp
  harness/scaling.cpp
  harness/main.cpp)
target_link_libraries(tumble_bench PRIVATE bench_harness)

# Every adapter over the catalogue's analytic meters, against each scene's peer tolerance; run by
# hand, not by ctest.
add_executable(bench_smoke harness/smoke.cpp)
target_link_libraries(bench_smoke PRIVATE bench_harness)
