#!/usr/bin/env bash
# The README's test command: install what is missing, build, run the whole test suite (and
# with VTOL_SANITIZER_STAGE=1 the sanitizer stage: scripts/sanitizer_stage.sh).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)")
# When asked, the same suite again under clang's sanitizers, and the fuzzers (not yet part of
# CI: docs/HARDENING.md).
if [ "${VTOL_SANITIZER_STAGE:-}" = "1" ]; then
  "$root/scripts/sanitizer_stage.sh"
fi
