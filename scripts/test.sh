#!/usr/bin/env bash
# Set-up (Debian packages when root), build, then the whole test suite with CTest.
# MMMSIM_SANITIZE=1 scripts/test.sh builds a Debug + ASan/UBSan tree instead (build-asan/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ "${MMMSIM_SANITIZE:-0}" == 1 ]]; then
  build="$here/build-asan"
  "$here/scripts/setup.sh" "$build" Debug -DMMMSIM_SANITIZE=ON
else
  build="$here/build"
  "$here/scripts/setup.sh" "$build" Release
fi
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
