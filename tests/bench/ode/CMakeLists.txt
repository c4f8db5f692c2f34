# The Open Dynamics Engine as a benchmark peer, from the system's package (Debian: libode-dev).
# Absent, it is left out with a message and nothing is defined, so the harness runs the others.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ODE QUIET IMPORTED_TARGET ode)
endif()
if(NOT ODE_FOUND)
  message(STATUS "tumble_bench: ODE not found (pkg-config ode); the ode adapter is not built")
  return()
endif()

# The headers pick their precision from dIDESINGLE/dIDEDOUBLE; a mismatch with the library would
# silently reinterpret every dReal, so the build refuses one rather than benchmark garbage.
pkg_get_variable(ODE_PRECISION ode precision)
if(ODE_PRECISION STREQUAL "dDOUBLE")
  set(ODE_PRECISION_DEFINITION dIDEDOUBLE)
elseif(ODE_PRECISION STREQUAL "dSINGLE")
  message(STATUS
    "tumble_bench: ODE ${ODE_VERSION} is single precision; the ode adapter is not built")
  return()
else()
  message(STATUS "tumble_bench: ODE ${ODE_VERSION} does not state its precision; assuming double")
  set(ODE_PRECISION_DEFINITION dIDEDOUBLE)
endif()
message(STATUS
  "tumble_bench: ODE ${ODE_VERSION} (${ODE_PRECISION}) found; the ode adapter is built")

# The peer's headers are SYSTEM so that their warnings do not drown ours.
add_library(ode_peer INTERFACE)
target_include_directories(ode_peer SYSTEM INTERFACE ${ODE_INCLUDE_DIRS})
target_compile_definitions(ode_peer INTERFACE ${ODE_PRECISION_DEFINITION})
target_link_libraries(ode_peer INTERFACE PkgConfig::ODE)

add_library(bench_ode STATIC
  ode_adapter.cpp
  ode_cone_mesh.cpp
  ode_contact_reduction.cpp
  ode_presets.cpp)
target_link_libraries(bench_ode PUBLIC bench_common PRIVATE ode_peer)

# bench_smoke's checks of this adapter's conventions.
add_library(bench_ode_checks STATIC ode_checks.cpp)
target_link_libraries(bench_ode_checks PRIVATE bench_smoke_checks bench_ode)
target_include_directories(bench_ode_checks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
