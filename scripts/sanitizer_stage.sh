#!/usr/bin/env bash
# The sanitizer stage (scripts/test.sh runs it under CI=true or with VTOL_SANITIZER_STAGE=1):
# builds the whole project with clang's address, undefined-behaviour and float-cast-overflow
# sanitizers and libFuzzer's coverage into build-sanitize/, runs the whole test suite there with every
# report fatal (LeakSanitizer on, OSMesa's own leaks suppressed: tests/sanitizers/lsan.supp),
# then each fuzz target for FUZZ_SECONDS (scripts/fuzz.sh). The Python package is left out:
# an ASan extension cannot be loaded into an uninstrumented python3.
# Usage: scripts/sanitizer_stage.sh   (FUZZ_SECONDS=60 by default: the 5 targets run at once)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build-sanitize
stage_start=$(date +%s)
generator=()  # Ninja for a new build directory, as scripts/build.sh
[ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
CC=clang CXX=clang++ cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DVTOL_SANITIZE=ON -DVTOL_FUZZ=ON -DVTOL_BUILD_PYTHON=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"
built=$(date +%s)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Left out here, run by the plain build's stage: the sweep of every scene key over its range
# and the sharded studies (hundreds of whole runs through the same code the other tests
# reach, 17 of the stage's 20 minutes under the sanitizers), the check that the committed
# assets are the bytes GCC's build of their generator writes (clang's arithmetic rounds
# some of them otherwise), the check of the layers' includes (a script over the sources,
# no program of the build), the report page in a browser (a minute of chromium's; the
# page's writer runs here in the Report and ReportCli tests) and the two signal tests that
# render until a signal lands (51 s of the stage; the renderer and the output staging they
# stop run here in the other RenderOutputs tests).
left_out='^(SceneRangeSweep|SlurmShardedSweepEqualsOneProcess|ParallelShardedSweepEqualsOneProcess|Assets\.CommittedFilesAreWhatTheGeneratorWrites|LayersIncludeOnlyBelow|ReportPageShowsInABrowser|RenderOutputs\.SigtermWhileWritingFramesLeavesNoTemporaries|RenderOutputs\.SignalsMidRenderLeaveThePreviousOutputsAndNoTemporaries)$'
# As many tests at once as scripts/test.sh runs: one more than the cores.
(cd "$build" && ctest --output-on-failure -j"$(( $(nproc) + 1 ))" -E "$left_out")
tested=$(date +%s)
"$root/scripts/fuzz.sh" "$build" "${FUZZ_SECONDS:-60}"
echo "sanitizer stage: build $((built - stage_start)) s, tests $((tested - built)) s," \
     "fuzzing $(( $(date +%s) - tested )) s"
