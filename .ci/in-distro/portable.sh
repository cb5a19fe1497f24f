#!/usr/bin/env bash
# Inside a minimal Debian 12 (.ci/distro bookworm): the build a machine without the
# Linux-only parts makes (macOS's Homebrew, Windows' vcpkg have no EGL, OSMesa, seccomp or
# bubblewrap), with clang, and the framework and labs with libc++ (macOS's C++ library).
#   1. every package install-deps names but libegl-dev, libosmesa6-dev, libseccomp-dev and
#      bubblewrap (Debian's GLFW needs libegl-dev: it is removed after, as macOS never has it);
#   2. as a student without root: everything built with clang++, warnings as errors
#      (scripts/build-variant clang), then a lab and check 1 in an invisible GLFW window under
#      Xvfb, the only GL there is;
#   3. the framework and labs compiled against libc++ (scripts/build-variant libc++).
set -euo pipefail
. .ci/in-distro/common.sh
use_ccache
LINUX_ONLY=(libegl-dev libosmesa6-dev libseccomp-dev bubblewrap)

wanted=$(./scripts/install-deps --list | sed -n 's/^\(required\|optional\): //p' | tr ' ' '\n' |
  grep -vxF -f <(printf '%s\n' "${LINUX_ONLY[@]}"))
apt-get install -y -qq --no-install-recommends $wanted clang libc++-dev libc++abi-dev >/dev/null
dpkg --remove --force-depends libegl-dev >/dev/null 2>&1 || true
for p in "${LINUX_ONLY[@]}"; do
  ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || { echo "portable: $p is installed"; exit 1; }
done
echo "portable: none of ${LINUX_ONLY[*]} is installed"

# The rest as a student without root, as on macOS (no bubblewrap, no root: the check's
# level is limits-only).
STUDENT_UID=64125
chown -R "$STUDENT_UID:$STUDENT_UID" /src
chmod -R a+rwX /var/cache/ccache
export CCACHE_UMASK=000 HOME=/tmp/student
mkdir -p "$HOME" && chown "$STUDENT_UID:$STUDENT_UID" "$HOME"
student() { setpriv --reuid="$STUDENT_UID" --regid="$STUDENT_UID" --clear-groups "$@"; }
under_xvfb() { student xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; }

student scripts/build-variant clang /src/build-clang
export SANDBOX_BUILD_DIR=/src/build-clang
under_xvfb ./sandbox run 01_diffuse --headless
test -s out/01_diffuse/shaded.png
under_xvfb ./sandbox check 1 | tee /tmp/check.log
grep -q "containment: limits-only" /tmp/check.log
grep -q "no syscall filter" /tmp/check.log
student scripts/build-variant libc++ /src/build-libc++
