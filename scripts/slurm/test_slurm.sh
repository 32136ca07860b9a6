#!/bin/bash
# The Slurm test of the suite: a real one-node cluster on this machine (munged, slurmctld, slurmd
# on localhost, a scratch slurm.conf with proctrack/linuxproc and no cgroups), an array of 4 shards
# of `mmmsim batch check` over a small generated database, the dependent merge, and the summary
# compared with a single-process run. The daemons are stopped on any exit.
#   scripts/slurm/test_slurm.sh MMMSIM_BINARY [SHARED_DIR]
# Exit 0 pass, 1 fail, 77 skipped (CTest SKIP_RETURN_CODE) only where Slurm cannot start here.
set -uo pipefail
mmmsim="$(readlink -f "${1:?usage: test_slurm.sh MMMSIM_BINARY [SHARED_DIR]}")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shared="${2:-$here/../../../shared}"
skip() { echo "SKIP: Slurm cannot start here: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

for tool in munged slurmctld slurmd sbatch sinfo squeue python3; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (Debian: slurm-wlm, munge)"
done
[[ $(id -u) == 0 ]] || skip "starting munged as the munge user and slurmd needs root"
id munge >/dev/null 2>&1 || skip "no munge user"

scratch="$(mktemp -d /tmp/mmmsim_slurm.XXXXXX)"
chmod 755 "$scratch"
cleanup() {
  for pidfile in "$scratch/slurmd.pid" "$scratch/slurmctld.pid" "$scratch/munge/munged.pid"; do
    [[ -s "$pidfile" ]] && kill "$(cat "$pidfile")" 2>/dev/null
  done
  sleep 0.5
  for pidfile in "$scratch/slurmd.pid" "$scratch/slurmctld.pid" "$scratch/munge/munged.pid"; do
    [[ -s "$pidfile" ]] && kill -9 "$(cat "$pidfile")" 2>/dev/null
  done
  rm -rf "$scratch"
}
trap cleanup EXIT
logs() { for f in "$scratch"/*.log "$scratch"/munge/*.log; do [[ -f "$f" ]] && { echo "--- $f"; tail -n 20 "$f"; }; done; }

# munged on a private socket, so that no other munged on the machine is touched.
mkdir -p "$scratch/munge" && chown munge:munge "$scratch/munge" && chmod 711 "$scratch/munge"
sock="$scratch/munge/munge.socket"
runuser -u munge -- /usr/sbin/munged --socket="$sock" --pid-file="$scratch/munge/munged.pid" \
  --log-file="$scratch/munge/munged.log" --seed-file="$scratch/munge/munged.seed" || { logs; skip "munged did not start"; }
munge -S "$sock" -n | unmunge -S "$sock" >/dev/null || { logs; skip "munge does not authenticate"; }

host="$(hostname -s)"
port=$((20000 + RANDOM % 20000))
mkdir -p "$scratch/state" "$scratch/spool"
cat >"$scratch/slurm.conf" <<CONF
ClusterName=mmmsimtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$scratch/slurm.conf"
slurmctld -c -f "$SLURM_CONF" || { logs; skip "slurmctld did not start"; }
slurmd -f "$SLURM_CONF" || { logs; skip "slurmd did not start"; }
for _ in $(seq 60); do
  [[ "$(sinfo -h -o %T 2>/dev/null)" == idle* ]] && break
  sleep 0.5
done
[[ "$(sinfo -h -o %T 2>/dev/null)" == idle* ]] || { logs; skip "the node did not become idle in 30 s"; }
echo "slurm: node $host idle (ports $port, $((port + 1)))"

# A small database: 16 perturbed scenarios, the real captures, the malformed files.
python3 "$here/../batch_database.py" "$scratch/db" --scenarios 16 --shared "$shared" || fail "cannot generate the database"
items=$(find "$scratch/db" -maxdepth 1 \( -type f -o -type l \) | wc -l)

export MMMSIM="$mmmsim"
start=$(date +%s.%N)
"$here/submit.sh" --wait 4 "$scratch/out" check --dir "$scratch/db" || { logs; cat "$scratch"/out/slurm-*.out; fail "the merge job failed"; }
echo "slurm: array of 4 + merge in $(echo "$(date +%s.%N) - $start" | bc) s"
for i in 0 1 2 3; do [[ -s "$scratch/out/results-$i-of-4.jsonl" ]] || fail "task $i wrote no results"; done
lines=$(cat "$scratch"/out/results-*-of-4.jsonl | wc -l)
[[ $lines == "$items" ]] || fail "$lines result lines for $items items"

"$mmmsim" batch check --dir "$scratch/db" --out "$scratch/single" --jobs 2 --progress none >/dev/null || fail "the single-process run failed"
python3 - "$scratch/out/summary.json" "$scratch/single/summary.json" <<'PY' || fail "the merged summary differs from the single-process run"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for s in (a, b):
    s.pop("timing")
if a != b:
    for k in a:
        if a[k] != b.get(k):
            print("differs:", k, json.dumps(a[k])[:300], "vs", json.dumps(b.get(k))[:300])
    sys.exit(1)
print("slurm: summary of %d items (%s) equals the single-process run" % (a["items"], a["verdicts"]))
PY
echo "PASS"
