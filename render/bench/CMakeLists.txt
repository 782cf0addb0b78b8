# bench_render: frames per second of the renderer alone and with H.264 encoding, at 720p.
# A benchmark, never a test: run it by hand (build/bin/bench_render). Its log is the render
# tests' fixture (tests/render/synthetic_log.h), not part of the renderer.
set(VTOL_RENDER_FIXTURES "${CMAKE_SOURCE_DIR}/tests/render")
add_executable(bench_render bench_render.cpp "${VTOL_RENDER_FIXTURES}/synthetic_log.cpp")
target_include_directories(bench_render PRIVATE "${VTOL_RENDER_FIXTURES}")
target_link_libraries(bench_render PRIVATE vtolsim::render benchmark::benchmark fmt::fmt)
target_compile_options(bench_render PRIVATE ${VTOL_WARNINGS})

# bench_anchor: the bare OSMesa anchor, raw OpenGL in the renderer's context and nothing else
# of it, so that the renderer's speed can be stated as a ratio to it (scripts/render_speed.sh).
add_executable(bench_anchor bench_anchor.cpp)
target_link_libraries(bench_anchor PRIVATE vtolsim::render benchmark::benchmark)
target_compile_options(bench_anchor PRIVATE ${VTOL_WARNINGS})
