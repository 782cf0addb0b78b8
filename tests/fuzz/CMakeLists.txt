# libFuzzer targets (VTOL_FUZZ, clang): one per parser, built with the sanitizers of the build
# (VTOL_SANITIZE). scripts/fuzz.sh runs each for a bounded time over its seed corpus
# (the shipped files, and tests/fuzz/seeds/NAME) and fails on any crash, hang or report.
foreach(target IN ITEMS scene vehicle spec table log)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE vtolsim::study)
  target_compile_options(fuzz_${target} PRIVATE ${VTOL_WARNINGS})
  target_compile_definitions(fuzz_${target} PRIVATE VTOL_FUZZ_DATA_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The log target reads a log as the plots and the renderer do.
target_link_libraries(fuzz_log PRIVATE vtolsim::plot vtolsim::render)
