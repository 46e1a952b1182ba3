#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for trying and testing `--engine slurm`:
# munged + slurmctld + slurmd from Debian (munge, slurm-wlm), a minimal slurm.conf naming
# this host (proctrack/linuxproc, task/none: no cgroups), everything on the loopback and in
# one state folder, nothing under /etc touched.
#
#   scripts/slurm_local.sh start    # prints the line to paste: export SLURM_CONF=...
#   scripts/slurm_local.sh stop
#   scripts/slurm_local.sh status
#
#   FUZZBALL_SLURM_DIR   state folder (default /tmp/fuzzball-slurm-$UID)
#   FUZZBALL_SLURM_PORT  slurmctld port; slurmd gets the next one (default 16817)
#   FUZZBALL_SLURM_CPUS  CPUs the node offers (default nproc; more lets tasks share cores)
#
# `start` installs the missing Debian packages (as scripts/setup.sh does), then waits until
# the node is idle; it exits 1 with the daemons' log when the cluster does not come up.
set -euo pipefail
DIR=${FUZZBALL_SLURM_DIR:-/tmp/fuzzball-slurm-$(id -u)}
PORT=${FUZZBALL_SLURM_PORT:-16817}
CONF="$DIR/slurm.conf"
usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }
die() { echo "slurm_local.sh: $*" >&2; exit 1; }

pid_alive() { [ -s "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

show_logs() {
  for f in "$DIR"/munged.log "$DIR"/slurmctld.log "$DIR"/slurmd.log; do
    [ -s "$f" ] && { echo "--- $f (last lines)" >&2; tail -n 15 "$f" >&2; }
  done
  return 0
}

write_conf() {
  local host cpus mem
  host=$(hostname -s)
  cpus=${FUZZBALL_SLURM_CPUS:-$(nproc)}
  mem=$(awk '/MemTotal/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  cat >"$CONF" <<EOF
# Written by scripts/slurm_local.sh: a one-node cluster on this machine.
ClusterName=fuzzball-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$DIR/munge.socket
SlurmUser=$(id -un)
SlurmdUser=root
StateSaveLocation=$DIR/ctld
SlurmdSpoolDir=$DIR/d
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
KillWait=5
InactiveLimit=0
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
  "$(dirname "$0")/ensure_packages.sh" munge slurm-wlm
  mkdir -p "$DIR/ctld" "$DIR/d"
  chmod 700 "$DIR"
  if pid_alive "$DIR/slurmctld.pid" && pid_alive "$DIR/slurmd.pid"; then
    echo "slurm_local.sh: already running"; echo "export SLURM_CONF=$CONF"; return 0
  fi
  stop >/dev/null 2>&1 || true
  if [ ! -s "$DIR/munge.key" ]; then
    dd if=/dev/urandom of="$DIR/munge.key" bs=1024 count=1 status=none
    chmod 600 "$DIR/munge.key"
  fi
  write_conf
  munged --force --key-file="$DIR/munge.key" --socket="$DIR/munge.socket" \
    --pid-file="$DIR/munged.pid" --log-file="$DIR/munged.log" --seed-file="$DIR/munged.seed" ||
    { show_logs; die "munged did not start"; }
  export SLURM_CONF=$CONF
  slurmctld -f "$CONF" || { show_logs; die "slurmctld did not start"; }
  slurmd -f "$CONF" || { show_logs; die "slurmd did not start"; }
  local state=""
  for _ in $(seq 1 60); do
    state=$(sinfo -h -N -o '%T' 2>/dev/null | head -n 1 || true)
    case "$state" in idle|mixed|allocated) break ;; esac
    sleep 0.5
  done
  case "$state" in
    idle|mixed|allocated) ;;
    *) show_logs; die "the node did not come up (state '${state:-no answer from slurmctld}')" ;;
  esac
  echo "slurm_local.sh: one-node cluster up ($(hostname -s), ${FUZZBALL_SLURM_CPUS:-$(nproc)} CPUs, state in $DIR)"
  echo "export SLURM_CONF=$CONF"
}

stop() {
  local d pid
  for d in slurmd slurmctld munged; do
    [ -s "$DIR/$d.pid" ] || continue
    pid=$(cat "$DIR/$d.pid")
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
    rm -f "$DIR/$d.pid"
  done
  # Jobs and state of this test cluster do not outlive it.
  rm -rf "$DIR/ctld" "$DIR/d"
  echo "slurm_local.sh: stopped"
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status)
    pid_alive "$DIR/slurmctld.pid" && pid_alive "$DIR/slurmd.pid" || { echo "not running"; exit 1; }
    SLURM_CONF=$CONF sinfo ;;
  -h|--help) usage ;;
  *) usage >&2; exit 2 ;;
esac
