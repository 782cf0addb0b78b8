#!/usr/bin/env bash
# Runs each libFuzzer target of a VTOL_FUZZ build for SECONDS over a seed corpus of the
# shipped files, after replaying every minimised finding kept under tests/fuzz/regressions/.
# Fails on any crash, hang (a run over 10 s), out-of-memory (2 GB) or sanitizer report.
# A finding's input is kept in BUILD_DIR/fuzz-findings/; minimised (`fuzz_NAME -minimize_crash=1
# -runs=10000 INPUT`), it belongs in tests/fuzz/regressions/NAME/ with the fix.
# Usage: scripts/fuzz.sh BUILD_DIR [SECONDS]   (default 60 s a target)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$1 seconds=${2:-60}
work=$(mktemp -d "${TMPDIR:-/tmp}/vtolsim-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
findings=$build/fuzz-findings  # what a finding's input is kept as, for a regression test
mkdir -p "$findings"

# target: the shipped files its corpus starts from.
declare -A seeds=(
  [scene]="$root/scenes/*.toml $root/tests/data/scenes/*.toml"
  [vehicle]="$root/vehicles/*.toml $root/tests/data/vehicles/*.toml"
  [spec]="$root/studies/*.toml $root/tests/studies/*.toml"
)
status=0
for target in scene vehicle spec; do
  exe=$build/bin/fuzz_$target
  [ -x "$exe" ] || { echo "fuzz_$target: no $exe (configure with -DVTOL_FUZZ=ON)"; status=1; continue; }
  corpus=$work/$target
  mkdir -p "$corpus"
  # shellcheck disable=SC2086  # the globs are meant to expand
  cp $(ls ${seeds[$target]} 2>/dev/null) "$corpus"/
  regressions=$root/tests/fuzz/regressions/$target
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    "$exe" "$regressions"/* >"$work/$target-regressions.log" 2>&1 || {
      echo "fuzz_$target: a kept finding fails again:"; tail -40 "$work/$target-regressions.log"
      status=1; continue; }
  fi
  start=$(date +%s)
  if "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$findings/$target-" "$corpus" >"$work/$target.log" 2>&1; then
    runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$work/$target.log" | grep -oE '[0-9]+$')
    echo "fuzz_$target: ${runs:-?} executions in $(( $(date +%s) - start )) s, no finding" \
         "($(ls "$corpus" | wc -l) inputs in the corpus)"
  else
    echo "fuzz_$target: FINDING after $(( $(date +%s) - start )) s:"
    grep -E 'ERROR|SUMMARY|Test unit written|==[0-9]+==' "$work/$target.log" | head -20
    for artifact in "$findings/$target-"*; do
      [ -f "$artifact" ] && { echo "  input ($(wc -c <"$artifact") bytes): $artifact"; head -c 300 "$artifact" | od -c | head -5; }
    done
    status=1
  fi
done
exit $status
