#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image (Ubuntu 22.04, its
# default base image): it installs the Ubuntu packages the grader needs that are not there
# yet (scripts/install-deps --grader), and builds the grader (Release) from the instructor's
# tree in this zip. The zip also
# holds the generated GL loader (glad/), since Ubuntu 22.04 has no glad 2 to generate it.
# AUTOGRADER_ROOT (default /autograder) moves every path: the package's own test
# (tests/platforms/check_platforms.py) runs this in a temporary folder.
set -euo pipefail

ROOT="${AUTOGRADER_ROOT:-/autograder}"
SRC="$ROOT/source"
# What building and running the grader needs, by Ubuntu 22.04's names (install-deps knows
# them); a machine that has them all (Debian 12 with scripts/install-deps) installs nothing.
bash "$SRC/scripts/install-deps" --grader

# The zip may have lost the files' modes on the way.
chmod +x "$SRC/run_autograder" "$SRC/sandbox" "$SRC/scripts/install-deps" 2>/dev/null || true

# A compiler of the grader's sources takes up to ~500 MB: one per 600 MB of the container's
# memory (Gradescope's default, 768 MB, allows one), two at most.
memory_mb() {
  local limit
  for limit in /sys/fs/cgroup/memory.max /sys/fs/cgroup/memory/memory.limit_in_bytes; do
    if [ -r "$limit" ] && [[ "$(cat "$limit")" =~ ^[0-9]+$ ]]; then echo $(($(cat "$limit") / 1048576)); return; fi
  done
  awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo
}
jobs=$(nproc 2>/dev/null || echo 1)
[ "$jobs" -le 2 ] || jobs=2
[ "$(memory_mb)" -ge $((600 * jobs)) ] || jobs=1
log="$SRC/build/setup.log"
mkdir -p "$SRC/build"
cmake -S "$SRC" -B "$SRC/build" -DCMAKE_BUILD_TYPE=Release -DSANDBOX_GLAD_DIR="$SRC/glad" >"$log" 2>&1 ||
  { cat "$log" >&2; echo "setup.sh: configuring the grader failed (log above)" >&2; exit 1; }
cmake --build "$SRC/build" -j"$jobs" --target grader >>"$log" 2>&1 ||
  { tail -n 60 "$log" >&2; echo "setup.sh: building the grader failed (log above)" >&2; exit 1; }
echo "setup.sh: built $SRC/build/bin/grader"
