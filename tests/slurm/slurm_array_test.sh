#!/bin/bash
# A one-node Slurm cluster on localhost (munged, slurmctld and slurmd from Debian's packages, all
# state in a temporary directory, on ports of their own), a 4-task generate array plus its merge
# job, and the merged dataset compared byte for byte with a single-process run.
#   tests/slurm/slurm_array_test.sh SEEKSIM SOURCE_DIR
# Exits 77 (skipped) when not root or when Slurm or munge is not installed (./run.sh installs them).
set -euo pipefail
seeksim=$(readlink -f "$1") src=$(readlink -f "$2")
if [[ $(id -u) != 0 ]] || ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
  ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
  echo "skipped: needs root and slurmctld, slurmd, sbatch and munged"
  exit 77
fi
work=$(mktemp -d /tmp/seeksim-slurm.XXXXXX)
chmod 755 "$work"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  if [[ -n "${KEEP_SLURM_TEST:-}" ]]; then echo "kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT

# munge: its own key, socket and files.
mkdir -p "$work/munge" && chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed"
sleep 0.5
pids+=("$(cat "$work/munge/munged.pid")")

host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$work/state" "$work/spool" "$work/log"
cat > "$work/slurm.conf" <<CONF
ClusterName=seeksim-test
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$work/log/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 30); do
  if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then break; fi
  sleep 1
done
if ! sinfo -h -o %T | grep -qE '^(idle|mixed|allocated)'; then
  echo "the one-node cluster did not come up:"; sinfo || true
  for f in "$work"/log/*; do echo "== $f"; tail -n 20 "$f"; done
  exit 1
fi
echo "cluster up: $(sinfo -h -o '%P %D %T %c')"

frames=16
args=(--width 160 --height 120)
cd "$work"
"$src/scenarios/datasets/slurm/submit_generate.sh" --wait "$seeksim" st12_green_box $frames "$work/merged" 4 "${args[@]}"
test -f "$work/merged/dataset.json" || { echo "merge produced no dataset"; cat "$work"/seeksim-*.log; exit 1; }
"$seeksim" generate --scenario st12_green_box --frames $frames --out "$work/single" "${args[@]}" --quiet > /dev/null
if diff -r "$work/single" "$work/merged" > "$work/diff.txt"; then
  echo "4-task array + merge == single process, byte for byte ($(find "$work/merged" -type f | wc -l) files)"
else
  echo "the merged dataset differs from the single-process one:"; head -20 "$work/diff.txt"; exit 1
fi
