# The scene catalogue (docs/scenes.md#catalogue): the CLI, the viewer, the scene tests and the
# benchmark all enumerate it, so it builds whenever the demos or the tests do.
add_library(tumble_scene_catalog STATIC
  scene_catalog.cpp
  scene_builders.cpp
  python_random.cpp
  showcase_scenes.cpp
  stacking_scenes.cpp
  contact_scenes.cpp
  rotation_scenes.cpp
  pile_scenes.cpp
)
tumble_precompile_headers(tumble_scene_catalog <tumble/world.h>)
target_include_directories(tumble_scene_catalog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tumble_scene_catalog PUBLIC tumble::engine PRIVATE tumble_options)
