add_executable(vtolsim main.cpp common.cpp cmd_run.cpp cmd_table4.cpp)
target_link_libraries(vtolsim PRIVATE vtol CLI11::CLI11 fmt::fmt Threads::Threads)
target_compile_options(vtolsim PRIVATE ${VTOL_WARNINGS})
# The renderer is optional at build time so the simulation builds on its own.
if(TARGET vtol_render AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_render.cpp")
  target_sources(vtolsim PRIVATE cmd_render.cpp)
  target_link_libraries(vtolsim PRIVATE vtol_render)
  target_compile_definitions(vtolsim PRIVATE VTOL_HAVE_RENDER=1)
endif()
