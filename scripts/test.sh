#!/usr/bin/env bash
# The README's test command: install what is missing, build, run the whole test suite; then,
# under CI=true or when asked (VTOL_SANITIZER_STAGE=1), the sanitizer stage: the suite again
# under clang's sanitizers, and the fuzz targets (scripts/sanitizer_stage.sh,
# docs/HARDENING.md). VTOL_SANITIZER_STAGE=0 leaves it out.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
start=$(date +%s)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
built=$(date +%s)
# One test more than the cores: a quarter of the suite's time is waiting (on daemons, signals,
# pipes and the browser), and the suite's wall time drops by a tenth (docs/HARDENING.md).
(cd "$root/build" && ctest --output-on-failure -j"$(( $(nproc) + 1 ))")
tested=$(date +%s)
echo "test stage: dependencies and build $((built - start)) s, tests $((tested - built)) s"
case "${VTOL_SANITIZER_STAGE:-}" in
  1) stage=1 ;;
  0) stage=0 ;;
  "") if [ "${CI:-}" = "true" ]; then stage=1; else stage=0; fi ;;
  *) echo "scripts/test.sh: VTOL_SANITIZER_STAGE is 0 or 1, not '$VTOL_SANITIZER_STAGE'" >&2
     exit 2 ;;
esac
if [ "$stage" = "1" ]; then
  "$root/scripts/sanitizer_stage.sh"
else
  echo "test stage: the sanitizer stage left out (it runs under CI=true or with VTOL_SANITIZER_STAGE=1)"
fi
