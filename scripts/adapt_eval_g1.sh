#!/usr/bin/env bash
# Runs `mmmsim adapt --robot g1` on issue 21's acceptance inputs (kitml_00001, cmu_131_01 BVH, the
# fitted cmu_01_01 C3D, the bundled scenarios), checks each output with `mmmsim check --robot g1`
# (with --dynamics when this build has it) and prints the README's table: verdicts, segment errors
# against the MMM (score), the feet (lowest / highest point, largest stance slide), the time stretch,
# peak torque ratios when the check reports them, time.
#   scripts/adapt_eval_g1.sh [BUILD_DIR] [OUT_DIR]      (defaults: build, /tmp/mmmsim_adapt_eval_g1)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
out="${2:-/tmp/mmmsim_adapt_eval_g1}"
cli="$build/cli/mmmsim"
data="$here/../shared/data/external"
scene="$here/../shared/data/robots/unitree_g1/scene.xml"
[[ -x "$cli" ]] || { echo "adapt_eval_g1.sh: $cli not built (cmake --build $build --target mmmsim)" >&2; exit 2; }
mkdir -p "$out"
dynamics=()
"$cli" check --help 2>/dev/null | grep -q -- "--dynamics" && dynamics=(--dynamics)
[[ -f "$out/cmu_01_01.mmm.txt" ]] || "$cli" fit "$data/c3d/cmu_01_01.c3d" --markerset cmu --out "$out/cmu_01_01.mmm.txt" >/dev/null
inputs=("$data/mmm/kitml_00001_mmm.xml" "$data/bvh/cmu_131_01.bvh" "$out/cmu_01_01.mmm.txt")
for s in "$here"/scenarios/data/*.json "$here"/scenarios/actions/*.json; do inputs+=("$s"); done
rows=()
for input in "${inputs[@]}"; do
  name="$(basename "$input")"; name="${name%%.*}"
  stem="$out/$name"
  start=$(date +%s.%N)
  set +e
  "$cli" adapt --robot g1 --robot-mjcf "$scene" "${dynamics[@]}" "$input" --out "$stem.txt" --report "$stem.json" >"$stem.log" 2>&1
  code=$?
  set -e
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  check=skipped
  if [[ $code -eq 0 ]]; then
    set +e; "$cli" check --robot g1 --robot-mjcf "$scene" "${dynamics[@]}" "$stem.txt" --report "$stem.check.json" >/dev/null 2>&1; c=$?; set -e
    check=$([[ $c -eq 0 ]] && echo pass || echo "FAIL($c)")
  fi
  rows+=("$name|$code|$check|$stem|$seconds")
done
python3 - "${#dynamics[@]}" "${rows[@]}" <<'PY'
import json, os, sys
dyn = sys.argv[1] != "0"
print(f"| input | adapt exit | `check --robot g1{' --dynamics' if dyn else ''}` | input check | segments median / p95 [°] (worst) | arms median [°] | feet lowest … highest [mm] | stance slide max [mm] | stretch | peak torque / limit | rounds | time [s] |")
print("|---|---:|---|---|---|---:|---|---:|---:|---|---:|---:|")
for row in sys.argv[2:]:
    name, code, check, stem, seconds = row.split("|")
    try:
        j = json.load(open(stem + ".json"))
    except Exception:
        print(f"| {name} | {code} | {check} | – | – | – | – | – | – | – | – | {float(seconds):.1f} |"); continue
    seg = {s["segment"]: s["deg"] for s in j["score"]["segments"]}
    worst = max(seg, key=lambda s: seg[s]["median"])
    arms = max(seg[s]["median"] for s in seg if s.startswith(("upper_arm", "forearm")))
    feet = j.get("feet", [])
    lo = min(f["lowest_mm"] for f in feet); hi = max(f["highest_mm"] for f in feet)
    slide = max(f["stance_slip_max_mm"] for f in feet)
    stretch = j["stages"]["timing"].get("stretch", 1.0)
    torque = "–"
    if os.path.exists(stem + ".check.json"):
        c = json.load(open(stem + ".check.json"))
        d = c.get("dynamics") or {}
        if "peak_torque_ratio" in d: torque = f'{d["peak_torque_ratio"]:.2f}' + (f' ({d.get("peak_torque_joint", "")})' if d.get("peak_torque_joint") else "")
    inp = j["input_check"]
    counts = " ".join(f"{k} {v}" for k, v in inp["counts"].items())
    print(f'| {name} | {code} | {check} | {inp["verdict"]}{(" (" + counts + ")") if counts else ""} | {seg[worst]["median"]:.1f} / {seg[worst]["p95"]:.1f} ({worst}) | {arms:.1f} | '
          f'{lo:.1f} … {hi:.1f} | {slide:.1f} | {stretch:.2f} | {torque} | {len(j["rounds"])} | {float(seconds):.1f} |')
PY
