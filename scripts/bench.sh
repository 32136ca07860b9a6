#!/usr/bin/env bash
# Builds and runs every benchmark in bench/ (Google Benchmark) on one core; results go to
# out/bench/<name>.json and a console copy to out/bench/<name>.txt. Not part of the test run.
# Usage: scripts/bench.sh [name-filter]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" "$here/build" Release
mkdir -p "$here/out/bench"
for exe in "$here"/build/bench/bench_*; do
  [[ -x "$exe" ]] || continue
  name="$(basename "$exe")"
  [[ -n "${1:-}" && "$name" != *"$1"* ]] && continue
  echo "== $name"
  taskset -c 0 "$exe" --benchmark_out="$here/out/bench/$name.json" --benchmark_out_format=json \
    | tee "$here/out/bench/$name.txt"
done
# f2 through Python (mmmsim.f2 on 10⁵ frames) against bench_f2 in the same run.
if [[ -z "${1:-}" || "python_f2" == *"$1"* ]]; then
  echo "== python_f2"
  PYTHONPATH="$here/build/python" taskset -c 0 /usr/bin/python3 "$here/python/bench/bench_f2.py" "$here/build/bench/bench_f2" \
    | tee "$here/out/bench/python_f2.txt"
fi
