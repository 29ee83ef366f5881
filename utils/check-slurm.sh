#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
#
# Proves the campaign's SLURM path for real: installs slurm-wlm and munge from Debian when
# missing, starts a private one-node cluster (own munge key and socket, own ports, state in a
# temporary directory), submits a tiny campaign (seconds of simulated time on a short road) as
# a job array with a merge job, waits, checks the merged database and the report, runs a tiny
# calibration as an array of two workers sharing one Optuna storage, and shuts the daemons down
# again (also on failure).
#
# Usage: utils/check-slurm.sh [default|optimized]   (the build to run; default: default)
# Needs root (slurmctld, slurmd and munged run as root, as in a one-node test cluster) and a
# built tree
# (./test.py or ./ns3 build first).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PROFILE=${1:-default}
log() { echo "[check-slurm] $*" >&2; }
die() {
    echo "[check-slurm] error: $*" >&2
    exit 1
}
[ "$(id -u)" = 0 ] || die "needs root (the one-node cluster runs its daemons as root)"

need=""
for c in slurmctld slurmd sbatch munged; do
    command -v "$c" >/dev/null || need="slurm-wlm munge"
done
# The report's statistics and plots and the calibration's optimiser (utils/bootstrap.sh installs
# them too); Debian's packages belong to /usr/bin/python3.
/usr/bin/python3 -c "import numpy, scipy, matplotlib, optuna" 2>/dev/null ||
    need="$need python3-numpy python3-scipy python3-matplotlib python3-optuna"
if [ -n "$need" ]; then
    log "installing:$need"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $need >/dev/null
fi
# Debian starts the daemons at installation where it can: a private cluster needs none of them.

WORK=$(mktemp -d /tmp/intent-sharing-slurm.XXXXXX)
HOST=$(hostname -s)
export SLURM_CONF="$WORK/slurm.conf"
MUNGE_SOCKET="$WORK/munge/munge.socket"

cleanup() {
    set +e
    if [ -f "$WORK/slurmctld.pid" ] || [ -f "$WORK/slurmd.pid" ]; then
        scontrol shutdown >/dev/null 2>&1
        for d in slurmctld slurmd; do
            pidfile="$WORK/$d.pid"
            [ -f "$pidfile" ] || continue
            pid=$(cat "$pidfile")
            for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
            kill "$pid" 2>/dev/null
        done
    fi
    if [ -f "$WORK/munge/munged.pid" ]; then
        kill "$(cat "$WORK/munge/munged.pid")" 2>/dev/null
    fi
    if [ "${KEEP:-0}" = 1 ]; then
        log "kept $WORK"
    else
        rm -rf "$WORK"
    fi
}
trap cleanup EXIT

log "munge: own key and socket in $WORK/munge"
mkdir -p "$WORK/munge"
chmod 700 "$WORK/munge"
dd if=/dev/urandom of="$WORK/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$WORK/munge/munge.key"
munged --force --key-file="$WORK/munge/munge.key" --socket="$MUNGE_SOCKET" \
    --pid-file="$WORK/munge/munged.pid" --log-file="$WORK/munge/munged.log" \
    --seed-file="$WORK/munge/munged.seed"
for _ in $(seq 50); do [ -S "$MUNGE_SOCKET" ] && break; sleep 0.1; done
[ -S "$MUNGE_SOCKET" ] || die "munged did not start ($(cat "$WORK/munge/munged.log"))"

CPUS=$(nproc)
MEM=$(($(free -m | awk '/^Mem:/ {print $2}') * 9 / 10))
mkdir -p "$WORK/state" "$WORK/spool"
cat >"$SLURM_CONF" <<EOF
ClusterName=intent-sharing-ci
SlurmctldHost=$HOST
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
NodeName=$HOST CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=ci Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

log "starting slurmctld and slurmd ($CPUS CPUs, node $HOST)"
slurmctld -i
slurmd
up=0
for _ in $(seq 100); do
    if sinfo -h -o "%t" 2>/dev/null | grep -qE "^(idle|mix|alloc)"; then
        up=1
        break
    fi
    sleep 0.2
done
[ $up = 1 ] || die "the node did not come up: $(sinfo 2>&1 | tail -2); $(tail -5 "$WORK/slurmctld.log")"

log "a tiny campaign as a job array: 2 scenarios x 1 density x 2 predictors x 2 seeds"
start=$(date +%s)
python3 "$ROOT/scenarios/campaign.py" run "$WORK/campaign" --slurm --wait --no-build \
    --profile="$PROFILE" --scenarios no-obstacle obstacle --densities 15 \
    --predictors baseline intent --runs 1 2 --set length=1000 --set warmup=2 --set duration=8 ||
    {
        tail -20 "$WORK"/campaign/slurm/*.out 2>/dev/null
        die "the campaign failed"
    }
log "array and merge took $(($(date +%s) - start)) s"

python3 "$ROOT/scenarios/campaign.py" status "$WORK/campaign" || die "not every run is complete"
merged="$WORK/campaign/outcomes.db"
[ -f "$merged" ] || die "no merged database"
runs=$(/usr/bin/python3 - "$merged" <<'EOF'
import sqlite3, sys
con = sqlite3.connect(sys.argv[1])
n = con.execute("SELECT count(*) FROM runs WHERE status = 'complete'").fetchone()[0]
configs = con.execute("SELECT count(DISTINCT config_id) FROM runs").fetchone()[0]
lanes = con.execute("SELECT count(*) FROM lanes").fetchone()[0]
msgs = con.execute("SELECT count(DISTINCT run_id) FROM messages WHERE type = 'all'").fetchone()[0]
assert configs == 4 and lanes == 6 * n and msgs == n, (configs, lanes, msgs)
print(n)
EOF
) || die "the merged database is not as expected"
[ "$runs" = 8 ] || die "the merged database holds $runs complete runs, not 8"
python3 "$ROOT/scenarios/report.py" "$merged" --out "$WORK/report" >/dev/null ||
    die "the report failed"
for f in study-table.md study-table.csv lane-change-offset-no-obstacle-d15.png \
    lane-change-offset-obstacle-d15.pdf successful-percent-no-obstacle.png \
    successful-per-veh-h-obstacle.pdf; do
    [ -s "$WORK/report/$f" ] || die "the report wrote no $f"
done
log "SLURM campaign: 8 runs complete and merged, report written"

log "a tiny calibration as an array of 2 workers: budget 3 trials of 1 seed x 4 cells"
start=$(date +%s)
python3 "$ROOT/scenarios/calibrate.py" "$WORK/calibration" --slurm --wait --no-build \
    --build-profile="$PROFILE" --slurm-workers 2 --budget 3 --seeds 1 --length 1000 \
    --duration 8 --warmup 2 || {
    tail -20 "$WORK"/calibration/slurm/*.out 2>/dev/null
    die "the calibration failed"
}
log "calibration array took $(($(date +%s) - start)) s"
/usr/bin/python3 - "$WORK/calibration" <<'EOF' || die "the calibration's study is not as expected"
import glob, os, sqlite3, sys
con = sqlite3.connect(os.path.join(sys.argv[1], "study.db"))
states = dict(con.execute("SELECT state, count(*) FROM trials GROUP BY state").fetchall())
# Two workers may both start a last trial: one more than the budget.
assert set(states) == {"COMPLETE"} and states["COMPLETE"] in (3, 4), states
trials = glob.glob(os.path.join(sys.argv[1], "trials", "trial-*"))
assert len(trials) == states["COMPLETE"], trials
for t in trials:
    runs = glob.glob(os.path.join(t, "runs", "*", "outcomes.db"))
    assert len(runs) == 4, (t, runs)
EOF
log "SLURM calibration: every trial complete, by 2 workers on one storage"
