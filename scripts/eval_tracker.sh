#!/usr/bin/env bash
# Renders and tracks every stereo scenario (scenarios/stereo: tuning set, scenarios/stereo_eval:
# evaluation set) and prints the tracker's accuracy tables (tracker/README.md) as Markdown.
#   scripts/eval_tracker.sh [BUILD_DIR] [OUT_DIR]      (defaults: build, /tmp/mmmsim_eval_tracker)
# SEEDS="1 2 3" tracks every sequence once per tracker seed (default: 1). The first table is that of
# the first seed; with several seeds a second one gives, per scenario, each seed's hand error and
# share of frames over 100 mm and how many seeds pass every acceptance bar.
# Extra arguments for `mmmsim track` can be given in TRACK_ARGS (e.g. TRACK_ARGS="--particles 300"),
# a subset of scenarios in ONLY (a grep -E pattern on the scenario names).
# Sequences already rendered in OUT_DIR/seq are reused (delete it to re-render).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
out="${2:-/tmp/mmmsim_eval_tracker}"
seeds="${SEEDS:-1}"
cli="$build/cli/mmmsim"
[[ -x "$cli" ]] || { echo "eval_tracker.sh: $cli not built (cmake --build $build --target mmmsim)" >&2; exit 2; }
mkdir -p "$out"
reports=()
for set in stereo stereo_eval; do
  for scenario in "$here"/scenarios/$set/*.json; do
    name="$(basename "$scenario" .json)"
    if [[ -n "${ONLY:-}" ]] && ! grep -qE "$ONLY" <<<"$name"; then continue; fi
    seq="$out/seq/$name"
    if [[ ! -f "$seq/sequence.json" ]]; then
      rm -rf "$seq"
      "$here/scripts/with_display.sh" "$cli" render "$scenario" --out "$seq" --quiet
    fi
    for seed in $seeds; do
      mkdir -p "$out/seed$seed"
      # shellcheck disable=SC2086
      "$cli" track "$seq" --out "$out/seed$seed/$name.hmc.txt" --eval "$out/seed$seed/$name.eval.json" --seed "$seed" --quiet ${TRACK_ARGS:-}
    done
    reports+=("$set:$name")
  done
done
python3 - "$out" "$seeds" "${reports[@]}" <<'PY'
import json, sys
out, seeds, reports = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
groups = ["head", "shoulders", "elbows", "hands"]
def load(seed, name):
    return json.load(open(f"{out}/seed{seed}/{name}.eval.json"))
def passes(j):
    e = j["errors"]
    return (e["hands"]["mean_mm"] <= 50 and e["elbows"]["mean_mm"] <= 70 and e["head"]["mean_mm"] <= 30
            and e["hands"]["share_over_100mm"] <= 0.05)
def tag(set_name):
    return "tuning" if set_name == "stereo" else "eval"
print(f"Seed {seeds[0]}:\n")
print("| set | scenario | frames | " + " | ".join(f"{g} mean / median / max (mm), >100 mm" for g in groups) + " | frames/s |")
print("|---|---|---:|" + "---|" * len(groups) + "---:|")
for arg in reports:
    set_name, name = arg.split(":", 1)
    j = load(seeds[0], name)
    cells = []
    for g in groups:
        e = j["errors"][g]
        cells.append(f"{e['mean_mm']:.1f} / {e['median_mm']:.1f} / {e['max_mm']:.0f}, {100 * e['share_over_100mm']:.1f} %")
    print(f"| {tag(set_name)} | {name} | {j['frames']} | " + " | ".join(cells) + f" | {j['fps']:.1f} |")
if len(seeds) > 1:
    print(f"\nSeeds {', '.join(seeds)}: hands mean (mm) / frames with a hand over 100 mm, elbows mean (mm), seeds that pass every bar\n")
    print("| set | scenario | " + " | ".join(f"seed {s}" for s in seeds) + " | pass |")
    print("|---|---|" + "---|" * len(seeds) + "---:|")
    total = 0
    for arg in reports:
        set_name, name = arg.split(":", 1)
        runs = [load(s, name) for s in seeds]
        cells = [f"{r['errors']['hands']['mean_mm']:.1f} / {100 * r['errors']['hands']['share_over_100mm']:.1f} %, {r['errors']['elbows']['mean_mm']:.1f}" for r in runs]
        n = sum(passes(r) for r in runs)
        total += n
        print(f"| {tag(set_name)} | {name} | " + " | ".join(cells) + f" | {n} of {len(runs)} |")
    print(f"\nAll: {total} of {len(reports) * len(seeds)} runs pass.")
PY
