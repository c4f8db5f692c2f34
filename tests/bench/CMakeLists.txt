# Benchmarks: run by hand (docs/collision.md, docs/benchmarks.md), never by ctest.

# Speed of the collision pipeline, with Google Benchmark.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(tumble_collision_bench collision_bench.cpp)
  # The benchmark times the pipeline's stages one by one, so it reaches the library's private
  # headers (none of which include FCL); the engine, for the contact cache that matches points.
  target_include_directories(tumble_collision_bench PRIVATE ${PROJECT_SOURCE_DIR}/collision/src)
  target_link_libraries(tumble_collision_bench PRIVATE tumble::engine tumble_options
    benchmark::benchmark)
else()
  message(STATUS "tumble_collision_bench: Google Benchmark not found, not built")
endif()

# Speed against error, Tumble beside the peer engines that are installed. A peer that is absent
# is left out with a message; the harness then runs the others.
add_library(bench_common INTERFACE)
target_include_directories(bench_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(bench_common INTERFACE Eigen3::Eigen tumble_scene_catalog tumble_options)

# A peer is a folder tests/bench/<peer> whose CMakeLists.txt defines bench_<peer> (its adapter,
# with bench::make<Peer>Adapter()) when the engine is found, and may define bench_<peer>_checks
# (bench_smoke's checks of that adapter, with bench::<peer>Checks()). Adding one is its folder and
# its name here. The list of what was built is written into C++ by configure_file rather than left
# to static registrar objects: a registrar in a static library that nothing references is dropped
# by the linker, and the order in which registrars run is unspecified; a generated call references
# each factory, so the peers' libraries stay plain static ones and the order is this list's.
set(TUMBLE_BENCH_PEERS "")
set(TUMBLE_BENCH_PEER_CHECKS "")
set(TUMBLE_BENCH_ADAPTER_DECLARATIONS "")
set(TUMBLE_BENCH_ADAPTER_CALLS "")
set(TUMBLE_BENCH_CHECKS_DECLARATIONS "")
set(TUMBLE_BENCH_CHECKS_ENTRIES "")
foreach(peer bullet ode mujoco)
  add_subdirectory(${peer})
  if(TARGET bench_${peer})
    list(APPEND TUMBLE_BENCH_PEERS bench_${peer})
    string(SUBSTRING ${peer} 0 1 _initial)
    string(SUBSTRING ${peer} 1 -1 _rest)
    string(TOUPPER ${_initial} _initial)
    set(_factory make${_initial}${_rest}Adapter)
    string(APPEND TUMBLE_BENCH_ADAPTER_DECLARATIONS
      "std::unique_ptr<EngineAdapter> ${_factory}();\n")
    string(APPEND TUMBLE_BENCH_ADAPTER_CALLS "  adapters.push_back(${_factory}());\n")
  endif()
  if(TARGET bench_${peer}_checks)
    list(APPEND TUMBLE_BENCH_PEER_CHECKS bench_${peer}_checks)
    string(APPEND TUMBLE_BENCH_CHECKS_DECLARATIONS "smoke::EngineChecks ${peer}Checks();\n")
    string(APPEND TUMBLE_BENCH_CHECKS_ENTRIES "  checks.emplace(\"${peer}\", ${peer}Checks());\n")
  endif()
endforeach()
configure_file(common/adapters.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/adapters.cpp @ONLY)
configure_file(harness/smoke_registry.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/smoke_registry.cpp @ONLY)

# The adapters, the catalogue's scenes as specs, and one run of a scene: shared by the benchmark
# and its smoke program.
add_library(bench_harness STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/adapters.cpp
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

# The checks every adapter runs, and what the peers' own checks are made of.
add_library(bench_smoke_checks STATIC
  harness/smoke_check.cpp
  harness/common_checks.cpp)
target_include_directories(bench_smoke_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_link_libraries(bench_smoke_checks PUBLIC bench_common)

# Every adapter over small scenes with analytic answers and over the catalogue's analytic meters,
# against each scene's peer tolerance; run by hand, not by ctest.
add_executable(bench_smoke harness/smoke.cpp ${CMAKE_CURRENT_BINARY_DIR}/smoke_registry.cpp)
target_link_libraries(bench_smoke PRIVATE bench_harness bench_smoke_checks
  ${TUMBLE_BENCH_PEER_CHECKS})
