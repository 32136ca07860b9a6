#!/usr/bin/env bash
# Runs `mmmsim adapt` on the acceptance inputs (the real captures in ../shared/data/external and the
# checker's scenarios) in both timing modes, checks each output with `mmmsim check` and prints the
# README's table (verdicts, stretch, deviation from f2, time).
#   scripts/adapt_eval.sh [BUILD_DIR] [OUT_DIR]      (defaults: build, /tmp/mmmsim_adapt_eval)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
out="${2:-/tmp/mmmsim_adapt_eval}"
cli="$build/cli/mmmsim"
data="$here/../shared/data/external"
[[ -x "$cli" ]] || { echo "adapt_eval.sh: $cli not built (cmake --build $build --target mmmsim)" >&2; exit 2; }
mkdir -p "$out"
# The C3D goes through marker fitting first, as a user would.
[[ -f "$out/cmu_01_01.mmm.txt" ]] || "$cli" fit "$data/c3d/cmu_01_01.c3d" --markerset cmu --out "$out/cmu_01_01.mmm.txt" >/dev/null
inputs=("$data/mmm/kitml_00001_mmm.xml" "$data/bvh/cmu_131_01.bvh" "$out/cmu_01_01.mmm.txt")
for s in clap touch_head scratch_back fast_punch wave reach_forward point bow; do inputs+=("$here/scenarios/data/$s.json"); done
rows=()
for input in "${inputs[@]}"; do
  name="$(basename "$input")"; name="${name%%.*}"
  for timing in stretch keep; do
    stem="$out/$name.$timing"
    start=$(date +%s.%N)
    set +e
    "$cli" adapt "$input" --out "$stem.txt" --timing "$timing" --report "$stem.json" >"$stem.log" 2>&1
    code=$?
    set -e
    seconds=$(echo "$(date +%s.%N) - $start" | bc)
    check=skipped
    if [[ $code -eq 0 ]]; then
      set +e; "$cli" check "$stem.txt" >/dev/null 2>&1; c=$?; set -e
      check=$([[ $c -eq 0 ]] && echo pass || echo "FAIL($c)")
    fi
    rows+=("$name|$timing|$code|$check|$stem.json|$seconds")
  done
done
python3 - "${rows[@]}" <<'PY'
import json, sys
print("| input | timing | adapt exit | `check` of the output | input check (f2) | frames solved | stretch | torso / head p95 [°] | arms p95 [°] (worst segment) | hands p95 [mm] | rounds | time [s] |")
print("|---|---|---:|---|---|---:|---:|---:|---|---:|---:|---:|")
for row in sys.argv[1:]:
    name, timing, code, check, report, seconds = row.split("|")
    try:
        j = json.load(open(report))
    except Exception:
        print(f"| {name} | {timing} | {code} | {check} | – | – | – | – | – | – | – | {float(seconds):.1f} |"); continue
    seg = {s["segment"]: s["deg"] for s in j["deviation"]["segments"]}
    arms = max((s for s in seg if s.startswith(("upperarm", "forearm", "hand"))), key=lambda s: seg[s]["p95"])
    hands = max(h["mm"]["p95"] for h in j["deviation"]["hands"])
    t = j["stages"]["timing"]
    stretch = f'{t["stretch"]:.2f}' if timing == "stretch" else "1 (kept)"
    inp = j["input_check"]
    solved = j["stages"]["retarget"]["frames_solved_any_round"]
    print(f'| {name} | {timing} | {code} | {check} | {inp["verdict"]} ({inp["violations"]}) | {solved} / {j["stages"]["retarget"]["frames"]} | {stretch} | '
          f'{seg["torso"]["p95"]:.1f} / {seg["head"]["p95"]:.1f} | {seg[arms]["p95"]:.1f} ({arms}) | {hands:.0f} | {len(j["rounds"])} | {float(seconds):.1f} |')
PY
