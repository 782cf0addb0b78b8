# vtolsim: main.cpp and one cmd_<name>.cpp per subcommand, over vtolsim_cli (common.cpp). It
# links no part of the renderer: `vtolsim render` and `run --video` run vtolsim-render, built
# beside it from render_main.cpp and cmd_render.cpp (cli/renderer_process.h). Both go to bin/,
# beside share/vtolsim (base/data_dir.h), in the build tree as once installed.
file(GLOB VTOLSIM_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER VTOLSIM_SOURCES EXCLUDE REGEX
     "/(common|cmd_render|render_main|renderer_process|video_args)\\.cpp$")
# What both programs share (cli/common.h, and with the renderer cli/video_args.h), compiled once.
add_library(vtolsim_cli STATIC common.cpp)
target_link_libraries(vtolsim_cli PUBLIC vtolsim::io CLI11::CLI11 fmt::fmt)
target_compile_options(vtolsim_cli PRIVATE ${VTOL_WARNINGS} ${VTOL_NO_FUZZ_COVERAGE})
add_executable(vtolsim ${VTOLSIM_SOURCES})
target_link_libraries(vtolsim PRIVATE vtolsim_cli vtolsim::plot vtolsim::study vtolsim::report Threads::Threads)
target_compile_options(vtolsim PRIVATE ${VTOL_WARNINGS} ${VTOL_NO_FUZZ_COVERAGE})
set(VTOL_TOOLS vtolsim)
# The renderer is optional at build time so the simulation builds on its own.
if(TARGET vtolsim_render AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_render.cpp")
  target_sources(vtolsim_cli PRIVATE video_args.cpp)
  # Header-only camera names and video defaults (render/camera_kind.h,
  # render/video_defaults.h), for run's video options (cli/video_args.h).
  target_include_directories(vtolsim_cli PUBLIC "${CMAKE_SOURCE_DIR}")
  target_sources(vtolsim PRIVATE renderer_process.cpp)
  target_compile_definitions(vtolsim PRIVATE VTOL_HAVE_RENDER=1)
  add_executable(vtolsim-render render_main.cpp cmd_render.cpp)
  target_link_libraries(vtolsim-render PRIVATE vtolsim_cli vtolsim::render Threads::Threads)
  target_compile_options(vtolsim-render PRIVATE ${VTOL_WARNINGS} ${VTOL_NO_FUZZ_COVERAGE})
  add_dependencies(vtolsim vtolsim-render)
  list(APPEND VTOL_TOOLS vtolsim-render)
endif()
install(TARGETS ${VTOL_TOOLS} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
