#!/usr/bin/env bash
# A study sweep run on a real (one-node, throwaway) Slurm cluster as a job array of 4 shards
# and a merge job (scripts/slurm/submit.sh) writes the very files that the single-process
# `vtolsim sweep SPEC --out DIR` writes, byte for byte.
#
# Usage: check_slurm_sweep.sh VTOLSIM SPEC [WORKDIR_PARENT]
#   VTOLSIM         the vtolsim binary
#   SPEC            a study spec
#   WORKDIR_PARENT  where the work directory (shards, merged and single outputs) is made
#                   (default: TMPDIR or /tmp); it is removed on success, kept on failure
# Environment: SHARDS (default 4), TIMEOUT (seconds for the jobs, default 600), SWEEP_ARGS
# (more options of vtolsim sweep, the same for the shards and the single process).
#
# Needs root and the Debian packages slurmctld, slurmd, slurm-client and munge (the cluster
# is tests/scripts/slurm_cluster.sh, in a mktemp directory, stopped by PID on any exit).
# Without them it fails when CI=true and is skipped (exit 77) otherwise.
set -euo pipefail
me=$(basename "${BASH_SOURCE[0]}")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)

# Names (anywhere in the trees) not compared: the manifest, which records the command that
# wrote the directory and when (base/manifest.h), and so differs by design.
EXCLUDED_NAMES=(.vtolsim-manifest.json)

{ [ $# -ge 2 ] && [ $# -le 3 ]; } || { echo "usage: $me VTOLSIM SPEC [WORKDIR_PARENT]" >&2; exit 2; }
vtolsim=$(realpath -- "$1")
spec=$(realpath -- "$2")
parent=${3:-${TMPDIR:-/tmp}}
shards=${SHARDS:-4}
timeout=${TIMEOUT:-600}
# submit.sh's other knobs would put the shards elsewhere or change the jobs: not here.
unset SHARD_ROOT SBATCH_EXTRA MAX_RUNNING MERGE_ARGS
[ -x "$vtolsim" ] || { echo "$me: '$1' is not an executable" >&2; exit 2; }
[ -f "$spec" ] || { echo "$me: no spec '$2'" >&2; exit 2; }

if ! why=$(bash "$here/slurm_cluster.sh" check 2>&1); then
  if [ "${CI:-}" = true ]; then
    echo "$me: FAIL: CI=true but no Slurm cluster can run here:"
    echo "$why"
    exit 1
  fi
  echo "$me: SKIP: $why"
  exit 77
fi

# shellcheck source-path=SCRIPTDIR
source "$here/sweep_check_lib.sh"

mkdir -p -- "$parent"
work=$(mktemp -d "$(realpath -- "$parent")/vtolsim-slurm-sweep.XXXXXX")
# The cluster's own directory is short and under /tmp: munge's socket path has a length limit.
cluster=$(mktemp -d /tmp/vtolsim-slurm.XXXXXX)
ok=0
finish() {
  local rc=$?
  bash "$here/slurm_cluster.sh" stop "$cluster" || rc=1
  if [ $ok -eq 1 ] && [ $rc -eq 0 ]; then
    rm -rf -- "$work" "$cluster"
  else
    echo "$me: FAIL; kept $work (outputs, job logs in merged.shards/logs) and $cluster (Slurm logs)"
    [ $rc -ne 0 ] || rc=1
  fi
  exit $rc
}
trap finish EXIT
exit_on_signals

t0=$(now)
env_line=$(bash "$here/slurm_cluster.sh" start "$cluster")
eval "$env_line"
export SLURM_CONF
echo "$me: cluster up in $(since "$t0") s"

t_submit=$(now)
bash "$root/scripts/slurm/submit.sh" "$spec" "$work/merged" "$shards" "$vtolsim" >"$work/ids"
sweep_job=$(sed -n 's/^SWEEP_JOB=//p' "$work/ids")
merge_job=$(sed -n 's/^MERGE_JOB=//p' "$work/ids")
{ [ -n "$sweep_job" ] && [ -n "$merge_job" ]; } || { echo "$me: submit.sh printed no job ids:"; cat "$work/ids"; exit 1; }

# Wait until neither job is pending or running (squeue lists neither); a failing squeue is
# retried, for up to 30 s in a row.
deadline=$((SECONDS + timeout))
failures=0
while :; do
  if squeue -h -j "$sweep_job,$merge_job" -o '%i %T' >"$work/queue" 2>&1; then
    failures=0
    [ -s "$work/queue" ] || break
  else
    failures=$((failures + 1))
    [ $failures -lt 60 ] || { echo "$me: squeue keeps failing:"; cat "$work/queue"; exit 1; }
  fi
  if [ $SECONDS -ge $deadline ]; then
    echo "$me: the jobs are not done after $timeout s:"
    cat "$work/queue"
    exit 1
  fi
  sleep 0.5
done
t_slurm=$(since "$t_submit")

# Every task of the array and the merge must have COMPLETED with exit code 0:0.
scontrol show job "$sweep_job" >"$work/sweep.job"
scontrol show job "$merge_job" >"$work/merge.job"
grep -o 'JobState=[A-Z_]*' "$work/sweep.job" >"$work/sweep.states" || true
grep -o 'ExitCode=[0-9:]*' "$work/sweep.job" >"$work/sweep.codes" || true
completed=$(grep -c '^JobState=COMPLETED$' "$work/sweep.states" || true)
zero=$(grep -c '^ExitCode=0:0$' "$work/sweep.codes" || true)
if [ "$completed" != "$shards" ] || [ "$zero" != "$shards" ] ||
  ! grep -q 'JobState=COMPLETED ' "$work/merge.job" || ! grep -q 'ExitCode=0:0' "$work/merge.job"; then
  echo "$me: not every job completed with exit code 0 ($completed of $shards tasks COMPLETED):"
  grep -E 'JobId=|JobState=|ExitCode=' "$work/sweep.job" "$work/merge.job" || true
  for f in "$work"/merged.shards/logs/*; do
    [ -f "$f" ] || continue
    echo "---- $f"
    tail -n 20 "$f"
  done
  exit 1
fi
echo "$me: $shards-shard Slurm sweep and merge: $t_slurm s from submission to merge done"

t_single=$(now)
read -r -a sweep_args <<<"${SWEEP_ARGS:-}"
"$vtolsim" sweep "$spec" --out "$work/single" "${sweep_args[@]}" >"$work/single.log" 2>&1 || {
  echo "$me: the single-process sweep failed:"
  cat "$work/single.log"
  exit 1
}
t_single=$(since "$t_single")
echo "$me: single-process sweep: $t_single s"

bash "$here/same_tree.sh" "$work/merged" "$work/single" "${EXCLUDED_NAMES[@]}"
echo "$me: wall time: Slurm, $shards shards: $t_slurm s; single process: $t_single s"
ok=1
