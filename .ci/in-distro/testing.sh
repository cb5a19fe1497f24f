#!/usr/bin/env bash
# Inside a minimal Debian testing (.ci/distro forky): the newest toolchain the project meets
# (GCC 16, CMake 4, GLFW 3.5, ImGui 1.92, Mesa 26 without OSMesa). The packages it has, every
# lab built and run headless through EGL, the unit and GL tests, and the window's panel (ImGui
# 1.92's API) under Xvfb. Testing moves under us: CI reports a failure here and goes on.
set -euo pipefail
. .ci/in-distro/common.sh
use_ccache
./scripts/install-deps
./sandbox run 00_hello --headless
for lab in $(cd labs && ls -d [0-9][0-9]_*); do
  SANDBOX_GL=egl ./sandbox run "$lab" --headless --solution >/tmp/run.log 2>&1 || { cat /tmp/run.log; exit 1; }
  echo "testing: $lab ran headless ($(ls "out/$lab" | wc -l) pictures)"
done
./sandbox test -R '^(unit|gl\.egl|cli\.window_panel)$'
