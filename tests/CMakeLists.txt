find_package(GTest REQUIRED)
include(GoogleTest)

# Every test_*.cpp here is part of the one test binary.
file(GLOB VTOL_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(vtol_tests helpers.cpp report_html_parse.cpp ${VTOL_TEST_SOURCES})
target_link_libraries(vtol_tests PRIVATE vtolsim::plot vtolsim::study vtolsim::report GTest::gtest_main Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(vtol_tests PRIVATE ${VTOL_WARNINGS} ${VTOL_TEST_PROGRAM_OPTIONS})
# Except where the test's own code is the work: the FFT spectra of long turbulence samples
# take 85 s a test unoptimised under the sanitizers, 19 s optimised.
set_source_files_properties(test_turbulence.cpp PROPERTIES COMPILE_OPTIONS -O2)
target_compile_definitions(vtol_tests PRIVATE
  VTOL_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}" VTOLSIM_EXE="$<TARGET_FILE:vtolsim>")
gtest_discover_tests(vtol_tests DISCOVERY_TIMEOUT 60)

if(TARGET vtolsim_render AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt")
  add_subdirectory(render)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT VTOL_SANITIZE)
  add_subdirectory(bench)
endif()
if(VTOL_FUZZ)
  add_subdirectory(fuzz)
endif()

# Every numeric scene key over its documented range (a few hundred runs): each ends in a
# documented way (tests/scripts/sweep_scene_ranges.sh).
add_test(NAME SceneRangeSweep
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/sweep_scene_ranges.sh" "$<TARGET_FILE:vtolsim>" 2)
set_tests_properties(SceneRangeSweep PROPERTIES TIMEOUT 1200 LABELS sweep)

# The moderate-turbulence approach flies and films (docs/RENDER.md).
add_test(NAME TurbulenceApproachVideoRenders
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_turbulence_video.sh" "$<TARGET_FILE:vtolsim>")
set_tests_properties(TurbulenceApproachVideoRenders PROPERTIES TIMEOUT 300 LABELS render)

# No layer includes one above it (docs/ARCHITECTURE.md, "Layers").
add_test(NAME LayersIncludeOnlyBelow
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers.sh" "${CMAKE_SOURCE_DIR}")

# The installed package: an example program built against it, and the installed tools
# finding their data in the prefix (tests/scripts/check_installed_package.sh).
add_test(NAME InstalledPackageBuildsTheExample
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_installed_package.sh"
          "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}" "${VTOL_PYTHON_EXECUTABLE}")
# The example is built by this build's compiler, with its sanitizers (it links their libraries).
set(VTOL_EXAMPLE_ENV "CXX=${CMAKE_CXX_COMPILER}")
if(VTOL_SANITIZE OR VTOL_FUZZ)
  list(APPEND VTOL_EXAMPLE_ENV "CXXFLAGS=${VTOL_SANITIZERS}" "LDFLAGS=${VTOL_SANITIZERS}")
endif()
set_tests_properties(InstalledPackageBuildsTheExample PROPERTIES TIMEOUT 600
  ENVIRONMENT "${VTOL_EXAMPLE_ENV}")

# Sharded studies write what one process writes, byte for byte: 4 shards as a job array on a
# throwaway one-node Slurm cluster (started and stopped by the script) with the merge as a
# dependent job, and 3 shards under GNU parallel. Skipped (77) without root, Slurm or
# parallel, except under CI=true, where they fail.
set(VTOL_SHARDED_SPEC "${CMAKE_CURRENT_SOURCE_DIR}/studies/dispersion-400.toml")
add_test(NAME SlurmShardedSweepEqualsOneProcess
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_slurm_sweep.sh"
          "$<TARGET_FILE:vtolsim>" "${VTOL_SHARDED_SPEC}" "${CMAKE_BINARY_DIR}")
add_test(NAME ParallelShardedSweepEqualsOneProcess
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_parallel_sweep.sh"
          "$<TARGET_FILE:vtolsim>" "${VTOL_SHARDED_SPEC}")
set_tests_properties(SlurmShardedSweepEqualsOneProcess ParallelShardedSweepEqualsOneProcess
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS sweep
             ENVIRONMENT "SWEEP_ARGS=--keep-worst 3 --by terminal.dh_m")

# `vtolsim report` pages in headless Chromium: no console message, every figure drawn, no
# script from a scene's name (tests/scripts/check_report_browser.sh). Skipped (77) without
# chromium, except under CI=true, where it fails.
add_test(NAME ReportPageShowsInABrowser
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_report_browser.sh" "$<TARGET_FILE:vtolsim>")
set_tests_properties(ReportPageShowsInABrowser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS report)

# The Python package (docs/PYTHON.md): its pytest suite against the vtolsim program of the same
# build, and the example notebook executed headless, failing on any cell's error.
if(TARGET vtolsim_python)
  set(VTOL_PYTHON_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1"
                      "VTOLSIM_EXE=$<TARGET_FILE:vtolsim>")
  add_test(NAME PythonPackage
    COMMAND "${VTOL_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/python")
  add_test(NAME ExampleNotebookExecutes
    COMMAND "${VTOL_PYTHON_EXECUTABLE}" -m nbconvert --to notebook --execute
            "${CMAKE_SOURCE_DIR}/examples/dispersion.ipynb"
            --output-dir "${CMAKE_CURRENT_BINARY_DIR}/notebook" --output dispersion-executed)
  set_tests_properties(PythonPackage ExampleNotebookExecutes PROPERTIES
    ENVIRONMENT "${VTOL_PYTHON_ENV}" TIMEOUT 600 LABELS python)
endif()

# The command line against a few hundred mutated scenes and logs: no signal, no hang, no exit 0
# with a non-finite output, no exit 2 leaving files (tests/scripts/mutation_test.py).
# (Under the sanitizers, a third as many: each case is a process three times as slow.)
if(VTOL_SANITIZE)
  set(VTOL_MUTATION_CASES 100 20)
else()
  set(VTOL_MUTATION_CASES 300 60)
endif()
add_test(NAME CliMutationTest
  COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/scripts/mutation_test.py" "$<TARGET_FILE:vtolsim>"
          ${VTOL_MUTATION_CASES})
set_tests_properties(CliMutationTest PROPERTIES TIMEOUT 1200 LABELS mutation)
