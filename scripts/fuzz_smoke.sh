#!/usr/bin/env bash
# The short fuzzing run of the test suite (CTest FuzzSmoke.*): builds the libFuzzer targets with
# clang-14 + ASan/UBSan in build-fuzz/ (scripts/fuzz.sh) and runs each parser's target for
# SECONDS; any crash, hang (> 10 s per input), leak or allocation over 256 MB fails the test.
# Usage: scripts/fuzz_smoke.sh TARGET [SECONDS=20]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="$1"
seconds="${2:-20}"
# -seed fixes libFuzzer's own randomness so a failure reproduces from the same corpus.
MMMSIM_JOBS="${MMMSIM_JOBS:-2}" "$here/scripts/fuzz.sh" "$target" "$seconds" -seed=1 2>&1 | tail -n 12
