#!/usr/bin/env bash
# A private single-node Slurm cluster for the study tests, entirely inside DIR:
#   slurm_cluster.sh start DIR   # munged, slurmctld, slurmd; waits until the node is idle
#   slurm_cluster.sh stop DIR    # stops exactly the daemons `start` wrote pid files for
# Needs root (slurmd runs jobs as their user) and Debian's slurm-wlm and munge. The
# daemons use their own munge socket and free TCP ports, so a site's Slurm or munge on
# the same machine is left alone. Clients find the cluster with SLURM_CONF=DIR/slurm.conf.
set -euo pipefail

mode=${1:-}
dir=${2:-}
[[ ( $mode == start || $mode == stop ) && -n $dir ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }

stop_pid_file() {  # pid file, name: TERM, then KILL after 10 s
  local file=$1 name=$2 pid
  [[ -s $file ]] || return 0
  pid=$(cat "$file")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then
      echo "slurm_cluster: $name (pid $pid) ignored TERM; killing it" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  fi
  rm -f "$file"
}

if [[ $mode == stop ]]; then
  # Jobs first, so slurmd has nothing left to clean up after.
  # scancel only asks: wait (up to 20 s) for the queue to empty.
  if [[ -f $dir/slurm.conf && -s $dir/slurmctld.pid ]]; then
    SLURM_CONF=$dir/slurm.conf scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 200); do
      [[ -z $(SLURM_CONF=$dir/slurm.conf squeue --noheader --user="$(id -un)" 2>/dev/null) ]] && break
      sleep 0.1
    done
  fi
  stop_pid_file "$dir/slurmd.pid" slurmd
  stop_pid_file "$dir/slurmctld.pid" slurmctld
  stop_pid_file "$dir/munge-socket/munged.pid" munged
  # A job step that outlived its slurmd (Snakemake's job script sleeping on a case)
  # still carries this cluster's SLURM_CONF: end it, so no test leaves a process behind.
  for env in /proc/[0-9]*/environ; do
    pid=${env#/proc/}; pid=${pid%/environ}
    [[ $pid == "$$" ]] && continue
    if tr '\0' '\n' <"$env" 2>/dev/null | grep -qxF "SLURM_CONF=$dir/slurm.conf"; then
      echo "slurm_cluster: process $pid of a job outlived the cluster; killing it" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  done
  exit 0
fi

[[ $(id -u) -eq 0 ]] || { echo "slurm_cluster: must run as root (slurmd starts jobs as their user)" >&2; exit 1; }
for tool in munged slurmctld slurmd sinfo sbatch; do
  command -v "$tool" >/dev/null || { echo "slurm_cluster: $tool not found (Debian: apt-get install slurm-wlm munge)" >&2; exit 1; }
done

mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
chmod 755 "$dir"
mkdir -p "$dir/state" "$dir/spool" "$dir/munge" "$dir/munge-socket"
# munged checks that its files are its own and closed to others, and that clients
# can reach its socket.
chown munge:munge "$dir/munge" "$dir/munge-socket"
chmod 700 "$dir/munge"
chmod 755 "$dir/munge-socket"
head -c 1024 /dev/urandom > "$dir/munge/munge.key"
chown munge:munge "$dir/munge/munge.key"
chmod 400 "$dir/munge/munge.key"
runuser -u munge -- munged --socket="$dir/munge-socket/munge.socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge-socket/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"

free_port() { /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
host=$(hostname -s)
cpus=$(nproc)
mem_mb=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
cat > "$dir/slurm.conf" <<EOF
ClusterName=hdisimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge-socket/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
MinJobAge=600
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$dir/slurm.conf
slurmctld -c -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N "$host"
for _ in $(seq 60); do
  state=$(sinfo -h -o %t 2>/dev/null || true)
  if [[ $state == idle ]]; then
    echo "slurm_cluster: node $host idle ($cpus CPUs, $mem_mb MB); SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.5
done
echo "slurm_cluster: the node did not become idle in 30 s (sinfo: ${state:-no answer}); logs in $dir" >&2
tail -n 5 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
exit 1
