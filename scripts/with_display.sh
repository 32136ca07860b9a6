#!/usr/bin/env bash
# Runs a command with an X display: the current one if it answers, else a private Xvfb.
# Used by CTest for tests that open a (hidden) GLFW window.
if [[ -n "${DISPLAY:-}" ]] && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
