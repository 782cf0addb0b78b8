#!/usr/bin/env bash
# A throwaway one-node Slurm cluster (munged, slurmctld, slurmd) that lives entirely in one
# directory: key, socket, configuration, state, spool, logs and PIDs. Nothing is written
# under /etc or /var, no system service is used or touched, and the daemons listen on
# 127.0.0.1 only, on ports picked free, so it can run beside a system Slurm or another
# cluster of this script.
#
# Usage:
#   slurm_cluster.sh check        exit 0 if a cluster can be started here (root, packages
#                                 installed), else say why and exit 3
#   slurm_cluster.sh start DIR    start a cluster in DIR (new or empty), wait until its node
#                                 is idle, print the line the caller must eval:
#                                   export SLURM_CONF=DIR/slurm.conf
#                                 (also written to DIR/env.sh)
#   slurm_cluster.sh stop DIR     cancel its jobs, stop its daemons by the PIDs recorded in
#                                 DIR/pids (TERM, then KILL after a timeout); never by name
#
# Every Slurm client command (sbatch, squeue, scontrol, ...) talks to this cluster only
# with SLURM_CONF=DIR/slurm.conf in its environment. Environment knobs: SLURM_CLUSTER_TIMEOUT
# (seconds to wait for an idle node, default 60), SLURMCTLD_PORT and SLURMD_PORT (default:
# free ports picked at random).
# Exit codes: 0 ok, 1 failure (the daemons' logs are in DIR), 2 usage, 3 cannot run here.
set -euo pipefail

me=$(basename "${BASH_SOURCE[0]}")
# The daemons are in /usr/sbin, which a non-login PATH may lack.
PATH=$PATH:/usr/sbin:/sbin
die() { echo "$me: $*" >&2; exit 1; }
say() { echo "$me: $*" >&2; }

# The commands a cluster needs and the Debian package of each.
declare -A package_of=(
  [munged]=munge [munge]=munge [slurmctld]=slurmctld [slurmd]=slurmd
  [sbatch]=slurm-client [squeue]=slurm-client [sinfo]=slurm-client
  [scontrol]=slurm-client [scancel]=slurm-client
)

# Prints why a cluster cannot start here, if it cannot; returns 3 then.
preflight() {
  local problems=() missing=() cmd
  [ "$(id -u)" -eq 0 ] ||
    problems+=("must run as root (slurmd runs as root with SlurmdUser=root); running as $(id -un)")
  for cmd in "${!package_of[@]}"; do
    command -v "$cmd" >/dev/null 2>&1 || missing+=("${package_of[$cmd]}")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    mapfile -t missing < <(printf '%s\n' "${missing[@]}" | sort -u)
    problems+=("missing Debian packages: ${missing[*]} (apt-get install -y --no-install-recommends ${missing[*]}, or scripts/install-deps.sh)")
  fi
  [ ${#problems[@]} -eq 0 ] && return 0
  local p
  for p in "${problems[@]}"; do echo "$me: cannot start a Slurm cluster: $p" >&2; done
  return 3
}

# Ports in LISTEN state on this machine (IPv4 and IPv6), one decimal number a line.
listening_ports() {
  local f local_address state rest
  for f in /proc/net/tcp /proc/net/tcp6; do
    [ -r "$f" ] || continue
    while read -r _ local_address _ state rest; do
      [ "$state" = 0A ] && echo $((16#${local_address##*:}))
    done < <(tail -n +2 "$f")
  done
}

# A random port in [20000, 60000) that nothing listens on and that is not in "$@".
free_port() {
  local used port
  used=$(listening_ports; printf '%s\n' "$@")
  for _ in $(seq 1 200); do
    port=$((20000 + (RANDOM * 32768 + RANDOM) % 40000))
    grep -qx "$port" <<<"$used" || { echo "$port"; return 0; }
  done
  die "found no free TCP port"
}

# PID of daemon NAME recorded in DIR/pids, if it still runs with DIR in its command line
# (so that a PID reused by an unrelated process is never signalled).
live_pid() {
  local dir=$1 name=$2 pid cmdline
  pid=$(awk -v n="$name" '$1 == n { print $2 }' "$dir/pids" 2>/dev/null | tail -n 1)
  [ -n "$pid" ] || return 1
  cmdline=$(tr '\0' ' ' 2>/dev/null <"/proc/$pid/cmdline") || return 1
  [[ $cmdline == *"$dir/"* ]] || return 1
  echo "$pid"
}

# Whether process PID exists and is not a zombie (the daemons are not our children once the
# start command has returned, so 'kill -0' alone would see a zombie as alive).
alive() {
  local stat
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
  stat=${stat##*) }
  [ "${stat%% *}" != Z ]
}

# Sends SIGNAL to PID and waits up to TENTHS tenths of a second for it to go; 1 if it stays.
signal_and_wait() {
  local signal=$1 pid=$2 tenths=$3
  kill "-$signal" "$pid" 2>/dev/null || true
  for _ in $(seq 1 "$tenths"); do
    alive "$pid" || return 0
    sleep 0.1
  done
  return 1
}

# Stops daemon NAME of DIR: TERM, wait up to 15 s, then KILL and wait up to 5 s more.
stop_daemon() {
  local dir=$1 name=$2 pid
  pid=$(live_pid "$dir" "$name") || return 0
  signal_and_wait TERM "$pid" 150 && return 0
  say "$name (pid $pid) did not exit on TERM within 15 s; sending KILL"
  signal_and_wait KILL "$pid" 50 && return 0
  say "$name (pid $pid) is still there after KILL"
  return 1
}

# PIDs of processes left by DIR's cluster: job steps (slurmstepd) and job processes, known
# by SLURM_CONF=DIR/slurm.conf in the environment they started with (slurmd hands its own
# to them) together with a SLURM_JOB_ID or a slurmstepd command line. This process and its
# ancestors are never listed.
leftovers() {
  local dir=$1 p env cmdline mine=" " q=$$
  while [ "$q" -gt 1 ] 2>/dev/null; do
    mine+="$q "
    q=$(awk '{ print $4 }' "/proc/$q/stat" 2>/dev/null) || break
  done
  for p in /proc/[0-9]*; do
    p=${p#/proc/}
    [[ $mine == *" $p "* ]] && continue
    env=$(tr '\0' '\n' 2>/dev/null <"/proc/$p/environ") || continue
    grep -qxF "SLURM_CONF=$dir/slurm.conf" <<<"$env" || continue
    cmdline=$(tr '\0' ' ' 2>/dev/null <"/proc/$p/cmdline") || continue
    if [[ $cmdline == slurmstepd* ]] || grep -q '^SLURM_JOB_ID=' <<<"$env"; then
      alive "$p" && echo "$p"
    fi
  done
}

# Runs COMMAND... in the background with DIR's Slurm configuration in its environment,
# its output in DIR/NAME.out; records "NAME PID" in DIR/pids.
spawn() {
  local dir=$1 name=$2
  shift 2
  SLURM_CONF="$dir/slurm.conf" "$@" </dev/null >"$dir/$name.out" 2>&1 &
  echo "$name $!" >>"$dir/pids"
}

# The last lines of each daemon's log (its log file, or else what it printed: slurmctld -D
# and slurmd -D print their log lines on stderr too).
show_logs() {
  local dir=$1 name f
  for name in munged slurmctld slurmd; do
    f=$dir/$name.log
    [ -s "$f" ] || f=$dir/$name.out
    [ -s "$f" ] || continue
    echo "---- last lines of $f" >&2
    tail -n 15 "$f" >&2
  done
}

cmd_start() {
  local dir=$1
  preflight || exit 3
  dir=$(realpath -m -- "$dir")
  # slurm.conf takes paths unquoted, and a unix socket's path is at most 107 bytes.
  [[ $dir =~ ^[A-Za-z0-9_./+-]+$ ]] ||
    die "DIR must be a path of letters, digits and _ . / + - only (slurm.conf paths are unquoted): $dir"
  [ ${#dir} -le 80 ] || die "DIR is too long for the munge socket path (${#dir} > 80 characters): $dir"
  mkdir -p -- "$dir"
  [ -z "$(ls -A -- "$dir")" ] || die "DIR must be new or empty: $dir"

  local host ctld_port slurmd_port node mem
  host=$(hostname -s)
  ctld_port=${SLURMCTLD_PORT:-$(free_port)}
  slurmd_port=${SLURMD_PORT:-$(free_port "$ctld_port")}

  # This machine as slurmd sees it: "NodeName=h CPUs=.. Boards=.. SocketsPerBoard=..
  # CoresPerSocket=.. ThreadsPerCore=.. RealMemory=MB". RealMemory is declared 5% under the
  # real figure: a node that reports less memory than slurm.conf declares is drained.
  node=$(SLURM_CONF=/dev/null slurmd -C 2>/dev/null | head -n 1) || true
  [[ $node =~ RealMemory=([0-9]+) ]] || die "'slurmd -C' printed no RealMemory: $node"
  mem=$((BASH_REMATCH[1] * 95 / 100))
  node=$(sed -E -e 's/^NodeName=[^ ]+ //' -e 's/RealMemory=[0-9]+/RealMemory='"$mem"'/' <<<"$node")

  mkdir -p "$dir/state" "$dir/spool"
  : >"$dir/pids"

  # munged: its own key (random, mode 0400), socket, pid, seed and log, all in DIR.
  # --force: run although DIR's parents (e.g. /tmp) are writable by others.
  dd if=/dev/urandom of="$dir/munge.key" bs=1 count=1024 status=none
  chmod 0400 "$dir/munge.key"
  spawn "$dir" munged munged --force --foreground \
    --key-file="$dir/munge.key" --socket="$dir/munge.socket" --pid-file="$dir/munged.pid" \
    --log-file="$dir/munged.log" --seed-file="$dir/munged.seed"

  cat >"$dir/slurm.conf" <<EOF
# Written by $me for a throwaway one-node cluster; everything lives in $dir.
ClusterName=vtolsim
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
ReturnToService=2
# Finished jobs stay visible to 'scontrol show job' for an hour (no accounting here).
MinJobAge=3600
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

  local timeout=${SLURM_CLUSTER_TIMEOUT:-60} deadline state name pid
  deadline=$((SECONDS + timeout))
  until munge -S "$dir/munge.socket" -n </dev/null >/dev/null 2>&1; do
    pid=$(live_pid "$dir" munged) || { show_logs "$dir"; cmd_stop "$dir"; die "munged exited"; }
    [ $SECONDS -lt $deadline ] || { show_logs "$dir"; cmd_stop "$dir"; die "munged did not answer within $timeout s"; }
    sleep 0.1
  done

  spawn "$dir" slurmctld slurmctld -D -f "$dir/slurm.conf"
  spawn "$dir" slurmd slurmd -D -f "$dir/slurm.conf"

  # Wait for the node to be idle; fail early if a daemon dies.
  while :; do
    state=$(SLURM_CONF="$dir/slurm.conf" sinfo -h -n "$host" -o %T 2>/dev/null || true)
    [ "$state" = idle ] && break
    for name in munged slurmctld slurmd; do
      live_pid "$dir" "$name" >/dev/null || { show_logs "$dir"; cmd_stop "$dir"; die "$name exited during start-up (logs in $dir)"; }
    done
    if [ $SECONDS -ge $deadline ]; then
      show_logs "$dir"
      cmd_stop "$dir"
      die "node $host not idle within $timeout s (state '${state:-none}'; logs in $dir)"
    fi
    sleep 0.2
  done
  echo "export SLURM_CONF=$dir/slurm.conf" >"$dir/env.sh"
  say "cluster up in $dir: node $host idle, slurmctld port $ctld_port, slurmd port $slurmd_port"
  cat "$dir/env.sh"
}

cmd_stop() {
  local dir=$1 jobs
  dir=$(realpath -m -- "$dir")
  [ -f "$dir/pids" ] || { say "no cluster recorded in $dir (no $dir/pids)"; return 0; }
  # Cancel this cluster's jobs first, so that no slurmstepd or job process outlives slurmd.
  if live_pid "$dir" slurmctld >/dev/null && live_pid "$dir" slurmd >/dev/null; then
    export SLURM_CONF="$dir/slurm.conf"
    jobs=$(squeue -h -o %A 2>/dev/null || true)
    if [ -n "$jobs" ]; then
      say "cancelling jobs still queued or running: ${jobs//$'\n'/ }"
      # shellcheck disable=SC2086
      scancel $jobs 2>/dev/null || true
      for _ in $(seq 1 300); do
        [ -z "$(squeue -h -o %A 2>/dev/null || true)" ] && break
        sleep 0.1
      done
    fi
  fi
  local rc=0
  stop_daemon "$dir" slurmd || rc=1
  stop_daemon "$dir" slurmctld || rc=1
  stop_daemon "$dir" munged || rc=1
  local left
  left=$(leftovers "$dir")
  if [ -n "$left" ]; then
    say "killing processes left by the cluster's jobs: ${left//$'\n'/ }"
    # shellcheck disable=SC2086
    kill -KILL $left 2>/dev/null || true
    sleep 0.5
    left=$(leftovers "$dir")
    [ -z "$left" ] || { say "still there: ${left//$'\n'/ }"; rc=1; }
  fi
  [ $rc -eq 0 ] && mv "$dir/pids" "$dir/pids.stopped"
  return $rc
}

case "${1:-}" in
  check) [ $# -eq 1 ] || { echo "usage: $me check" >&2; exit 2; }; preflight || exit 3 ;;
  start) [ $# -eq 2 ] || { echo "usage: $me start DIR" >&2; exit 2; }; cmd_start "$2" ;;
  stop) [ $# -eq 2 ] || { echo "usage: $me stop DIR" >&2; exit 2; }; cmd_stop "$2" ;;
  *) echo "usage: $me check | start DIR | stop DIR" >&2; exit 2 ;;
esac
