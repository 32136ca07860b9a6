#!/usr/bin/env bash
# Renders and tracks every stereo scenario (scenarios/stereo: tuning set, scenarios/stereo_eval:
# evaluation set) and prints the tracker's accuracy table (tracker/README.md) as Markdown.
#   scripts/eval_tracker.sh [BUILD_DIR] [OUT_DIR]      (defaults: build, /tmp/mmmsim_eval_tracker)
# Extra arguments for `mmmsim track` can be given in TRACK_ARGS (e.g. TRACK_ARGS="--particles 300").
# Sequences already rendered in OUT_DIR are reused (delete OUT_DIR to re-render).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
out="${2:-/tmp/mmmsim_eval_tracker}"
cli="$build/cli/mmmsim"
[[ -x "$cli" ]] || { echo "eval_tracker.sh: $cli not built (cmake --build $build --target mmmsim)" >&2; exit 2; }
mkdir -p "$out"
reports=()
for set in stereo stereo_eval; do
  for scenario in "$here"/scenarios/$set/*.json; do
    name="$(basename "$scenario" .json)"
    seq="$out/seq/$name"
    if [[ ! -f "$seq/sequence.json" ]]; then
      rm -rf "$seq"
      "$here/scripts/with_display.sh" "$cli" render "$scenario" --out "$seq" --quiet
    fi
    # shellcheck disable=SC2086
    "$cli" track "$seq" --out "$out/$name.hmc.txt" --eval "$out/$name.eval.json" --quiet ${TRACK_ARGS:-}
    reports+=("$set:$out/$name.eval.json")
  done
done
python3 - "${reports[@]}" <<'PY'
import json, sys
groups = ["head", "shoulders", "elbows", "hands"]
print("| set | scenario | frames | " + " | ".join(f"{g} mean / median / max (mm), >100 mm" for g in groups) + " | frames/s |")
print("|---|---|---:|" + "---|" * len(groups) + "---:|")
for arg in sys.argv[1:]:
    set_name, path = arg.split(":", 1)
    j = json.load(open(path))
    name = path.rsplit("/", 1)[-1].replace(".eval.json", "")
    cells = []
    for g in groups:
        e = j["errors"][g]
        cells.append(f"{e['mean_mm']:.1f} / {e['median_mm']:.1f} / {e['max_mm']:.0f}, {100 * e['share_over_100mm']:.1f} %")
    tag = "tuning" if set_name == "stereo" else "eval"
    print(f"| {tag} | {name} | {j['frames']} | " + " | ".join(cells) + f" | {j['fps']:.1f} |")
PY
