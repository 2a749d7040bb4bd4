# A throw-away single-node Slurm cluster on loopback, for tests (sourced by bash, as root):
# munged, slurmctld and slurmd run in the foreground as children of this shell, with every
# config, key, socket, state and log file under one directory, on free private ports, so
# nothing touches /etc, systemd or a real cluster on the same machine.
#   slurm_up DIR    starts it and waits until the node is idle; exports SLURM_CONF
#   slurm_down      cancels every job, stops the daemons (only the pids slurm_up started)
# Timeouts everywhere: a broken cluster fails the caller instead of hanging it.

slurm_pids=()  # munged, slurmctld, slurmd: what slurm_down stops, in reverse order
slurm_conf=""  # this cluster's slurm.conf, once written (never a SLURM_CONF from outside)

# Succeeds when nothing listens on 127.0.0.1:PORT.
slurm_port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# Two consecutive free ports; random so that parallel test runs rarely collide.
slurm_free_ports() {
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 40000))
    if slurm_port_free "$p" && slurm_port_free "$((p + 1))"; then
      echo "$p $((p + 1))"
      return 0
    fi
  done
  echo "single_node_slurm: no free port pair found" >&2
  return 1
}

# Polls COMMAND... every 0.1 s until it succeeds, for at most SECONDS of wall time (a deadline,
# not a count, since each try may itself take seconds).
slurm_poll() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.1
  done
}

slurm_node_idle() { [ "$(timeout 5 sinfo -h -N -o %t 2>/dev/null)" = idle ]; }
slurm_no_jobs() { [ -z "$(timeout 5 squeue -h -o %i 2>/dev/null)" ]; }

slurm_up() {
  local d="$1" ports node
  mkdir -p "$d/munge" "$d/state" "$d/spool" "$d/log"
  # munged refuses a key others can read and a socket directory others can write.
  chmod 755 "$d" "$d/munge"
  head -c 1024 /dev/urandom >"$d/munge/munge.key"
  chmod 400 "$d/munge/munge.key"
  local sock="$d/munge/munge.socket.2"
  munged --foreground --force --key-file="$d/munge/munge.key" --socket="$sock" \
    --pid-file="$d/munge/munged.pid" --log-file="$d/log/munged.log" \
    --seed-file="$d/munge/munged.seed" >"$d/log/munged.out" 2>&1 &
  slurm_pids+=($!)
  slurm_poll 10 test -S "$sock" || { echo "single_node_slurm: munged did not start" >&2; return 1; }

  read -r -a ports < <(slurm_free_ports)
  ((${#ports[@]} == 2)) || return 1
  # slurmd -C describes this machine as a node line (NodeName = hostname -s, which slurmd
  # must match); its second line is the uptime.
  node="$(slurmd -C | head -n 1)"
  slurm_conf="$d/slurm.conf"
  export SLURM_CONF="$slurm_conf"
  cat >"$SLURM_CONF" <<CONF
ClusterName=standofftest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
KillWait=5
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  # -c -i: a fresh controller, no state from any earlier cluster.
  slurmctld -D -c -i -f "$SLURM_CONF" >"$d/log/slurmctld.out" 2>&1 &
  slurm_pids+=($!)
  slurmd -D -f "$SLURM_CONF" >"$d/log/slurmd.out" 2>&1 &
  slurm_pids+=($!)
  slurm_poll 30 slurm_node_idle || {
    echo "single_node_slurm: the node did not become idle" >&2
    return 1
  }
}

# Succeeds once PID has exited (a zombie not yet reaped counts as exited).
slurm_gone() {
  local state
  state="$(cut -d ' ' -f 3 "/proc/$1/stat" 2>/dev/null)" || return 0
  [ -z "$state" ] || [ "$state" = Z ]
}

slurm_down() {
  ((${#slurm_pids[@]})) || return 0
  if [ -n "$slurm_conf" ]; then
    # Only ever this cluster, even if the caller's SLURM_CONF points at a real one.
    export SLURM_CONF="$slurm_conf"
    # Running jobs first: their processes belong to slurmstepd, not to this shell.
    timeout 10 scancel --quiet --partition=test 2>/dev/null || true
    slurm_poll 15 slurm_no_jobs || echo "single_node_slurm: jobs still listed at shutdown" >&2
    timeout 10 scontrol shutdown >/dev/null 2>&1 || true
  fi
  local i pid
  for ((i = ${#slurm_pids[@]} - 1; i >= 0; --i)); do
    pid="${slurm_pids[i]}"
    # slurmd and slurmctld exit on `scontrol shutdown`; munged (index 0) has no such request.
    ((i > 0)) || kill -TERM "$pid" 2>/dev/null || true
    slurm_poll 10 slurm_gone "$pid" || kill -TERM "$pid" 2>/dev/null || true
    slurm_poll 5 slurm_gone "$pid" || kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  slurm_pids=()
  slurm_conf=""
}
