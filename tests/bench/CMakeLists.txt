# Benchmarks: built with the tests, never run by ctest. Run build/tests/bench/vtol_bench.
add_executable(vtol_bench bench_outputs.cpp bench_sim.cpp bench_startup.cpp)
target_link_libraries(vtol_bench PRIVATE vtol benchmark::benchmark)
target_compile_options(vtol_bench PRIVATE ${VTOL_WARNINGS})
target_compile_definitions(vtol_bench PRIVATE VTOL_BENCH_DATA_DIR="${VTOL_DATA_DIR}"
  VTOLSIM_EXE="$<TARGET_FILE:vtolsim>")
