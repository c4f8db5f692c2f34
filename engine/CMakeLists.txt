# Header-only and used by the scene reader and writer alone, so it stays out of the interface.
find_package(nlohmann_json 3 REQUIRED)

add_library(tumble_engine
  src/body.cpp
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
