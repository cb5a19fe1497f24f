#!/usr/bin/env python3
"""./sandbox progress and ./sandbox watch on a submission folder (scripts/student_loop.py):
progress tells passed, failing and not started labs apart; watch re-checks when a student
file is saved (seen within a second of the save), and when the lab passes names the next one
and checks it.

    check_student_loop.py --root REPO --build BUILD
"""
import argparse
import os
import queue
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

LINE_TIMEOUT_S = 120   # a lab's public check, on a loaded machine
SEEN_WITHIN_S = 1.0    # the "reacts to a saved file within a second"


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def loop_command(a, *args):
    return [sys.executable, os.path.join(a.root, "scripts", "student_loop.py"), "--root", a.root, "--build", a.build,
            *args]


def make_submission(a, folder):
    """Every lab's solution, lab 01 with a typical mistake, lab 03 still the starter."""
    made = subprocess.run([sys.executable, os.path.join(a.root, "tests", "grading", "mistakes.py"),
                           "01_diffuse/no_falloff", folder], capture_output=True, text=True)
    if made.returncode != 0:
        fail(f"mistakes.py: {made.stderr}")
    shutil.copy(os.path.join(a.root, "shaders", "03_ambient", "ambient.glsl"),
                os.path.join(folder, "shaders", "03_ambient", "ambient.glsl"))


def check_progress(a, folder):
    done = subprocess.run(loop_command(a, "progress", "--submission", folder), capture_output=True, text=True,
                          timeout=LINE_TIMEOUT_S * 10)
    rows = {line.split()[0]: line for line in done.stdout.splitlines() if re.match(r"\d\d_", line)}
    if done.returncode != 0 or len(rows) < 3:
        fail(f"progress exited {done.returncode}:\n{done.stdout}{done.stderr}")
    expect = {"01_diffuse": "failing", "02_specular": "passed", "03_ambient": "not started"}
    for lab, state in expect.items():
        if state not in rows.get(lab, ""):
            fail(f"progress: {lab} should be '{state}':\n{done.stdout}")
    points = re.search(r"(\d+)/(\d+)", rows["01_diffuse"])
    if not points or int(points.group(1)) >= int(points.group(2)):
        fail(f"progress: the failing lab 01 should show fewer points than its maximum: {rows['01_diffuse']}")
    if "FalloffInverseSquare" not in rows["01_diffuse"]:
        fail(f"progress: lab 01's row should name its first failing check: {rows['01_diffuse']}")
    print("progress: passed, failing (with the failing check) and not started")


def check_watch(a, folder):
    watcher = subprocess.Popen(loop_command(a, "watch", "1", "--submission", folder), stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, start_new_session=True)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(l.rstrip("\n")) for l in watcher.stdout], daemon=True).start()
    said = []

    def wait_for(pattern):
        deadline = time.time() + LINE_TIMEOUT_S
        while time.time() < deadline:
            try:
                line = lines.get(timeout=1)
            except queue.Empty:
                if watcher.poll() is not None:
                    break
                continue
            said.append(line)
            match = re.search(pattern, line)
            if match:
                return match
        fail(f"watch never said /{pattern}/; it said:\n" + "\n".join(said))

    try:
        first = wait_for(r"^01_diffuse: (\d+)/(\d+)")
        if first.group(1) == first.group(2):
            fail("watch: the mistaken lab 01 should not pass")
        time.sleep(0.5)  # a save later than the first look
        shutil.copy(os.path.join(a.root, "shaders", "solutions", "01_diffuse", "diffuse.glsl"),
                    os.path.join(folder, "shaders", "01_diffuse", "diffuse.glsl"))
        seen = wait_for(r"^saved \(([\d.]+) s ago\)")
        if float(seen.group(1)) > SEEN_WITHIN_S:
            fail(f"watch saw the save {seen.group(1)} s after it (at most {SEEN_WITHIN_S} s)")
        passed = wait_for(r"^01_diffuse: (\d+)/(\d+)$")
        if passed.group(1) != passed.group(2):
            fail(f"watch: lab 01 with the solution should pass: {passed.group(0)}")
        wait_for(r"^01_diffuse passes\. Next: 02_specular")
        wait_for(r"^02_specular: \d+/\d+")
        wait_for(r"^02_specular passes\. Next: 03_ambient")
        third = wait_for(r"^03_ambient: (\d+)/(\d+)")
        if third.group(1) == third.group(2):
            fail("watch: lab 03's starter should not pass")
    finally:
        os.killpg(watcher.pid, 9)
        watcher.wait()
    print(f"watch: saw the save {seen.group(1)} s after it, re-checked, moved on to 02 and 03")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--root", required=True)
    parser.add_argument("--build", required=True)
    a = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="sandbox-loop-") as scratch:
        folder = os.path.join(scratch, "submission")
        make_submission(a, folder)
        check_progress(a, folder)
        check_watch(a, folder)


if __name__ == "__main__":
    main()
