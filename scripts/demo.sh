#!/usr/bin/env bash
# The main job on a bundled default: set-up (Debian packages when root), build, then the
# pre-flight check of the bundled "wave" scenario (MMM keyframes → f2 → ARMAR-III) in MuJoCo.
# Writes out/demo/report.json and out/demo/report.html and prints the summary.
# Usage: scripts/demo.sh [SCENARIO_OR_MOTION] (default scenarios/data/wave.json)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" "$here/build" Release
motion="${1:-$here/scenarios/data/wave.json}"
mkdir -p "$here/out/demo"
set +e
"$here/build/cli/mmmsim" check --robot armar3 "$motion" \
  --report "$here/out/demo/report.json" --html "$here/out/demo/report.html"
rc=$?
set -e
echo "reports: $here/out/demo/report.json, $here/out/demo/report.html (exit code $rc: 0 pass, 1 fail, 2 input error)"
exit $rc
