#!/usr/bin/env bash
# Set-up (Debian packages when root), build, then the whole test suite with CTest.
# MMMSIM_SANITIZE=1 scripts/test.sh builds a Debug + ASan/UBSan tree instead (build-asan/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ "${MMMSIM_SANITIZE:-0}" == 1 ]]; then
  build="$here/build-asan"
  "$here/scripts/setup.sh" "$build" Debug -DMMMSIM_SANITIZE=ON -DMMMSIM_BENCH=OFF
else
  build="$here/build"
  "$here/scripts/setup.sh" "$build" Release
fi

# One Xvfb for every test that opens a (hidden) window, unless a display is already there.
if ! { [[ -n "${DISPLAY:-}" ]] && xdpyinfo >/dev/null 2>&1; }; then
  for n in $(seq 90 99); do
    [[ -e /tmp/.X$n-lock ]] && continue
    Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
    xvfb_pid=$!
    trap 'kill $xvfb_pid 2>/dev/null || true' EXIT
    export DISPLAY=":$n"
    for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done
    break
  done
fi

cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 900
