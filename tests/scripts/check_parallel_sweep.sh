#!/usr/bin/env bash
# A study sweep run as 3 shards by GNU parallel, two at a time, and merged writes the very
# files that the single-process `vtolsim sweep SPEC --out DIR` writes, byte for byte:
#   parallel -j2 VTOLSIM sweep SPEC --out DIR/shard-{} --shard {}/3 ::: 1 2 3
#   VTOLSIM merge MERGED DIR/shard-1 DIR/shard-2 DIR/shard-3
#
# Usage: check_parallel_sweep.sh VTOLSIM SPEC
# Needs GNU parallel (Debian package parallel): without it, fails when CI=true and is
# skipped (exit 77) otherwise.
set -euo pipefail
me=$(basename "${BASH_SOURCE[0]}")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

# Names (anywhere in the trees) not compared: the manifest, which records the command that
# wrote the directory and when (base/manifest.h), and so differs by design.
EXCLUDED_NAMES=(.vtolsim-manifest.json)
shards=3

{ [ $# -eq 2 ]; } || { echo "usage: $me VTOLSIM SPEC" >&2; exit 2; }
vtolsim=$(realpath -- "$1")
spec=$(realpath -- "$2")
[ -x "$vtolsim" ] || { echo "$me: '$1' is not an executable" >&2; exit 2; }
[ -f "$spec" ] || { echo "$me: no spec '$2'" >&2; exit 2; }

# moreutils also has a 'parallel'; GNU parallel's --version names itself.
if ! version=$(parallel --version 2>&1) || [[ $version != *"GNU parallel"* ]]; then
  if [ "${CI:-}" = true ]; then
    echo "$me: FAIL: CI=true but GNU parallel is missing (Debian package parallel)"
    exit 1
  fi
  echo "$me: SKIP: GNU parallel is missing (Debian package parallel)"
  exit 77
fi

# shellcheck source-path=SCRIPTDIR
source "$here/sweep_check_lib.sh"

work=$(mktemp -d)
ok=0
finish() {
  local rc=$?
  if [ $ok -eq 1 ]; then
    rm -rf -- "$work"
  else
    echo "$me: FAIL; kept $work"
    [ $rc -ne 0 ] || rc=1
  fi
  exit $rc
}
trap finish EXIT
exit_on_signals
mkdir "$work/shards"
read -r -a sweep_args <<<"${SWEEP_ARGS:-}"  # more sweep options, the same for every run

# -q: the command's words are passed as they are (paths with spaces survive); {} is still
# replaced. --halt now,fail=1: a failing shard stops the others at once.
t0=$(now)
parallel --will-cite -j2 --halt now,fail=1 -q \
  "$vtolsim" sweep "$spec" --out "$work/shards/shard-{}" --shard "{}/$shards" --jobs 1 "${sweep_args[@]}" \
  ::: $(seq 1 $shards) </dev/null
shard_dirs=()
for k in $(seq 1 $shards); do shard_dirs+=("$work/shards/shard-$k"); done
"$vtolsim" merge "$work/merged" "${shard_dirs[@]}"
t_parallel=$(since "$t0")
echo "$me: $shards shards with GNU parallel -j2 and merge: $t_parallel s"

t0=$(now)
"$vtolsim" sweep "$spec" --out "$work/single" "${sweep_args[@]}"
t_single=$(since "$t0")
echo "$me: single-process sweep: $t_single s"

bash "$here/same_tree.sh" "$work/merged" "$work/single" "${EXCLUDED_NAMES[@]}"
echo "$me: wall time: GNU parallel, $shards shards: $t_parallel s; single process: $t_single s"
ok=1
