# vtolsim: main.cpp, common.cpp and one cmd_<name>.cpp per subcommand.
file(GLOB VTOLSIM_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER VTOLSIM_SOURCES EXCLUDE REGEX "/cmd_render\\.cpp$")
add_executable(vtolsim ${VTOLSIM_SOURCES})
target_link_libraries(vtolsim PRIVATE vtol CLI11::CLI11 fmt::fmt Threads::Threads)
target_compile_options(vtolsim PRIVATE ${VTOL_WARNINGS})
# The renderer is optional at build time so the simulation builds on its own.
if(TARGET vtol_render AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_render.cpp")
  target_sources(vtolsim PRIVATE cmd_render.cpp)
  target_link_libraries(vtolsim PRIVATE vtol_render)
  target_compile_definitions(vtolsim PRIVATE VTOL_HAVE_RENDER=1)
endif()
