# vtolsim::render: the offscreen renderer. It reads flight logs and never links the flight
# core (docs/ARCHITECTURE.md: data flows one way); it writes through the shared base.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(assimp REQUIRED)

set(VTOL_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font for the overlay text")

add_library(vtolsim_render STATIC
  asset_model.cpp
  background_priority.cpp
  camera.cpp
  edge_smoothing.cpp
  flight_log.cpp
  font.cpp
  frame_farm.cpp
  frame_renderer.cpp
  frame_times.cpp
  frame_writer.cpp
  ghost.cpp
  ghost_legend.cpp
  gl_context.cpp
  gpu_model.cpp
  ground_textures.cpp
  image.cpp
  math.cpp
  overlay.cpp
  overlay_painter.cpp
  png_sequence.cpp
  progress.cpp
  render_target.cpp
  scene_programs.cpp
  shader_program.cpp
  shaders.cpp
  strip_chart.cpp
  video.cpp
  video_encoder.cpp
  windsock.cpp
  work_limits.cpp
  ycbcr.cpp
)
add_library(vtolsim::render ALIAS vtolsim_render)
target_include_directories(vtolsim_render PUBLIC "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>")
# Third-party headers are SYSTEM so that our warning flags apply to our code only.
target_include_directories(vtolsim_render SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(vtolsim_render
  PUBLIC vtolsim_base Eigen3::Eigen Threads::Threads
  PRIVATE PkgConfig::OSMESA PkgConfig::STB assimp::assimp fmt::fmt)
target_compile_options(vtolsim_render PRIVATE ${VTOL_WARNINGS})
target_compile_definitions(vtolsim_render PRIVATE
  VTOL_DEFAULT_FONT_FILE="${VTOL_FONT_FILE}")

# The asset generator: writes assets/helicopter.glb and assets/airfield.glb (committed).
add_subdirectory(assetgen)

find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT VTOL_SANITIZE)
  add_subdirectory(bench)
endif()
