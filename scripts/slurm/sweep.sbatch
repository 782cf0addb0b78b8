#!/usr/bin/env bash
# One shard of a vtolsim study sweep, as one task of a Slurm job array: task K of an array
# --array=1-N runs
#   vtolsim sweep SPEC --out SHARD_ROOT/shard-K --shard K/N --jobs CPUS
# and writes the shard directory SHARD_ROOT/shard-K, which `vtolsim merge` (merge.sbatch)
# later joins with the others into the directory the unsharded sweep would have written.
#
# Normally submitted by submit.sh. By hand:
#   export SPEC=/shared/study.toml SHARD_ROOT=/shared/out.shards SHARDS=8 VTOLSIM=/shared/bin/vtolsim
#   sbatch --array=1-8 --cpus-per-task=4 --export=ALL scripts/slurm/sweep.sbatch
#
# Environment (passed with --export=ALL or --export=ALL,NAME=VALUE):
#   SPEC        the study spec (.toml); absolute path
#   SHARD_ROOT  directory holding one shard-K directory per task; absolute path
#   SHARDS      N, the number of shards (optional: default SLURM_ARRAY_TASK_COUNT; set it
#               when resubmitting only some tasks, e.g. --array=3 to redo shard 3 of 8)
#   VTOLSIM     the vtolsim binary (default: vtolsim on PATH)
#   SWEEP_ARGS  more options of vtolsim sweep, split on spaces, the same for every shard
#               (e.g. "--keep-worst 5 --by touchdown.vz_mps --set sim.dt_s=0.02")
# --jobs is the task's --cpus-per-task (SLURM_CPUS_PER_TASK, 1 when not given).
#
# On a multi-node cluster, SPEC (and the base scene it names), SHARD_ROOT and VTOLSIM must
# be on a file system that every node sees at the same path; sbatch copies this script at
# submission, so the script itself need not be. Every task writes only its own shard-K.
#SBATCH --job-name=vtolsim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --nodes=1
#SBATCH --ntasks=1
set -euo pipefail

: "${SPEC:?SPEC (the study spec) is not set in the job environment; submit with --export=ALL,SPEC=...}"
: "${SHARD_ROOT:?SHARD_ROOT is not set in the job environment; submit with --export=ALL,SHARD_ROOT=...}"
: "${SLURM_ARRAY_TASK_ID:?not a job array task; submit with sbatch --array=1-N}"
vtolsim=${VTOLSIM:-vtolsim}
k=$SLURM_ARRAY_TASK_ID
if [ -n "${SHARDS:-}" ]; then
  n=$SHARDS
else
  # Without SHARDS, the array must be exactly 1..N for the task count to be N.
  n=$SLURM_ARRAY_TASK_COUNT
  if [ "$SLURM_ARRAY_TASK_MIN" != 1 ] || [ "$SLURM_ARRAY_TASK_MAX" != "$n" ]; then
    echo "sweep.sbatch: the array is $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX ($n tasks), not 1-$n; set SHARDS=N" >&2
    exit 2
  fi
fi
out=$SHARD_ROOT/shard-$k

# A task that Slurm requeued (node failure, preemption) needs nothing removed: a shard
# appears whole or not at all, and vtolsim replaces a directory it wrote itself.
echo "sweep.sbatch: shard $k/$n on $(hostname -s) with $SLURM_CPUS_ON_NODE CPUs -> $out" >&2
read -r -a sweep_args <<<"${SWEEP_ARGS:-}"
exec "$vtolsim" sweep "$SPEC" --out "$out" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  "${sweep_args[@]}"
