#!/usr/bin/env bash
# A stand-in for `vtolsim sweep` and `vtolsim merge` that flies nothing, to check the
# plumbing around them (tests/scripts/slurm_cluster.sh, scripts/slurm/, the check_*_sweep.sh
# scripts) without the simulator:
#   fake_vtolsim.sh sweep SPEC --out DIR [--shard K/N] [--jobs J]
#     writes DIR/cases.txt (one line per case of the cases 1..FAKE_CASES, default 12, that
#     shard K of N owns: case i belongs to shard (i-1) % N + 1), DIR/spec.toml (a copy of
#     SPEC) and, when sharded, DIR/shard.txt ("K N"); sleeps FAKE_SECONDS (default 0) per case
#   fake_vtolsim.sh merge OUT DIR...
#     checks that the DIRs are shards 1..N of one N, each once and in order, and writes OUT
#     as the unsharded sweep would: cases.txt in case order and spec.toml.
# Both refuse an output directory that exists and is not empty, as vtolsim does.
set -euo pipefail
die() { echo "fake_vtolsim: $*" >&2; exit 2; }
new_dir() {
  if [ -e "$1" ] && [ -n "$(ls -A -- "$1")" ]; then die "'$1' exists and is not empty"; fi
  mkdir -p -- "$1"
}

cmd=${1:-}
shift || true
case "$cmd" in
  sweep)
    [ $# -ge 1 ] || die "usage: sweep SPEC --out DIR [--shard K/N] [--jobs J]"
    spec=$1 out="" k=1 n=1 sharded=0
    shift
    while [ $# -gt 0 ]; do
      case "$1" in
        --out) out=$2; shift 2 ;;
        --shard) k=${2%/*} n=${2#*/} sharded=1; shift 2 ;;
        --jobs) shift 2 ;;
        *) die "unknown option '$1'" ;;
      esac
    done
    [ -n "$out" ] || die "--out DIR is required"
    [ -f "$spec" ] || die "no spec '$spec'"
    { [ "$k" -ge 1 ] && [ "$k" -le "$n" ]; } || die "--shard K/N needs 1 <= K <= N"
    new_dir "$out"
    cp -- "$spec" "$out/spec.toml"
    : >"$out/cases.txt"
    for ((i = 1; i <= ${FAKE_CASES:-12}; i++)); do
      [ $(((i - 1) % n + 1)) -eq "$k" ] || continue
      sleep "${FAKE_SECONDS:-0}"
      echo "case $i of $(basename "$spec")" >>"$out/cases.txt"
    done
    [ $sharded -eq 0 ] || echo "$k $n" >"$out/shard.txt"
    ;;
  merge)
    [ $# -ge 2 ] || die "usage: merge OUT SHARD_DIR..."
    out=$1
    shift
    expect=1 total=""
    for d in "$@"; do
      [ -f "$d/shard.txt" ] || die "'$d' is not a shard directory"
      read -r k n <"$d/shard.txt"
      [ -z "$total" ] || [ "$n" = "$total" ] || die "'$d' is a shard of $n, not of $total"
      total=$n
      [ "$k" = "$expect" ] || die "'$d' is shard $k; expected shard $expect (missing or doubled shard)"
      expect=$((expect + 1))
    done
    [ $((expect - 1)) = "$total" ] || die "only $((expect - 1)) of $total shards given"
    new_dir "$out"
    cp -- "$1/spec.toml" "$out/spec.toml"
    for d in "$@"; do cat -- "$d/cases.txt"; done | sort -k2,2n >"$out/cases.txt"
    ;;
  *) die "usage: sweep ... | merge ..." ;;
esac
