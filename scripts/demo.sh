#!/usr/bin/env bash
# The main job, end to end: set-up (Debian packages when root) and build of the CLI only,
# then a bundled scenario's MMM motion (minimum-jerk keyframes) is written as an MMM file,
# converted on the fly to ARMAR-III with f2 and pre-flight checked in MuJoCo; then `mmmsim adapt`
# makes a trajectory of it that ARMAR-III can run, and that trajectory is checked again.
# Writes out/demo/motion_mmm.txt, report.{json,html} (the check), armar3.txt and
# adapt.{json,html} (adapt), armar3_check.json (the check of adapt's output); prints the summaries.
#
# Usage: scripts/demo.sh [SCENARIO.json]   (default: scenarios/data/touch_head.json, which must
#        fail: the right hand runs into the head; try scenarios/data/wave.json for a pass)
# Exit: 0 when the check ran and gave the scenario's expected verdict, 1 when the verdict was
#       not the expected one, 2 on a usage/input error (then no report is written).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Only the CLI: a fresh clone's first demo need not build the test suite and the benchmarks.
MMMSIM_BUILD_TARGETS=mmmsim "$here/scripts/setup.sh" "$here/build" Release

scenario="${1:-$here/scenarios/data/touch_head.json}"
out="$here/out/demo"
mmmsim="$here/build/cli/mmmsim"
mkdir -p "$out"
rm -f "$out/report.json" "$out/report.html" "$out/armar3.txt" "$out/adapt.json" "$out/adapt.html" "$out/armar3_check.json"

echo "== 1. the scenario's MMM motion: $scenario -> $out/motion_mmm.txt"
"$mmmsim" scenario motion "$scenario" --out "$out/motion_mmm.txt"
"$mmmsim" info "$out/motion_mmm.txt" --layout mmm | head -1

echo "== 2. pre-flight check on ARMAR-III (MMM -> ARMAR-III with f2, then MuJoCo)"
set +e
"$mmmsim" check --robot armar3 --from mmm "$out/motion_mmm.txt" \
  --report "$out/report.json" --html "$out/report.html"
rc=$?
set -e
if [[ $rc -eq 2 ]]; then
  echo "demo: the check could not run (input error); nothing written" >&2
  exit 2
fi

expected="$(grep -o '"verdict": *"[a-z]*"' "$scenario" | head -1 | sed 's/.*"\([a-z]*\)"$/\1/')"
expected="${expected:-?}"
verdict=$([[ $rc -eq 0 ]] && echo pass || echo fail)
echo "== verdict: $verdict (scenario expects: $expected)"
echo "   JSON report: $out/report.json"
echo "   HTML report: $out/report.html"
[[ "$expected" == "?" || "$expected" == "$verdict" ]] || exit 1

echo "== 3. adapt: filter, constrained retargeting, timing, re-check -> $out/armar3.txt"
set +e
"$mmmsim" adapt --robot armar3 "$out/motion_mmm.txt" --out "$out/armar3.txt" --report "$out/adapt.json" --html "$out/adapt.html"
rc=$?
set -e
[[ $rc -eq 0 ]] || { echo "demo: adapt found no trajectory the robot can run (see $out/adapt.html)" >&2; exit 1; }
echo "== 4. the adapted trajectory, checked on its own"
"$mmmsim" check --robot armar3 "$out/armar3.txt" --report "$out/armar3_check.json" | head -1
echo "   adapt report: $out/adapt.json, $out/adapt.html"
exit 0
