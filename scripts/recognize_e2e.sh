#!/usr/bin/env bash
# Action recognition end to end, the seed's whole chain: held-out variants of the action library
# (a seed chosen after the last change to the recognizer) → recognised from the MMM ground truth →
# rendered as stereo scenes in front of ARMAR-III's eye cameras → tracked by the markerless tracker
# (hmc) → f1 → MMM → recognised again. Writes, in OUT_DIR:
#   heldout/            the variants (labels.json, variations.json) — MMM ground truth
#   mmm_eval.json, mmm_confusion.png, mmm_report.html          recognition from the ground truth
#   scenes/, seq/, tracked/ (labels.json, *.hmc.txt, *.mmm.txt) the perception chain
#   tracked_eval.json, tracked_confusion.png, tracked_report.html recognition through perception
#   scripts/recognize_e2e.sh SEED [BUILD_DIR] [OUT_DIR]    (defaults: build, /tmp/mmmsim_recognize_e2e)
# PER_CLASS variants per class (default 10); RATE_HZ: camera rate of the rendered scenes (default 15);
# ONLY: a grep -E pattern on the variant file names (a subset for the perception part); MINUTES:
# start no new sequence after this many minutes (the perception part then covers the variants done,
# taken round-robin over the classes: every class's _000, then every _001, …); MODEL: model JSON
# (default: the built-in one). CPU-heavy: run it with nice. Tracks already in OUT_DIR are reused.
set -euo pipefail
seed="${1:?usage: recognize_e2e.sh SEED [BUILD_DIR] [OUT_DIR]}"
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${2:-$here/build}"
out="${3:-/tmp/mmmsim_recognize_e2e}"
cli="$build/cli/mmmsim"
per_class="${PER_CLASS:-10}"
model_args=()
[[ -n "${MODEL:-}" ]] && model_args=(--model "$MODEL")
[[ -x "$cli" ]] || { echo "recognize_e2e.sh: $cli not built" >&2; exit 2; }
mkdir -p "$out"

if [[ ! -f "$out/heldout/labels.json" ]]; then
  "$cli" recognize generate --seed "$seed" --per-class "$per_class" --out "$out/heldout" \
    --actions "$here/scenarios/data" --actions "$here/scenarios/actions"
fi
"$cli" recognize eval "$out/heldout" "${model_args[@]}" --json "$out/mmm_eval.json" --png "$out/mmm_confusion.png" \
  --html "$out/mmm_report.html" --title "From MMM ground truth (seed $seed)"

# One stereo scene per variant: the subject's height from the variant, placement, clothing and
# lighting drawn from the same seed.
mkdir -p "$out/scenes" "$out/seq" "$out/tracked"
python3 - "$out" "$seed" "${ONLY:-}" "${RATE_HZ:-15}" <<'PY'
import json, os, random, re, sys
out, seed, only, rate_hz = sys.argv[1], int(sys.argv[2]), sys.argv[3], float(sys.argv[4])
variants = json.load(open(f"{out}/heldout/variations.json"))["variants"]
rng = random.Random(seed)
# Clothing the tracker was developed and evaluated with (scenarios/stereo*, tracker/README.md); a
# skin-like shirt (red, tan) is a known tracker failure and would measure the tracker, not recognition.
shirts = [[0.16, 0.16, 0.20], [0.88, 0.88, 0.85], [0.45, 0.25, 0.55], [0.20, 0.35, 0.60], [0.30, 0.45, 0.30]]
skins = [[0.85, 0.64, 0.52], [0.80, 0.60, 0.48], [0.45, 0.30, 0.22], [0.65, 0.47, 0.36]]
backgrounds = [[0.66, 0.70, 0.66], [0.40, 0.42, 0.38], [0.78, 0.78, 0.80], [0.55, 0.52, 0.48]]
for name, v in variants.items():
    stem = name[:-4]
    scene = {
        "name": stem,
        "description": f"Held-out recognition variant {name} ({v['label']}), seed {seed}",
        "rate_hz": rate_hz,
        "subject": {"height_m": v["height_m"], "mass_kg": 70, "x_m": rng.uniform(-0.15, 0.15), "y_m": rng.uniform(2.5, 2.9),
                    "yaw_deg": rng.uniform(175, 185), "skin_rgb": rng.choice(skins), "shirt_rgb": rng.choice(shirts),
                    "trousers_rgb": [0.15, 0.15, 0.2], "shoes_rgb": [0.1, 0.1, 0.1], "sleeves": "long", "shirt_texture": "none"},
        "cameras": {"rig": "armar3", "fovy_deg": 48.5, "width": 640, "height": 480, "robot_joints": {"Cameras": 0.2}},
        "scene": {"background_rgb": rng.choice(backgrounds), "ambient": 0.35, "diffuse": 0.6, "light_direction": [0.3, 0.6, -1.0],
                  "noise_sigma": rng.uniform(2, 5)},
        "motion": {"file": os.path.abspath(f"{out}/heldout/{name}")},
    }
    json.dump(scene, open(f"{out}/scenes/{stem}.json", "w"), indent=1)
# Round-robin over the classes, so that a run stopped early still covers every class.
selected = sorted((n for n in variants if not only or re.search(only, n)), key=lambda n: (n[-7:-4], n))
open(f"{out}/todo.txt", "w").write("".join(n[:-4] + "\n" for n in selected))
PY

start=$(date +%s)
n=0
total=$(wc -l <"$out/todo.txt")
while read -r stem; do
  n=$((n + 1))
  if [[ -n "${MINUTES:-}" && $(( $(date +%s) - start )) -gt $(( MINUTES * 60 )) ]]; then
    echo "recognize_e2e: time limit reached after $((n - 1)) of $total sequences" >&2
    break
  fi
  if [[ ! -f "$out/tracked/$stem.mmm.txt" ]]; then
    if [[ ! -f "$out/seq/$stem/sequence.json" ]]; then
      rm -rf "$out/seq/$stem"
      "$here/scripts/with_display.sh" "$cli" render "$out/scenes/$stem.json" --out "$out/seq/$stem" --quiet </dev/null
    fi
    "$cli" track "$out/seq/$stem" --out "$out/tracked/$stem.hmc.txt" --mmm "$out/tracked/$stem.mmm.tmp" \
      --eval "$out/tracked/$stem.eval.json" --quiet </dev/null
    mv "$out/tracked/$stem.mmm.tmp" "$out/tracked/$stem.mmm.txt"
    rm -rf "$out/seq/$stem/left" "$out/seq/$stem/right"  # the images are large; the track is kept
  fi
  echo "recognize_e2e: $n/$total $stem tracked" >&2
done <"$out/todo.txt"
# The tracked motions done so far, with the labels of their ground truth.
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
variants = json.load(open(f"{out}/heldout/variations.json"))["variants"]
done = {n[:-4] + ".mmm.txt": v["label"] for n, v in variants.items() if os.path.exists(f"{out}/tracked/{n[:-4]}.mmm.txt")}
json.dump(done, open(f"{out}/tracked/labels.json", "w"), indent=1, sort_keys=True)
PY

"$cli" recognize eval "$out/tracked" "${model_args[@]}" --json "$out/tracked_eval.json" --png "$out/tracked_confusion.png" \
  --html "$out/tracked_report.html" --title "Through rendering, tracker and f1 (seed $seed)"
