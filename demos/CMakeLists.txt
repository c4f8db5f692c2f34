add_subdirectory(catalog)

# The command-line parsing `tumble` and tumble-viewer share: CLI11 underneath, the project's
# wording on top, and a flag per world setting from its field table.
find_package(CLI11 REQUIRED)
add_library(tumble_command_line STATIC
  command_args.cpp
  command_options.cpp
  setting_flags.cpp
)
target_include_directories(tumble_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tumble_command_line PUBLIC tumble::engine CLI11::CLI11 PRIVATE tumble_options)

add_executable(tumble
  tumble_cli.cpp
  csv_recorder.cpp
  output_files.cpp
  progress_bar.cpp
  run_command.cpp
  run_options.cpp
  scene_files.cpp
  settings_table.cpp
  terminal_text.cpp
)
target_link_libraries(tumble PRIVATE tumble::engine tumble_scene_catalog tumble_command_line
  tumble_options)
tumble_precompile_headers(tumble <tumble/world.h>)
# Built-in scenes are read from the source tree, so an edited .json runs without a rebuild.
target_compile_definitions(tumble PRIVATE TUMBLE_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")

# The viewer (GLFW, OpenGL 3.3 core, Dear ImGui) and the renderer behind `tumble run --png`.
# Debian's libimgui-dev ships the GLFW and OpenGL3 backends as example sources only, so they are
# compiled from where the package puts them.
find_package(glfw3 3.3 QUIET)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL QUIET)
find_package(PNG QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
endif()
set(TUMBLE_IMGUI_BACKENDS "/usr/share/doc/libimgui-dev/examples/backends"
    CACHE PATH "Folder with Dear ImGui's imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp")
find_path(TUMBLE_IMGUI_BACKEND_HEADERS imgui_impl_glfw.h PATH_SUFFIXES imgui/backends)

set(viewer_missing "")
if(NOT glfw3_FOUND)
  list(APPEND viewer_missing "glfw3 (libglfw3-dev)")
endif()
if(NOT OPENGL_FOUND)
  list(APPEND viewer_missing "OpenGL (libgl-dev)")
endif()
if(NOT PNG_FOUND)
  list(APPEND viewer_missing "libpng (libpng-dev)")
endif()
if(NOT IMGUI_FOUND)
  list(APPEND viewer_missing "Dear ImGui (libimgui-dev)")
endif()
if(NOT TUMBLE_IMGUI_BACKEND_HEADERS OR
   NOT EXISTS "${TUMBLE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp" OR
   NOT EXISTS "${TUMBLE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp")
  list(APPEND viewer_missing "the ImGui backend sources in TUMBLE_IMGUI_BACKENDS=${TUMBLE_IMGUI_BACKENDS}")
endif()

if(viewer_missing)
  list(JOIN viewer_missing ", " viewer_missing_text)
  message(STATUS "tumble-viewer: not built, missing ${viewer_missing_text}; "
                 ".ci/install-deps installs them. `tumble run --png` will say it is unavailable.")
  target_sources(tumble PRIVATE viewer/snapshot_unavailable.cpp)
  return()
endif()
message(STATUS "tumble-viewer: building (ImGui backends from ${TUMBLE_IMGUI_BACKENDS})")

# Everything that draws, shared by the viewer and `tumble run --png`.
add_library(tumble_render STATIC
  viewer/debug_lines.cpp
  viewer/frame_capture.cpp
  viewer/gl_window.cpp
  viewer/orbit_camera.cpp
  viewer/palette.cpp
  viewer/png_writer.cpp
  viewer/renderer.cpp
  viewer/shader.cpp
  viewer/shape_mesh.cpp
  viewer/snapshot.cpp
)
target_link_libraries(tumble_render
  PUBLIC tumble::engine glfw OpenGL::GL
  PRIVATE tumble_options PNG::PNG)
tumble_precompile_headers(tumble_render <tumble/world.h>)
target_link_libraries(tumble PRIVATE tumble_render)

# The ImGui backends are third-party code: built without Tumble's warning flags.
add_library(tumble_imgui_backends STATIC
  ${TUMBLE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
  ${TUMBLE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
# The backend sources include their headers by bare name; the viewer includes <backends/...>.
target_include_directories(tumble_imgui_backends PRIVATE ${TUMBLE_IMGUI_BACKEND_HEADERS})
target_link_libraries(tumble_imgui_backends PUBLIC PkgConfig::IMGUI glfw OpenGL::GL ${CMAKE_DL_LIBS})

add_executable(tumble-viewer
  viewer/energy_history.cpp
  viewer/main.cpp
  viewer/panel.cpp
  viewer/setting_controls.cpp
  viewer/picking.cpp
  viewer/script_report.cpp
  viewer/viewer_app.cpp
  viewer/viewer_options.cpp
  scene_files.cpp
  terminal_text.cpp
)
target_link_libraries(tumble-viewer PRIVATE tumble_render tumble_imgui_backends tumble_scene_catalog
  tumble_command_line tumble_options)
target_compile_definitions(tumble-viewer PRIVATE TUMBLE_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
tumble_precompile_headers(tumble-viewer <tumble/world.h>)
