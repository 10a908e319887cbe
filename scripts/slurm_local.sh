#!/usr/bin/env bash
# A private single-node Slurm cluster on localhost, for CI and for trying `--launcher slurm`.
#
#   scripts/slurm_local.sh start  [state_dir]   install (Debian slurm-wlm, munge) when missing,
#                                               write slurm.conf, start munged, slurmctld, slurmd
#   scripts/slurm_local.sh stop   [state_dir]   cancel this cluster's jobs, stop the daemons
#                                               started by `start` (their PID files), nothing else
#   scripts/slurm_local.sh status [state_dir]   daemons, sinfo and squeue
#
# The state dir (default /tmp/sacher-slurm) holds everything: slurm.conf, the munge key and
# socket, daemon state, logs and PID files. Slurm commands must read the generated config:
#   export SLURM_CONF=<state_dir>/slurm.conf      (or: source <state_dir>/env.sh)
# Must run as root (slurmctld and slurmd run as root, SlurmUser=root).
# Ports: SACHER_SLURMCTLD_PORT (default 6817) and SACHER_SLURMD_PORT (default 6818).
set -euo pipefail

usage() {
  echo "usage: $0 start|stop|status [state_dir]   (default state dir: /tmp/sacher-slurm)" >&2
  exit 2
}

[[ $# -ge 1 && $# -le 2 ]] || usage
action=$1
state_dir=$(realpath -m "${2:-/tmp/sacher-slurm}")
conf=$state_dir/slurm.conf
munge_dir=$state_dir/munge
munge_socket=$munge_dir/munge.socket
pid_dir=$state_dir/pids
log_dir=$state_dir/log
ctld_port=${SACHER_SLURMCTLD_PORT:-6817}
slurmd_port=${SACHER_SLURMD_PORT:-6818}
export SLURM_CONF=$conf

log() { echo "slurm_local: $*" >&2; }
die() {
  log "error: $*"
  exit 1
}

# PID of a daemon started by this script, when it is still alive with the expected name.
live_pid() {
  local name=$1 pid_file=$pid_dir/$1.pid pid
  [[ -f $pid_file ]] || return 1
  pid=$(<"$pid_file")
  [[ $pid =~ ^[0-9]+$ ]] || return 1
  [[ -r /proc/$pid/comm && $(</proc/"$pid"/comm) == "$name" ]] || return 1
  echo "$pid"
}

install_packages() {
  if command -v munged >/dev/null && command -v slurmctld >/dev/null &&
    command -v slurmd >/dev/null && command -v sbatch >/dev/null; then
    return
  fi
  [[ $(id -u) -eq 0 ]] || die "Slurm is not installed and installing it needs root"
  log "installing slurm-wlm and munge (apt-get)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends slurm-wlm munge
}

write_munge_key() {
  mkdir -p "$munge_dir"
  chmod 0700 "$munge_dir"
  if [[ ! -s $munge_dir/munge.key ]]; then
    if command -v mungekey >/dev/null; then
      mungekey --create --keyfile="$munge_dir/munge.key"
    else
      dd if=/dev/urandom of="$munge_dir/munge.key" bs=1 count=1024 status=none
    fi
  fi
  chmod 0600 "$munge_dir/munge.key"
}

write_conf() {
  local cpus mem_mb margin_mb real_mb def_mem
  cpus=$(nproc)
  mem_mb=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024))
  # Leave room for the OS and the daemons: 10% of memory, at least 512 MB.
  margin_mb=$((mem_mb / 10 > 512 ? mem_mb / 10 : 512))
  real_mb=$((mem_mb - margin_mb))
  ((real_mb > 256)) || die "too little memory for a Slurm node: ${mem_mb} MB"
  # Jobs that name no --mem get an equal share per CPU, so every CPU can run a task at once.
  def_mem=$((real_mb / cpus))
  cat >"$conf.tmp" <<EOF
# Single-node Slurm cluster on localhost, written by scripts/slurm_local.sh.
ClusterName=sacher-local
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
DefMemPerCPU=$def_mem
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
StateSaveLocation=$state_dir/ctld
SlurmdSpoolDir=$state_dir/slurmd
SlurmctldPidFile=$state_dir/run/slurmctld.pid
SlurmdPidFile=$state_dir/run/slurmd.pid
SlurmctldLogFile=$log_dir/slurmctld.log
SlurmdLogFile=$log_dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$real_mb State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  mv "$conf.tmp" "$conf"
}

# Waits for a daemon's own PID file, then records the PID as started by this script.
record_pid() {
  local name=$1 daemon_pid_file=$2 pid
  for _ in $(seq 100); do
    if [[ -s $daemon_pid_file ]]; then
      pid=$(<"$daemon_pid_file")
      if [[ -r /proc/$pid/comm && $(</proc/"$pid"/comm) == "$name" ]]; then
        echo "$pid" >"$pid_dir/$name.pid"
        log "$name started (pid $pid)"
        return
      fi
    fi
    sleep 0.1
  done
  die "$name did not start; its log: $3"
}

start_munged() {
  if live_pid munged >/dev/null; then return; fi
  rm -f "$munge_dir/munged.pid"
  munged --force --socket="$munge_socket" --key-file="$munge_dir/munge.key" \
    --pid-file="$munge_dir/munged.pid" --log-file="$log_dir/munged.log" \
    --seed-file="$munge_dir/munged.seed" ||
    die "munged failed: $(tail -n 5 "$log_dir/munged.log" 2>/dev/null)"
  record_pid munged "$munge_dir/munged.pid" "$log_dir/munged.log"
}

start_slurmctld() {
  if live_pid slurmctld >/dev/null; then return; fi
  rm -f "$state_dir/run/slurmctld.pid"
  slurmctld -f "$conf" || die "slurmctld failed: $(tail -n 20 "$log_dir/slurmctld.log" 2>/dev/null)"
  record_pid slurmctld "$state_dir/run/slurmctld.pid" "$log_dir/slurmctld.log"
}

start_slurmd() {
  if live_pid slurmd >/dev/null; then return; fi
  rm -f "$state_dir/run/slurmd.pid"
  slurmd -f "$conf" -N localhost || die "slurmd failed: $(tail -n 20 "$log_dir/slurmd.log" 2>/dev/null)"
  record_pid slurmd "$state_dir/run/slurmd.pid" "$log_dir/slurmd.log"
}

wait_node_idle() {
  local state=""
  for _ in $(seq 120); do
    state=$(sinfo -h -n localhost -o %T 2>/dev/null | head -n 1 || true)
    case $state in
      idle | mixed | allocated) return ;;
      drain* | down*)
        # A node left down by an earlier cluster run: ask for it back.
        scontrol update NodeName=localhost State=RESUME >/dev/null 2>&1 || true ;;
    esac
    sleep 0.5
  done
  sinfo -R >&2 || true
  tail -n 20 "$log_dir/slurmd.log" "$log_dir/slurmctld.log" >&2 || true
  die "the node did not become idle within 60 s (state: '${state:-unknown}')"
}

do_start() {
  [[ $(id -u) -eq 0 ]] || die "start must run as root (slurmctld and slurmd run as root)"
  install_packages
  mkdir -p "$state_dir"/{ctld,slurmd,run} "$pid_dir" "$log_dir"
  write_munge_key
  write_conf
  printf 'export SLURM_CONF=%q\n' "$conf" >"$state_dir/env.sh"
  start_munged
  start_slurmctld
  start_slurmd
  wait_node_idle
  log "single-node Slurm is up: $(sinfo -h -o '%P %D %T %C' | head -n 1) (partition nodes state cpus A/I/O/T)"
  log "use it with: export SLURM_CONF=$conf   (or: source $state_dir/env.sh)"
}

stop_daemon() {
  local name=$1 pid
  if pid=$(live_pid "$name"); then
    kill -TERM "$pid"
    for _ in $(seq 100); do
      [[ -d /proc/$pid ]] || break
      sleep 0.1
    done
    if [[ -d /proc/$pid ]]; then
      log "$name (pid $pid) ignored SIGTERM; sending SIGKILL"
      kill -KILL "$pid" || true
    fi
    log "$name stopped (pid $pid)"
  fi
  rm -f "$pid_dir/$name.pid"
}

do_stop() {
  # Jobs of this private cluster would outlive slurmd as orphaned job steps: cancel them first.
  if live_pid slurmctld >/dev/null; then
    local jobs
    jobs=$(squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ' || true)
    if [[ -n ${jobs// /} ]]; then
      log "cancelling jobs of this cluster: $jobs"
      # shellcheck disable=SC2086
      scancel $jobs || true
      for _ in $(seq 50); do
        [[ -z $(squeue -h -o %A 2>/dev/null || true) ]] && break
        sleep 0.2
      done
    fi
  fi
  stop_daemon slurmd
  stop_daemon slurmctld
  stop_daemon munged
}

do_status() {
  local name pid up=0
  for name in munged slurmctld slurmd; do
    if pid=$(live_pid "$name"); then
      echo "$name: running (pid $pid)"
      up=$((up + 1))
    else
      echo "$name: not running"
    fi
  done
  echo "SLURM_CONF=$conf"
  if ((up == 3)); then
    sinfo
    squeue
  fi
  ((up == 3))
}

case $action in
  start) do_start ;;
  stop) do_stop ;;
  status) do_status ;;
  *) usage ;;
esac
