#!/usr/bin/env bash
# The tracker on a generated evaluation suite (`mmmsim render-suite`): draws COUNT scenes from
# SUITE_SEED (real captures from ../shared/data/external — the C3D fitted first — and the keyframe
# motions of scenarios/stereo*), renders each, tracks it once per tracker seed and prints the pass
# rate over scene × seed with a 95 % Wilson interval, the longest head loss, and the worst runs.
#   scripts/eval_tracker_suite.sh [BUILD_DIR] [OUT_DIR]   (defaults: build, /tmp/mmmsim_suite<SEED>)
# Environment: SUITE_SEED (default 20261217), COUNT (40), SEEDS ("1 2 3"), TRACK_ARGS (extra `track`
# options), JOBS (parallel renders/tracks, default 2). Rendered sequences and tracks in OUT_DIR are reused.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
suite_seed="${SUITE_SEED:-20261217}"
out="${2:-/tmp/mmmsim_suite$suite_seed}"
count="${COUNT:-40}"
seeds="${SEEDS:-1 2 3}"
jobs="${JOBS:-2}"
cli="$build/cli/mmmsim"
data="$here/../shared/data/external"
[[ -x "$cli" ]] || { echo "eval_tracker_suite.sh: $cli not built (cmake --build $build --target mmmsim)" >&2; exit 2; }
mkdir -p "$out/captures"

# Real captures: KIT XML and BVH as they are; the C3D through marker fitting, stored as KIT XML so
# that the fitted body height travels with it (the renderer scales the root path by it).
cp -n "$data/mmm/kitml_00001_mmm.xml" "$data/bvh/"*.bvh "$out/captures/"
if [[ ! -f "$out/captures/cmu_01_01_fit.xml" ]]; then
  "$cli" fit "$data/c3d/cmu_01_01.c3d" --markerset cmu --out "$out/cmu_01_01_fit.txt" --report "$out/cmu_01_01_fit.json" --quiet
  height=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['height_m'])" "$out/cmu_01_01_fit.json")
  "$cli" convert --from mmm --to kit --height "$height" "$out/cmu_01_01_fit.txt" "$out/captures/cmu_01_01_fit.xml" >/dev/null 2>&1
fi
"$cli" render-suite --count "$count" --seed "$suite_seed" --out "$out" --captures "$out/captures" \
  --scenes "$here/scenarios/stereo" --scenes "$here/scenarios/stereo_eval"

render_and_track() {  # scene file → sequence and one track per seed
  local scene="$1" name seq
  name="$(basename "$scene" .json)"
  seq="$out/seq/$name"
  if [[ ! -f "$seq/sequence.json" ]]; then
    rm -rf "$seq"
    "$here/scripts/with_display.sh" "$cli" render "$scene" --out "$seq" --quiet 2>/dev/null
  fi
  for seed in $seeds; do
    mkdir -p "$out/seed$seed"
    [[ -f "$out/seed$seed/$name.eval.json" ]] && continue
    # shellcheck disable=SC2086
    "$cli" track "$seq" --out "$out/seed$seed/$name.hmc.txt" --eval "$out/seed$seed/$name.eval.json" \
      --seed "$seed" --threads 1 --quiet ${TRACK_ARGS:-}
  done
}
export -f render_and_track
export out cli here seeds TRACK_ARGS
ls "$out"/scenes/*.json | xargs -P "$jobs" -I{} bash -c 'render_and_track "$1"' _ {}

python3 - "$out" "$seeds" <<'PY'
import json, math, sys, os
out, seeds = sys.argv[1], sys.argv[2].split()
suite = json.load(open(f"{out}/suite.json"))
def passes(e):
    return (e["hands"]["mean_mm"] <= 50 and e["elbows"]["mean_mm"] <= 70 and e["head"]["mean_mm"] <= 30
            and e["hands"]["share_over_100mm"] <= 0.05)
def longest_head_loss_s(j):
    frames = j["per_frame"] if "per_frame" in j else None
    head = [f["head_mm"] for f in frames] if frames else j["errors"]["head"].get("per_frame_mm", [])
    run = best = 0
    for h in head:
        run = run + 1 if h > 100 else 0
        best = max(best, run)
    return best / j.get("rate_hz", 30.0)
def wilson(k, n, z=1.96):
    if n == 0: return (0.0, 0.0)
    p = k / n; d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d; h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))
rows, k, n, real_k, real_n, worst_loss = [], 0, 0, 0, 0, (0.0, "")
for s in suite["scenes"]:
    runs = []
    for seed in seeds:
        j = json.load(open(f"{out}/seed{seed}/{s['name']}.eval.json"))
        e = j["errors"]; ok = passes(e); loss = longest_head_loss_s(j)
        runs.append((ok, e["hands"]["mean_mm"], e["hands"]["share_over_100mm"], e["head"]["mean_mm"], loss))
        k += ok; n += 1
        if s["motion_source"].startswith("capture:"): real_k += ok; real_n += 1
        if loss > worst_loss[0]: worst_loss = (loss, f"{s['name']} seed {seed}")
    rows.append((sum(r[0] for r in runs), s, runs))
lo, hi = wilson(k, n)
print(f"Suite seed {suite['suite_seed']}: {len(suite['scenes'])} scenes × tracker seeds {', '.join(seeds)}\n")
print(f"**{k} of {n} runs pass every bar ({100 * k / n:.1f} %, 95 % Wilson interval {100 * lo:.1f}–{100 * hi:.1f} %)**; "
      f"scenes with captured motion: {real_k} of {real_n}; longest head loss (head > 100 mm): {worst_loss[0]:.2f} s ({worst_loss[1] or '—'})\n")
print("| scene | motion | " + " | ".join(f"seed {s}: hands mean, >100 mm, head mean" for s in seeds) + " | pass |")
print("|---|---|" + "---|" * len(seeds) + "---:|")
for passed, s, runs in sorted(rows, key=lambda r: (r[0], -sum(x[1] for x in r[2]))):
    cells = [f"{r[1]:.0f} mm, {100 * r[2]:.0f} %, {r[3]:.0f} mm" for r in runs]
    print(f"| {s['name']} | {s['motion_source']} | " + " | ".join(cells) + f" | {passed} of {len(runs)} |")
PY
