# Sourced by the slurm.* tests: a single-node Slurm cluster of this machine, in a folder of its
# own (munged, slurmctld and slurmd as root on free loopback ports), stopped when the test exits
# or is killed, its jobs cancelled first.
#   slurm_start DIR     starts it and exports SLURM_CONF; waits until the node takes jobs
#   slurm_stop          stops it (also on exit)

# A port nobody listens on, below the kernel's ephemeral range (32768..) and not $1.
slurm_free_port() {
  local p
  for _ in $(seq 1 50); do
    p=$((20000 + RANDOM % 12000))
    [ "$p" = "${1:-}" ] && continue
    ss -Hltn "sport = :$p" | grep -q . || { echo "$p"; return 0; }
  done
  return 1
}

slurm_stop() {
  local pid
  [ -n "${SLURM_CONF:-}" ] && [ -s "$SLURM_DIR"/slurmctld.pid ] && scancel --name=plugtherm-sweep 2>/dev/null
  for f in "$SLURM_DIR"/slurmd.pid "$SLURM_DIR"/slurmctld.pid "$SLURM_DIR"/munge/munged.pid; do
    [ -s "$f" ] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$f"
  done
}

slurm_start() {
  SLURM_DIR=$1
  local host ctld_port slurmd_port
  for tool in munged slurmctld slurmd sbatch sinfo; do
    command -v "$tool" > /dev/null || { echo "slurm: $tool is missing (scripts/setup.sh installs slurm-wlm and munge)"; return 1; }
  done
  slurm_stop  # daemons a killed run left behind
  rm -rf "$SLURM_DIR" && mkdir -p "$SLURM_DIR"/munge "$SLURM_DIR"/state "$SLURM_DIR"/spool
  chmod 700 "$SLURM_DIR"/munge
  trap slurm_stop EXIT
  trap 'slurm_stop; exit 143' INT TERM
  head -c 1024 /dev/urandom > "$SLURM_DIR"/munge/munge.key
  chmod 400 "$SLURM_DIR"/munge/munge.key
  munged --force --socket="$SLURM_DIR"/munge/munge.socket --key-file="$SLURM_DIR"/munge/munge.key \
    --pid-file="$SLURM_DIR"/munge/munged.pid --log-file="$SLURM_DIR"/munge/munged.log --seed-file="$SLURM_DIR"/munge/munge.seed
  host=$(hostname -s)
  ctld_port=$(slurm_free_port) && slurmd_port=$(slurm_free_port "$ctld_port")
  cat > "$SLURM_DIR"/slurm.conf << CONF
ClusterName=plugtherm
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SLURM_DIR/munge/munge.socket
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/slurmctld.log
SlurmdLogFile=$SLURM_DIR/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=sweeps Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$SLURM_DIR/slurm.conf
  slurmctld -f "$SLURM_CONF" && slurmd -f "$SLURM_CONF" || { tail -5 "$SLURM_DIR"/slurm*.log; return 1; }
  for _ in $(seq 1 100); do
    sinfo -h -o %T 2>/dev/null | grep -qx idle && return 0
    sleep 0.2
  done
  echo "slurm: the node never became idle"; sinfo; tail -5 "$SLURM_DIR"/slurmctld.log "$SLURM_DIR"/slurmd.log
  return 1
}
