# A one-node Slurm made by a test (sourced after lib.sh): munged as the munge user with a private socket and
# key, slurmctld and slurmd in the foreground (their PIDs known), a configuration written here with unique
# ports and folders (facts in shared/DESIGN.md "Batch on a cluster"). slurm_stop cancels the jobs first,
# then stops the daemons by PID; the test's trap calls it. SLURM_EXTRA_CONF (lines) is appended to the
# configuration: the benchmark's log settings (millisecond timestamps, debug levels) go there, never the test's.
SLURM_PIDS=()
slurm_free_port() { python3 -c "import socket; s=socket.socket(); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])"; }

slurm_start() {
  local d=$TMP/slurm
  chmod 755 "$TMP"
  mkdir -p "$d/etc" "$d/state" "$d/spool" "$d/log" "$d/munge"
  chown munge:munge "$d/munge"; chmod 700 "$d/munge"
  mkdir -p "$d/munge-run"; chown munge:munge "$d/munge-run"; chmod 755 "$d/munge-run"
  dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
  chown munge:munge "$d/munge/munge.key"; chmod 600 "$d/munge/munge.key"
  MUNGE_SOCKET=$d/munge-run/munge.socket
  runuser -u munge -- munged --foreground --force --socket="$MUNGE_SOCKET" --key-file="$d/munge/munge.key" \
    --pid-file="$d/munge-run/munged.pid" --log-file="$d/munge/munged.log" --seed-file="$d/munge/munged.seed" \
    >"$d/munge/munged.out" 2>&1 &
  SLURM_PIDS+=($!)
  local ctld_port d_port
  ctld_port=$(slurm_free_port); d_port=$(slurm_free_port)
  cat >"$d/etc/slurm.conf" <<CONF
ClusterName=rftest$$
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool/%n
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobCompType=jobcomp/filetxt
JobCompLoc=$d/jobcomp.txt
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
MinJobAge=5
ReturnToService=2
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
NodeName=rfnode NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=rfnode Default=YES MaxTime=INFINITE State=UP
${SLURM_EXTRA_CONF:-}
CONF
  export SLURM_CONF=$d/etc/slurm.conf
  for i in $(seq 1 100); do [ -S "$MUNGE_SOCKET" ] && break; sleep 0.05; done
  slurmctld -D -f "$SLURM_CONF" >"$d/log/slurmctld.out" 2>&1 &
  SLURM_PIDS+=($!)
  slurmd -D -N rfnode -f "$SLURM_CONF" >"$d/log/slurmd.out" 2>&1 &
  SLURM_PIDS+=($!)
  for i in $(seq 1 200); do
    sinfo -h -o %T 2>/dev/null | grep -q idle && return 0
    sleep 0.1
  done
  echo "FAIL the one-node Slurm did not come up"; tail -20 "$d"/log/*; return 1
}

slurm_stop() {
  if [ -n "${SLURM_CONF:-}" ]; then
    local jobs; jobs=$(squeue -h -o %A 2>/dev/null | sort -u)
    [ -n "$jobs" ] && scancel $jobs 2>/dev/null
  fi
  local i
  for ((i = ${#SLURM_PIDS[@]} - 1; i >= 0; i--)); do kill "${SLURM_PIDS[$i]}" 2>/dev/null; done
  for pid in "${SLURM_PIDS[@]}"; do wait "$pid" 2>/dev/null; done
  SLURM_PIDS=()
}
