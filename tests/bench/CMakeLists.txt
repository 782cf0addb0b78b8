# Benchmarks: built with the tests, never run by ctest. Run build/bin/vtol_bench.
add_executable(vtol_bench bench_outputs.cpp bench_ode_baseline.cpp bench_sim.cpp bench_startup.cpp
  bench_study.cpp)
# The ODE baseline is the one place outside src/plant/rigid_body.cpp that calls ODE.
target_link_libraries(vtol_bench PRIVATE vtolsim::study benchmark::benchmark PkgConfig::ODE)
target_compile_options(vtol_bench PRIVATE ${VTOL_WARNINGS})
target_compile_definitions(vtol_bench PRIVATE VTOL_BENCH_DATA_DIR="${CMAKE_SOURCE_DIR}"
  VTOLSIM_EXE="$<TARGET_FILE:vtolsim>")
