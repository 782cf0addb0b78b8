#!/usr/bin/env bash
# Runs each libFuzzer target of a VTOL_FUZZ build for SECONDS over a seed corpus of the
# shipped files (and tests/fuzz/seeds/NAME), after replaying every minimised finding kept
# under tests/fuzz/regressions/NAME. The targets run all at once, for SECONDS each, sharing
# the cores (on 2 cores each has 2/5 of one). Fails on any crash, hang (an input over 10 s of
# a core's time), out-of-memory (2 GB) or sanitizer report.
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
  [table]="$root/tables/*.csv"
  [log]=""
)
targets="scene vehicle spec table log"
# An input that takes 10 s of a core is a hang; sharing a core, it takes that many times as long.
shares=$(( ($(wc -w <<<"$targets") + $(nproc) - 1) / $(nproc) ))
hang_seconds=$((10 * shares))
# The TOML targets take inputs of up to 256 KiB, and a dictionary of TOML's tokens: the
# stack overflow once found in toml++ took a key of 30,000 parts (60 KB).
declare -A options=(
  [scene]="-max_len=262144 -dict=$root/tests/fuzz/toml.dict"
  [vehicle]="-max_len=262144 -dict=$root/tests/fuzz/toml.dict"
  [spec]="-max_len=262144 -dict=$root/tests/fuzz/toml.dict"
  [table]="-max_len=65536"
  [log]="-max_len=65536"
)

# Fuzzes one target; its report goes to $work/TARGET.report, its status is the exit status.
fuzz_one() {
  local target=$1 exe=$build/bin/fuzz_$1 corpus=$work/$1 log=$work/$1.log report=$work/$1.report
  [ -x "$exe" ] || { echo "fuzz_$target: no $exe (configure with -DVTOL_FUZZ=ON)" >"$report"; return 1; }
  mkdir -p "$corpus"
  # shellcheck disable=SC2086  # the globs are meant to expand
  cp $(ls ${seeds[$target]} "$root/tests/fuzz/seeds/$target"/* 2>/dev/null) "$corpus"/
  local regressions=$root/tests/fuzz/regressions/$target
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    "$exe" "$regressions"/* >"$work/$target-regressions.log" 2>&1 || {
      { echo "fuzz_$target: a kept finding fails again:"; tail -40 "$work/$target-regressions.log"; } >"$report"
      return 1; }
  fi
  local start runs
  rm -f "$findings/$target-"*  # a finding of an earlier run is not this run's
  start=$(date +%s)
  # shellcheck disable=SC2086  # the options are words
  if "$exe" -max_total_time="$seconds" -timeout="$hang_seconds" -rss_limit_mb=2048 \
      ${options[$target]} -print_final_stats=1 -artifact_prefix="$findings/$target-" "$corpus" >"$log" 2>&1; then
    runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || true)
    echo "fuzz_$target: ${runs:-?} executions in $(( $(date +%s) - start )) s, no finding" \
         "($(ls "$corpus" | wc -l) inputs in the corpus)" >"$report"
  else
    {
      echo "fuzz_$target: FINDING after $(( $(date +%s) - start )) s:"
      grep -E 'ERROR|SUMMARY|Test unit written|==[0-9]+==' "$log" | head -20
      for artifact in "$findings/$target-"*; do
        [ -f "$artifact" ] && { echo "  input ($(wc -c <"$artifact") bytes): $artifact"; head -c 300 "$artifact" | od -c | head -5; }
      done
    } >"$report"
    return 1
  fi
}

status=0
for target in $targets; do fuzz_one "$target" & done
for target in $targets; do wait -n || status=1; done
for target in $targets; do cat "$work/$target.report"; done
exit $status
