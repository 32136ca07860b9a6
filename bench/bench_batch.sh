#!/bin/bash
# Items per hour: `mmmsim batch check --jobs 2` against a sequential shell loop of single
# `mmmsim check` processes over the same 200 generated items (scripts/batch_database.py: 185
# perturbed scenarios, 3 real captures, 12 malformed files), in the same run. Each side writes
# every item's JSON report. Then compares the two item by item: exit code, counts per reason
# code, frames, and the error message of every malformed item.
#   bench/bench_batch.sh [BUILD_DIR] [REPEATS]     (REPEATS of the batch run, median; default 3)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
repeats="${2:-3}"
mmmsim="$build/cli/mmmsim"
scratch="$(mktemp -d /tmp/mmmsim_bench_batch.XXXXXX)"
trap 'rm -rf "$scratch"' EXIT
python3 "$root/scripts/batch_database.py" "$scratch/db"
n=$(ls "$scratch/db" | wc -l)
now() { date +%s.%N; }

mkdir -p "$scratch/single"
t0=$(now)
for f in "$scratch"/db/*; do
  name="$(basename "$f")"
  rc=0
  "$mmmsim" check "$f" --report "$scratch/single/$name.json" >/dev/null 2>"$scratch/single/$name.err" || rc=$?
  echo "$rc" >"$scratch/single/$name.rc"
done
loop_s=$(echo "$(now) - $t0" | bc)

batch_runs=()
for r in $(seq "$repeats"); do
  rm -rf "$scratch/batch"
  t0=$(now)
  "$mmmsim" batch check --dir "$scratch/db" --out "$scratch/batch" --jobs 2 --progress none >/dev/null
  batch_runs+=("$(echo "$(now) - $t0" | bc)")
done
batch_s=$(printf '%s\n' "${batch_runs[@]}" | sort -n | sed -n "$(((repeats + 1) / 2))p")

python3 - "$scratch" "$n" "$loop_s" "$batch_s" "${batch_runs[*]}" <<'PY'
import json, os, sys
scratch, n, loop_s, batch_s, runs = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
lines = {}
for l in open(os.path.join(scratch, "batch", "results-0-of-1.jsonl")):
    j = json.loads(l)
    lines[j["input"]] = j
mismatch = 0
for name in sorted(os.listdir(os.path.join(scratch, "db"))):
    b = lines[name]
    base = os.path.join(scratch, "single", name)
    rc = int(open(base + ".rc").read())
    ok = rc == b["exit_status"]
    if ok and rc == 2:
        ok = ("mmmsim: " + b["error"] + "\n") in open(base + ".err").read()
    elif ok:
        rep = json.load(open(base + ".json"))
        counts = {k: v for k, v in rep["summary"].items() if v}
        ok = counts == b["counts"] and rep["frames"] == b["frames"]
    if not ok:
        mismatch += 1
        print("MISMATCH", name, rc, json.dumps(b)[:300])
print(f"items: {n} ({sum(1 for l in lines.values() if l['verdict'] == 'error')} malformed), item-by-item mismatches: {mismatch}")
print(f"sequential loop of single `check` processes: {loop_s:.1f} s  -> {n * 3600 / loop_s:,.0f} items/h")
print(f"batch check --jobs 2 (median of [{runs}] s): {batch_s:.1f} s  -> {n * 3600 / batch_s:,.0f} items/h")
print(f"ratio: {loop_s / batch_s:.1f}x (goal >= 2.5x)")
sys.exit(1 if mismatch else 0)
PY
