#!/usr/bin/env bash
# Joins the shards of a vtolsim sweep (sweep.sbatch) into OUT:
#   vtolsim merge OUT SHARD_ROOT/shard-1 ... SHARD_ROOT/shard-N
# OUT is then what the unsharded `vtolsim sweep SPEC --out OUT` writes. vtolsim merge checks
# that no shard is missing or given twice. Submit it after the array with
# --dependency=afterok:ARRAY_JOB_ID (submit.sh does), so that it runs only once every task
# of the array has succeeded.
#
# Environment (--export=ALL or --export=ALL,NAME=VALUE):
#   OUT         the merged output directory (must not exist yet); absolute path
#   SHARD_ROOT  the directory holding shard-1 ... shard-N; absolute path
#   SHARDS      N (optional: without it every SHARD_ROOT/shard-* is given, in the order
#               shard-1, shard-2, ..., shard-10, ...)
#   VTOLSIM     the vtolsim binary (default: vtolsim on PATH)
#   MERGE_ARGS  more options of vtolsim merge, split on spaces (e.g. "--no-plots")
# On a multi-node cluster OUT, SHARD_ROOT and VTOLSIM must be on the shared file system.
#SBATCH --job-name=vtolsim-merge
#SBATCH --cpus-per-task=1
#SBATCH --nodes=1
#SBATCH --ntasks=1
set -euo pipefail

: "${OUT:?OUT (the merged output directory) is not set in the job environment}"
: "${SHARD_ROOT:?SHARD_ROOT is not set in the job environment}"
vtolsim=${VTOLSIM:-vtolsim}

shards=()
if [ -n "${SHARDS:-}" ]; then
  [[ $SHARDS =~ ^[1-9][0-9]*$ ]] || { echo "merge.sbatch: SHARDS must be a whole number, 1 or more: '$SHARDS'" >&2; exit 2; }
  for k in $(seq 1 "$SHARDS"); do shards+=("$SHARD_ROOT/shard-$k"); done
else
  # shard-* in numeric order of K (a plain glob would put shard-10 before shard-2).
  mapfile -t shards < <(find "$SHARD_ROOT" -mindepth 1 -maxdepth 1 -name 'shard-*' -printf '%f\n' |
    sed -n 's/^shard-\([0-9][0-9]*\)$/\1/p' | sort -n | while read -r k; do printf '%s/shard-%s\n' "$SHARD_ROOT" "$k"; done)
  [ ${#shards[@]} -gt 0 ] || { echo "merge.sbatch: no shard-K directory in $SHARD_ROOT" >&2; exit 2; }
fi

echo "merge.sbatch: ${#shards[@]} shards of $SHARD_ROOT -> $OUT" >&2
read -r -a merge_args <<<"${MERGE_ARGS:-}"
exec "$vtolsim" merge "${merge_args[@]}" "$OUT" "${shards[@]}"
