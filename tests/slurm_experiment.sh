#!/usr/bin/env bash
# The Slurm path for real: sets up a one-node Slurm cluster from Debian's slurm-wlm
# (munge, slurmctld and slurmd on this host), submits docs/experiment.sbatch as a job
# array of 3 shards into one folder, waits, runs the plain resume, and compares the
# folder byte for byte with an unsharded run.
#
#     tests/slurm_experiment.sh [--install] [MIEN_BINARY]
#
# With --install it installs slurm-wlm and munge with apt-get when they are missing.
# It needs root (slurmd, munged and the root SlurmUser). Where it cannot run (no root,
# no packages) it says so on one line starting with "SKIPPED" and exits 0; a failed
# comparison exits 1.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)

install=0
if [ "${1:-}" = "--install" ]; then
    install=1
    shift
fi
mien=${1:-$repo/target/debug/mien}
mien=$(realpath "$mien")

skip() {
    echo "SKIPPED: Slurm experiment test: $*"
    exit 0
}

[ "$(id -u)" = 0 ] || skip "needs root to run munged and slurmd"
[ -x "$mien" ] || { echo "no mien binary at $mien (build it first)" >&2; exit 1; }
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    if [ "$install" = 1 ] && command -v apt-get >/dev/null; then
        echo "installing slurm-wlm and munge with apt-get"
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >/dev/null \
            || skip "apt-get could not install slurm-wlm and munge"
    else
        skip "slurmctld and munged are not installed (run with --install, or apt-get install slurm-wlm munge)"
    fi
fi

work=$(mktemp -d /tmp/mien-slurm.XXXXXX)
pids=()
cleanup() {
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    sleep 1
    rm -rf "$work"
}
trap cleanup EXIT

host=$(hostname -s)
mkdir -p "$work/state" "$work/spool" "$work/munge" "$work/log" "$work/shared"

# munge: a fresh key and its own socket, so nothing of the host's is touched.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$work/munge/munge.key"
socket=$work/munge/munge.socket
munged --force --key-file="$work/munge/munge.key" --socket="$socket" \
    --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" \
    --seed-file="$work/munge/munged.seed"
sleep 1
pids+=("$(cat "$work/munge/munged.pid")")

cpus=$(nproc)
cat > "$work/slurm.conf" <<CONF
ClusterName=mien-test
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf

slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 60); do
    [ -s "$work/slurmctld.pid" ] && [ -s "$work/slurmd.pid" ] && break
    sleep 0.5
done
pids+=("$(cat "$work/slurmctld.pid")" "$(cat "$work/slurmd.pid")")
for _ in $(seq 1 60); do
    state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 1
done
[ "$state" = idle ] || { echo "the Slurm node did not come up ($state)" >&2; tail -20 "$work/log/"*.log >&2; exit 1; }

design=$repo/experiments/mouth-dampening.ron
echo "submitting a 3-task array job of $design"
sbatch --wait --array=1-3 --chdir="$work" \
    --export=ALL,MIEN="$mien",DESIGN="$design",OUT="$work/shared" \
    "$repo/docs/experiment.sbatch" \
    || { echo "the array job failed" >&2; cat "$work"/mien-experiment-*.log >&2; exit 1; }
grep -h "shard" "$work"/mien-experiment-*.log
"$mien" experiment "$design" --out "$work/shared"
"$mien" experiment "$design" --out "$work/whole" 2>/dev/null
if diff -r "$work/shared" "$work/whole" >/dev/null; then
    echo "ok: 3 Slurm array tasks into one folder plus a resume equal an unsharded run ($(ls "$work/whole/trials" | wc -l) trials)"
else
    diff -rq "$work/shared" "$work/whole" >&2 || true
    echo "FAILED: the sharded folder differs from the unsharded one" >&2
    exit 1
fi
