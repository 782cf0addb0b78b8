# bench_render: frames per second of the renderer alone and with H.264 encoding, at 720p.
# A benchmark, never a test: run it by hand (build/bin/bench_render).
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE vtolsim::render benchmark::benchmark)
target_compile_options(bench_render PRIVATE ${VTOL_WARNINGS})
