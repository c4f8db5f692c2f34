# Header-only and used by the scene reader and writer alone, so it stays out of the interface.
find_package(nlohmann_json 3 REQUIRED)
# Header-only, and only the contact solver's lane kernel includes it. Its headers are all it
# needs: Debian's xsimd target also asks to link a library "xtl", which is header-only too.
find_package(xsimd 8 REQUIRED)
get_target_property(tumble_xsimd_includes xsimd INTERFACE_INCLUDE_DIRECTORIES)

add_library(tumble_engine
  src/body.cpp
  src/contact_lanes.cpp
  src/contact_cache.cpp
  src/contact_solver.cpp
  src/field_table.cpp
  src/integrators.cpp
  src/mass_properties.cpp
  src/scene_build.cpp
  src/scene_reader.cpp
  src/scene_writer.cpp
  src/snapshot.cpp
  src/snapshot_codec.cpp
  src/world.cpp
  src/world_step.cpp
  src/world_sleep.cpp
)
add_library(tumble::engine ALIAS tumble_engine)
tumble_precompile_headers(tumble_engine <tumble/world.h>)
set_target_properties(tumble_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME tumble_engine)
target_include_directories(tumble_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(tumble_engine PUBLIC cxx_std_20)
target_link_libraries(tumble_engine
  PUBLIC tumble::collision Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:tumble_options> $<BUILD_INTERFACE:tumble_internal>
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_include_directories(tumble_engine SYSTEM PRIVATE ${tumble_xsimd_includes})

# The contact solver's lane kernel is compiled once for the baseline instruction set and, on
# x86-64, once more for AVX2 and once more for AVX2 on AVX-512VL's registers, of which
# laneKernels() picks the best the processor has. All round as the scalar pass does because
# tumble_options turns contraction off: no fused multiply-add.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 TUMBLE_HAVE_MAVX2)
check_cxx_compiler_flag("-mavx512f -mavx512vl" TUMBLE_HAVE_MAVX512VL)
if(TUMBLE_HAVE_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(tumble_engine PRIVATE src/contact_lanes_avx2.cpp)
  set_source_files_properties(src/contact_lanes_avx2.cpp
    PROPERTIES COMPILE_OPTIONS -mavx2 SKIP_PRECOMPILE_HEADERS ON)
  set_property(SOURCE src/contact_lanes.cpp APPEND PROPERTY COMPILE_DEFINITIONS TUMBLE_LANES_AVX2=1)
  if(TUMBLE_HAVE_MAVX512VL)
    target_sources(tumble_engine PRIVATE src/contact_lanes_avx512vl.cpp)
    set_source_files_properties(src/contact_lanes_avx512vl.cpp
      PROPERTIES COMPILE_OPTIONS "-mavx2;-mavx512f;-mavx512vl" SKIP_PRECOMPILE_HEADERS ON)
    set_property(SOURCE src/contact_lanes.cpp APPEND PROPERTY COMPILE_DEFINITIONS
      TUMBLE_LANES_AVX512VL=1)
  endif()
endif()
