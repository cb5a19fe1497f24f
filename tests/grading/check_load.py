#!/usr/bin/python3
"""A grade never depends on the machine's load or on another grader (ctest grading.loaded).

While CPU hogs (two per core) keep the machine busy, two graders grade the reference solutions
of every lab at once: one under the containment chosen here, one under dropped-user in a mount
namespace of its own with a /run of its own (as a chroot or a container that shares the
machine's processes but not its /run: its leases in /run/sandbox-grading cannot see the
other's). Both must give full marks: no test lost to a busy machine (a wall-clock time-out is
run again alone), and neither grader's clean-up kills the other's student code (jail users
are unique on the machine). Root only (dropped-user, a mount namespace); else skipped (77).
    check_load.py --grader build/bin/grader
"""
import argparse
import json
import multiprocessing
import os
import shutil
import subprocess
import sys
import tempfile
import time

SKIPPED = 77
HOGS_PER_CORE = 2
HANG_SECONDS = 1500  # a hang of a grader, not a speed limit
HOG_SECONDS = 900  # a hog ends by itself, should this script be killed


def hog():
    end = time.monotonic() + HOG_SECONDS
    while time.monotonic() < end:
        pass


def full_marks(name, out):
    """Failures of the grading in `out`, as lines."""
    try:
        with open(os.path.join(out, "results.json"), encoding="utf-8") as f:
            results = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        return [f"{name}: no results.json: {e}"]
    lost = [f"{name}: {t['name']} {t['score']:g}/{t['max_score']:g}: {t['output'][:300]}"
            for t in results["tests"] if t["score"] < t["max_score"]]
    if not results["tests"]:
        lost.append(f"{name}: no test graded")
    return lost


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--grader", required=True)
    args = parser.parse_args()
    if os.geteuid() != 0 or not shutil.which("unshare"):
        print("check_load: skipped: needs root and unshare (util-linux)", file=sys.stderr)
        return SKIPPED
    work = tempfile.mkdtemp(prefix="sandbox-load-")
    hogs = [multiprocessing.Process(target=hog, daemon=True) for _ in range(HOGS_PER_CORE * os.cpu_count())]
    for h in hogs:
        h.start()
    try:
        here, apart = os.path.join(work, "here"), os.path.join(work, "apart")
        # The second grader's /run is a tmpfs of its own mount namespace.
        second = ["unshare", "--mount", "--propagation", "private", "sh", "-c",
                  'mount -t tmpfs tmpfs /run && exec "$0" "$@"', args.grader, "--solution", "--out", apart]
        started = time.monotonic()
        graders = [subprocess.Popen([args.grader, "--solution", "--out", here], stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, text=True, errors="replace"),
                   subprocess.Popen(second, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                    errors="replace", env=dict(os.environ, SANDBOX_CONTAINMENT="dropped-user"))]
        outputs = [g.communicate(timeout=HANG_SECONDS)[0] for g in graders]
        seconds = time.monotonic() - started
    finally:
        for h in hogs:
            h.terminate()
    failures = []
    for name, grader, output, out in zip(("the grader", "the grader beside it (dropped-user, its own /run)"),
                                         graders, outputs, (here, apart)):
        if grader.returncode != 0:
            failures.append(f"{name} exited {grader.returncode}: {output[-2000:]}")
        failures += full_marks(name, out)
    shutil.rmtree(work, ignore_errors=True)
    for f in failures:
        print("FAIL", f)
    print(f"two graders beside {len(hogs)} CPU hogs on {os.cpu_count()} cores, {seconds:.0f} s: "
          + (f"{len(failures)} failed" if failures else "full marks in both"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
