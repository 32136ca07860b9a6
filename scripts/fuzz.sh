#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan/UBSan) in build-fuzz/ and runs one of them.
# Usage: scripts/fuzz.sh [TARGET=fuzz_c3d] [SECONDS=60] [extra libFuzzer flags...]
# Seeds: every file of shared/data/external/<kind>/ (kind from the target name; kitxml -> mmm),
# plus the output of TARGET_seeds when fuzz/CMakeLists.txt builds one. Inputs are capped at
# MMMSIM_FUZZ_MAX_LEN bytes (default 32768: big seeds keep their header and parameter section).
# The growing corpus is kept in build-fuzz/corpus/TARGET, crashes go to build-fuzz/artifacts/TARGET/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="${1:-fuzz_c3d}"
seconds="${2:-60}"
shift $(( $# < 2 ? $# : 2 ))
build="$here/build-fuzz"
shared="$(cd "$here/../shared" && pwd)"

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DMMMSIM_FUZZ=ON -DMMMSIM_BENCH=OFF >/dev/null
cmake --build "$build" --target "$target" -j"${MMMSIM_JOBS:-1}"

kind="${target#fuzz_}"
case "$kind" in kitxml) kind=mmm ;; esac
seeds="$build/seeds/$target"
corpus="$build/corpus/$target"
artifacts="$build/artifacts/$target"
mkdir -p "$seeds" "$corpus" "$artifacts"
if [[ -d "$shared/data/external/$kind" ]]; then
  find "$shared/data/external/$kind" -maxdepth 1 -type f -exec cp -f {} "$seeds/" \;
fi
if cmake --build "$build" --target "${target}_seeds" -j"${MMMSIM_JOBS:-1}" >/dev/null 2>&1; then
  "$build/fuzz/${target}_seeds" "$shared/data" "$seeds"
fi

echo "fuzz.sh: running $target for ${seconds}s (corpus $corpus, seeds $seeds)"
"$build/fuzz/$target" "$corpus" "$seeds" -max_total_time="$seconds" -timeout=10 -malloc_limit_mb=256 \
  -max_len="${MMMSIM_FUZZ_MAX_LEN:-32768}" \
  -rss_limit_mb=2048 -artifact_prefix="$artifacts/" -print_final_stats=1 "$@"
