# shellcheck shell=bash
# Sourced by check_parallel_sweep.sh and check_slurm_sweep.sh: wall-clock timing, and the
# signals that must end a check through its EXIT trap (which stops what it started).
now() { echo "$EPOCHREALTIME"; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
# After `trap finish EXIT`: a test runner's timeout or ^C ends the script through it too.
exit_on_signals() {
  trap 'exit 129' HUP
  trap 'exit 130' INT
  trap 'exit 143' TERM
}
