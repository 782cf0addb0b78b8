#!/usr/bin/env bash
# Submits a vtolsim study sweep to Slurm in N shards: a job array of N tasks (sweep.sbatch,
# task K runs `vtolsim sweep SPEC --out OUT.shards/shard-K --shard K/N`), then one merge job
# (merge.sbatch, `vtolsim merge OUT OUT.shards/shard-1 ... shard-N`) that Slurm starts only
# once every task has succeeded (--dependency=afterok). It returns at once, printing
#   SWEEP_JOB=<id of the array job>
#   MERGE_JOB=<id of the merge job>
# on standard output; follow them with `squeue` and `scontrol show job ID`.
#
# Usage: submit.sh SPEC OUT N [VTOLSIM]
#   SPEC     the study spec (.toml)
#   OUT      the merged output directory; must not exist yet (or be empty)
#   N        the number of shards (array tasks), 1 or more
#   VTOLSIM  the vtolsim binary (default: vtolsim on the nodes' PATH)
# Environment:
#   SHARD_ROOT     where the shard directories go (default OUT.shards; must be new or empty);
#                  the jobs' output is in SHARD_ROOT/logs/
#   SWEEP_ARGS     more options of vtolsim sweep for every shard, split on spaces (e.g.
#                  "--keep-worst 5 --by touchdown.vz_mps"); the merge keeps what they say
#   MERGE_ARGS     more options of vtolsim merge (e.g. "--no-plots" where the merge's node
#                  has no gnuplot)
#   CPUS_PER_TASK  CPUs of each array task, given to `vtolsim sweep --jobs` (default 1)
#   MAX_RUNNING    at most this many tasks run at once (--array=1-N%MAX_RUNNING; default: no limit)
#   SBATCH_EXTRA   more sbatch options for both jobs, split on spaces (e.g. "--time=2:00:00");
#                  sbatch's own input variables (SBATCH_PARTITION, SBATCH_ACCOUNT, ...) work too
#   SLURM_CONF     the cluster's slurm.conf, as for any Slurm command
#
# On a multi-node cluster, run it on a login node with SPEC (and the base scene it names),
# OUT, SHARD_ROOT and VTOLSIM on a file system that every compute node sees at the same path
# (paths are made absolute here). Each task writes only its own SHARD_ROOT/shard-K, so tasks
# may run on any node, in any order, at once. If a task fails, the merge job is cancelled
# (--kill-on-invalid-dep=yes); rerun that shard alone with
#   SPEC=... SHARD_ROOT=... SHARDS=N VTOLSIM=... sbatch --array=K --export=ALL sweep.sbatch
# (a failed task leaves no shard-K: a shard appears whole or not at all), then submit
# merge.sbatch the same way.
set -euo pipefail
me=$(basename "${BASH_SOURCE[0]}")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
die() { echo "$me: $*" >&2; exit 2; }

{ [ $# -ge 3 ] && [ $# -le 4 ]; } || die "usage: $me SPEC OUT N [VTOLSIM]"
spec=$1 out=$2 n=$3 vtolsim=${4:-vtolsim}
[[ $n =~ ^[1-9][0-9]*$ ]] || die "N must be a whole number of shards, 1 or more: '$n'"
[ -f "$spec" ] || die "no spec file '$spec'"
command -v sbatch >/dev/null || die "no sbatch here (Debian package slurm-client)"
spec=$(realpath -- "$spec")
out=$(realpath -m -- "$out")
shard_root=$(realpath -m -- "${SHARD_ROOT:-$out.shards}")
# A binary given by path is made absolute; a bare name is looked up on the nodes' PATH.
if [[ $vtolsim == */* ]]; then
  [ -x "$vtolsim" ] || die "'$vtolsim' is not an executable"
  vtolsim=$(realpath -- "$vtolsim")
fi
cpus=${CPUS_PER_TASK:-1}
[[ $cpus =~ ^[1-9][0-9]*$ ]] || die "CPUS_PER_TASK must be 1 or more: '$cpus'"
array=1-$n
if [ -n "${MAX_RUNNING:-}" ]; then
  [[ $MAX_RUNNING =~ ^[1-9][0-9]*$ ]] || die "MAX_RUNNING must be 1 or more: '$MAX_RUNNING'"
  array+="%$MAX_RUNNING"
fi

# Refuse now rather than in every task: vtolsim writes only new directories.
for d in "$out" "$shard_root"; do
  if [ -e "$d" ] && { [ ! -d "$d" ] || [ -n "$(ls -A -- "$d")" ]; }; then
    die "'$d' exists and is not an empty directory"
  fi
done
# Neither may hold the other: the merge writes OUT whole, and would not write into a
# directory holding the shards (nor replace the shards it reads).
case "$shard_root/" in "$out/"*) die "SHARD_ROOT '$shard_root' must not be OUT or lie inside it" ;; esac
case "$out/" in "$shard_root/"*) die "OUT '$out' must not lie inside SHARD_ROOT" ;; esac
mkdir -p -- "$shard_root/logs"

# The jobs get this environment (--export=ALL): exporting here, rather than listing
# NAME=VALUE in --export, keeps paths with commas intact.
export SPEC=$spec OUT=$out SHARD_ROOT=$shard_root SHARDS=$n VTOLSIM=$vtolsim
read -r -a extra <<<"${SBATCH_EXTRA:-}"

sweep=$(sbatch --parsable --export=ALL --array="$array" --cpus-per-task="$cpus" \
  --job-name=vtolsim-sweep --output="$shard_root/logs/sweep-%A_%a.out" \
  "${extra[@]}" "$here/sweep.sbatch")
sweep=${sweep%%;*}
merge=$(sbatch --parsable --export=ALL --dependency="afterok:$sweep" --kill-on-invalid-dep=yes \
  --job-name=vtolsim-merge --output="$shard_root/logs/merge-%j.out" \
  "${extra[@]}" "$here/merge.sbatch") || {
  scancel "$sweep" || true
  die "submitting the merge job failed; cancelled the sweep array $sweep"
}
merge=${merge%%;*}

echo "$me: sweep array job $sweep (tasks 1-$n) -> $shard_root/shard-K; merge job $merge -> $out" >&2
echo "SWEEP_JOB=$sweep"
echo "MERGE_JOB=$merge"
