#!/usr/bin/env bash
# Starts and stops a throw-away single-node Slurm cluster (slurmctld + slurmd on this
# machine, one partition "debug") for CI tests such as tests/sweep. Needs root and the
# Debian packages slurmctld, slurmd, slurm-client and munge (scripts/install-deps.sh).
#
#   eval "$(scripts/slurm-single-node.sh start DIR)"   # prints: export SLURM_CONF=DIR/slurm.conf
#   sbatch ...; squeue ...
#   scripts/slurm-single-node.sh stop DIR
#
# Everything of the cluster (slurm.conf, state, spool, logs, pid files) lives under DIR.
# munged is started only if `munge -n | unmunge` does not already work; stop then ends
# it too (DIR/munged.pid exists only when start launched it). Diagnostics go to stderr;
# a failed start prints the daemons' log tails. Exits 77 (skip) without root or Slurm.
# Ports: SLURM_CI_CTLD_PORT (default 16817) and that + 1 for slurmd; the daemons talk
# over 127.0.0.1, so the host name need not resolve.
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin"

say() { echo "slurm-single-node: $*" >&2; }
usage() { say "usage: $0 start|stop DIR"; exit 2; }
[ $# -eq 2 ] || usage
action=$1
if [ "$action" = start ]; then
  [ "$(id -u)" -eq 0 ] || { say "needs root (runs slurmctld, slurmd and munged); skipping"; exit 77; }
  for b in slurmctld slurmd sinfo sbatch squeue scancel munged munge unmunge; do
    command -v "$b" >/dev/null || { say "'$b' not found; run scripts/install-deps.sh; skipping"; exit 77; }
  done
  mkdir -p "$2"
elif [ ! -d "$2" ]; then
  say "no such directory: $2; nothing to stop"; exit 0
fi
dir=$(cd "$2" && pwd)
conf=$dir/slurm.conf

# alive PID: true while PID runs. A killed daemon is re-parented to PID 1, which here may
# reap late, so a zombie ("Z" in /proc/PID/stat) counts as gone.
alive() { [ -r "/proc/$1/stat" ] && [ "$(cut -d' ' -f3 "/proc/$1/stat" 2>/dev/null)" != Z ]; }

# stop_pidfile FILE: SIGTERM the pid in FILE, wait up to 5 s, then SIGKILL.
stop_pidfile() {
  local f=$1 pid i
  [ -s "$f" ] || return 0
  pid=$(cat "$f")
  if alive "$pid"; then
    kill "$pid" 2>/dev/null || true
    for i in $(seq 50); do alive "$pid" || break; sleep 0.1; done
    if alive "$pid"; then say "pid $pid ($f) ignored SIGTERM; SIGKILL"; kill -9 "$pid" 2>/dev/null || true; fi
    stopped+=("$pid")
  fi
  rm -f "$f"
}

stopped=()   # pids that stop_pidfile ended
any_left() { local p; for p in "$@"; do [ -e "/proc/$p" ] && return 0; done; return 1; }

do_stop() {
  if [ -f "$conf" ] && [ -s "$dir/slurmctld.pid" ] && alive "$(cat "$dir/slurmctld.pid")"; then
    # Cancel what still runs, so that no slurmstepd outlives slurmd.
    SLURM_CONF=$conf timeout 10 scancel --partition=debug 2>/dev/null || true
    for _ in $(seq 20); do
      [ -z "$(SLURM_CONF=$conf timeout 5 squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.25
    done
  fi
  stop_pidfile "$dir/slurmd.pid"
  stop_pidfile "$dir/slurmctld.pid"
  stop_pidfile "$dir/munged.pid"   # present only if start launched munged
  # PID 1 here reaps orphans only every ~2 s; wait (up to 4 s) until it has, so that a
  # plain `pgrep -x slurmd` right after stop comes back empty.
  local i
  for i in $(seq 40); do any_left "${stopped[@]}" || break; sleep 0.1; done
}

fail() {
  say "start failed: $*"
  local f
  for f in "$dir"/log/*; do if [ -s "$f" ]; then echo "--- $f:" >&2; tail -n 25 "$f" >&2; fi; done
  do_stop
  exit 1
}

do_start() {
  mkdir -p "$dir"/{state,spool,log}

  # munge: the key only if missing; the daemon only if credentials don't work yet.
  if [ ! -s /etc/munge/munge.key ]; then
    say "creating /etc/munge/munge.key"
    mkdir -p /etc/munge
    ( umask 077; dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none )
    chmod 400 /etc/munge/munge.key
    if id munge >/dev/null 2>&1; then chown munge:munge /etc/munge /etc/munge/munge.key; fi
  fi
  if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    say "starting munged"
    # /run/munge holds the socket. munged runs as root here; --force turns its ownership
    # checks (key and directories owned by munge, not root) into warnings.
    if [ ! -d /run/munge ]; then
      install -d -m 755 /run/munge; if id munge >/dev/null 2>&1; then chown munge:munge /run/munge; fi
    fi
    munged --force --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" \
      --seed-file="$dir/state/munged.seed" </dev/null >>"$dir/log/munged.out" 2>&1 \
      || fail "munged did not start"
    munge -n | unmunge >/dev/null 2>&1 || fail "munge -n | unmunge fails after starting munged"
  fi

  local host cpus mem_mb port p
  host=$(hostname -s)
  cpus=$(nproc)
  mem_mb=$(( $(awk '/^MemTotal:/ {print $2}' /proc/meminfo) * 95 / 100 / 1024 ))
  port=${SLURM_CI_CTLD_PORT:-16817}
  # A cluster already up on these ports (from this DIR or another) would answer sinfo.
  for p in "$port" $((port + 1)); do
    if timeout 2 bash -c "exec 3<>/dev/tcp/127.0.0.1/$p" 2>/dev/null; then
      fail "port $p is in use (another cluster? set SLURM_CI_CTLD_PORT)"
    fi
  done
  cat >"$conf" <<EOF
# Written by scripts/slurm-single-node.sh: a single-node cluster for CI.
ClusterName=claydem-ci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
MailProg=/bin/true
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

  # The daemons fork into the background; their stdio must not keep a caller's
  # $(...) pipe open, so it goes to files.
  say "starting slurmctld and slurmd ($host, $cpus CPUs, ${mem_mb} MB, ports $port/$((port + 1)))"
  slurmctld -f "$conf" </dev/null >>"$dir/log/slurmctld.out" 2>&1 || fail "slurmctld exited with $?"
  slurmd -f "$conf" </dev/null >>"$dir/log/slurmd.out" 2>&1 || fail "slurmd exited with $?"

  local i b pf state=""
  for i in $(seq 60); do   # up to ~30 s
    state=$(SLURM_CONF=$conf timeout 5 sinfo -h -o %T 2>/dev/null || true)
    [ "$state" = idle ] && break
    for b in slurmctld slurmd; do
      pf=$dir/$b.pid
      if [ -s "$pf" ]; then alive "$(cat "$pf")" || fail "$b died"
      elif [ "$i" -gt 4 ]; then fail "$b wrote no pid file"; fi
    done
    sleep 0.5
  done
  [ "$state" = idle ] || fail "node not idle after 30 s (sinfo: '${state:-no answer}')"
  say "up: node $host idle"
  echo "export SLURM_CONF=$conf"
}

case $action in
  start) do_start ;;
  stop) do_stop; say "stopped ($dir)" ;;
  *) usage ;;
esac
