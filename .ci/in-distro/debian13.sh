#!/usr/bin/env bash
# Inside a minimal Debian 13 (.ci/distro trixie): the README's first command installs the
# packages and builds everything with Debian 13's toolchain (GCC 14, Mesa 25, ImGui 1.90),
# then a representative part of the suite: the unit, GL and whole-program tests under both
# headless back-ends (the window's panel under Xvfb among them), lab 01's graded tests with
# the reference, and the check of lab 01 in a handout.
set -euo pipefail
. .ci/in-distro/common.sh
use_ccache
./sandbox run 01_diffuse --headless
./sandbox test -R '^(unit|gl\..*|cli\..*)$'
# The whole build (the test command's) is -Wall -Wextra clean with GCC 14 too.
! grep -n "warning:" build/build.log || { echo "debian13: the build has warnings (above)"; exit 1; }
./sandbox grade --lab 1 --solution --out /tmp/grade
full_marks /tmp/grade/results.json "lab 01's reference, graded"
./sandbox handout /tmp/handout
cp shaders/solutions/01_diffuse/diffuse.glsl /tmp/handout/shaders/01_diffuse/diffuse.glsl
(cd /tmp/handout && ./sandbox check 1)
full_marks /tmp/handout/out/check/01_diffuse/results.json "lab 01's correct file, checked in a handout"
