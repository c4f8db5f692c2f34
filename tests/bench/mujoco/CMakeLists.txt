# MuJoCo beside Tumble in the speed-against-error benchmark. Debian's libmujoco-dev ships a CMake
# package (mujoco::mujoco), but it names /usr/include/libqhull_r, which only libqhull-dev
# provides and which MuJoCo's public headers never include; a target naming a missing folder
# fails CMake's generate step, so such a package is passed over for a plain header and library
# search.
find_package(mujoco CONFIG QUIET)
set(_mujoco_config_usable FALSE)
if(TARGET mujoco::mujoco)
  set(_mujoco_config_usable TRUE)
  get_target_property(_mujoco_config_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  foreach(_dir IN LISTS _mujoco_config_includes)
    if(NOT EXISTS "${_dir}")
      set(_mujoco_config_usable FALSE)
    endif()
  endforeach()
endif()
if(_mujoco_config_usable)
  set(TUMBLE_BENCH_MUJOCO_TARGET mujoco::mujoco)
else()
  find_path(TUMBLE_BENCH_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(TUMBLE_BENCH_MUJOCO_LIBRARY mujoco)
  if(TUMBLE_BENCH_MUJOCO_INCLUDE_DIR AND TUMBLE_BENCH_MUJOCO_LIBRARY)
    add_library(tumble_bench_mujoco_peer UNKNOWN IMPORTED)
    set_target_properties(tumble_bench_mujoco_peer PROPERTIES
      IMPORTED_LOCATION "${TUMBLE_BENCH_MUJOCO_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${TUMBLE_BENCH_MUJOCO_INCLUDE_DIR}")
    set(TUMBLE_BENCH_MUJOCO_TARGET tumble_bench_mujoco_peer)
  endif()
endif()

if(NOT TUMBLE_BENCH_MUJOCO_TARGET)
  message(STATUS "tumble_bench: MuJoCo not found (libmujoco-dev); the mujoco adapter is not built")
  return()
endif()

# The peer's headers are not held to our warning flags.
get_target_property(_mujoco_includes ${TUMBLE_BENCH_MUJOCO_TARGET} INTERFACE_INCLUDE_DIRECTORIES)

add_library(bench_mujoco STATIC
  mujoco_adapter.cpp
  mujoco_presets.cpp
  contact_materials.cpp
  mjcf_writer.cpp)
target_include_directories(bench_mujoco SYSTEM PRIVATE ${_mujoco_includes})
target_link_libraries(bench_mujoco PUBLIC bench_common PRIVATE ${TUMBLE_BENCH_MUJOCO_TARGET})
message(STATUS "tumble_bench: the mujoco adapter is built")

# bench_smoke's checks of this adapter's conventions and limits.
add_library(bench_mujoco_checks STATIC mujoco_checks.cpp)
target_link_libraries(bench_mujoco_checks PRIVATE bench_smoke_checks bench_mujoco)
