# vtolsim: main.cpp, common.cpp and one cmd_<name>.cpp per subcommand. It links no part of
# the renderer: `vtolsim render` and `run --video` run vtolsim-render, built beside it from
# render_main.cpp and cmd_render.cpp (cli/renderer_process.h). Both go to bin/, beside
# share/vtolsim (base/data_dir.h), in the build tree as once installed.
file(GLOB VTOLSIM_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER VTOLSIM_SOURCES EXCLUDE REGEX
     "/(cmd_render|render_main|renderer_process|video_args)\\.cpp$")
add_executable(vtolsim ${VTOLSIM_SOURCES})
target_link_libraries(vtolsim PRIVATE vtolsim::plot vtolsim::study vtolsim::report CLI11::CLI11 fmt::fmt Threads::Threads)
target_compile_options(vtolsim PRIVATE ${VTOL_WARNINGS})
set(VTOL_TOOLS vtolsim)
# The renderer is optional at build time so the simulation builds on its own.
if(TARGET vtolsim_render AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_render.cpp")
  target_sources(vtolsim PRIVATE renderer_process.cpp video_args.cpp)
  # Header-only camera names and video defaults (render/camera_kind.h,
  # render/video_defaults.h), for run's video options (cli/video_args.h).
  target_include_directories(vtolsim PRIVATE "${CMAKE_SOURCE_DIR}")
  target_compile_definitions(vtolsim PRIVATE VTOL_HAVE_RENDER=1)
  add_executable(vtolsim-render render_main.cpp cmd_render.cpp common.cpp video_args.cpp)
  target_link_libraries(vtolsim-render PRIVATE vtolsim::io vtolsim::render CLI11::CLI11 fmt::fmt
                                               Threads::Threads)
  target_compile_options(vtolsim-render PRIVATE ${VTOL_WARNINGS})
  add_dependencies(vtolsim vtolsim-render)
  list(APPEND VTOL_TOOLS vtolsim-render)
endif()
install(TARGETS ${VTOL_TOOLS} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
