#!/usr/bin/env python3
"""The student's loop in the terminal: where every lab stands, and a watch that re-checks.

    student_loop.py --root REPO --build BUILD progress [--submission DIR]
    student_loop.py --root REPO --build BUILD watch [LAB] [--submission DIR]

progress: every graded lab in lecture order with its public check: passed, failing (points,
the first failing check) or not started (the student files are still the starters).
watch: runs the public check of a lab (LAB, or the first one not passing), then again each
time one of its student files is saved, with a short result; when the lab passes it names the
next one and watches that. --submission watches a folder that mirrors the repository instead
of the working tree (the grader's --submission). Debian's python3 only; polls the files'
modification times (no inotify needed), POLL_S apart.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from safe_text import terminal_text  # noqa: E402  (a check's messages hold the submission's text)

POLL_S = 0.2             # a save is seen within this, plus the check's own time
SETTLE_S = 0.1           # an editor's save can be several writes: wait for the last
CHECK_TIMEOUT_S = 600    # a whole lab's public check; the grader limits each test itself
STARTERS = "starters.sha256"  # a handout's starter files (scripts/handout.py)
MESSAGE_WIDTH = 100


def lab_folders(root):
    return sorted(d for d in os.listdir(os.path.join(root, "labs")) if d[:2].isdigit() and d[2:3] == "_")


def student_files(root):
    """{lab number: [root-relative student files]}: from the solutions, or a handout's lists."""
    files = {}
    def add(path):
        lab = int(path.split("/")[1].split("_", 1)[0])
        files.setdefault(lab, []).append(path)
    for top in ("shaders", "labs"):
        solutions = os.path.join(root, top, "solutions")
        listing = os.path.join(root, top, "student-files.txt")
        if os.path.isdir(solutions):
            for folder, _, names in os.walk(solutions):
                for n in names:
                    add(f"{top}/" + os.path.relpath(os.path.join(folder, n), solutions).replace(os.sep, "/"))
        elif os.path.isfile(listing):
            with open(listing, encoding="utf-8") as f:
                for line in f:
                    if line.strip():
                        add(f"{top}/{line.strip()}")
    return {lab: sorted(paths) for lab, paths in files.items()}


def starter_digests(root, paths):
    """sha256 of each starter: a handout's list, else the repository's committed version."""
    listing = os.path.join(root, STARTERS)
    if os.path.isfile(listing):
        with open(listing, encoding="utf-8") as f:
            pairs = [line.split(None, 1) for line in f if line.strip()]
        return {name.strip(): digest for digest, name in pairs if name.strip() in paths}
    digests = {}
    for path in paths:
        try:
            shown = subprocess.run(["git", "-C", root, "show", f"HEAD:{path}"], capture_output=True, check=False)
        except OSError:  # no git: no starter known, so the lab counts as started
            return digests
        if shown.returncode == 0:
            digests[path] = hashlib.sha256(shown.stdout).hexdigest()
    return digests


def digest(path):
    try:
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    except OSError:
        return None


class Checker:
    def __init__(self, root, build, submission):
        self.root, self.build, self.submission = root, build, submission
        self.folders = {int(d[:2]): d for d in lab_folders(root)}
        self.files = student_files(root)
        self.labs = sorted(lab for lab in self.files if lab in self.folders)

    def where(self, path):
        return os.path.join(self.submission or self.root, path)

    def shown(self, path):
        return self.where(path) if self.submission else path

    def check(self, lab):
        """(points, max, first failing test and its message's first line) of lab's public check."""
        out = os.path.join(self.root, "out", "check", self.folders[lab])
        command = [os.path.join(self.build, "bin", "grader"), "--lab", str(lab), "--public", "--brief", "--out", out]
        if self.submission:
            command += ["--submission", self.submission]
        done = subprocess.run(command, capture_output=True, text=True, timeout=CHECK_TIMEOUT_S, check=False)
        try:
            with open(os.path.join(out, "results.json"), encoding="utf-8") as f:
                results = json.load(f)
        except (OSError, ValueError):
            sys.exit(f"sandbox: the check of lab {lab} wrote no results (grader exit {done.returncode}):\n"
                     f"{done.stderr.strip()}")
        failing = next((t for t in results["tests"] if t["status"] != "passed"), None)
        first = None
        if failing:
            line = next((l for l in failing["output"].splitlines() if l.strip()), "")
            first = (failing["name"].split(": ", 1)[-1], line[:MESSAGE_WIDTH])
        return results["score"], results["max_score"], first

    def started(self, lab):
        starters = starter_digests(self.root, self.files[lab])
        return any(digest(self.where(p)) != starters.get(p) for p in self.files[lab])

    def stamps(self, lab):
        stamps = []
        for p in self.files[lab]:
            try:
                s = os.stat(self.where(p))
                stamps.append((s.st_mtime_ns, s.st_size))
            except OSError:
                stamps.append(None)
        return stamps


def describe(score, maximum, first):
    text = f"{score}/{maximum}"
    if first:
        text += f"  first failing: {first[0]}: {first[1]}"
    return terminal_text(text)


def progress(checker):
    rows = []
    for lab in checker.labs:
        name = checker.folders[lab]
        if not checker.started(lab):
            rows.append((name, "not started", "", f"edit {', '.join(checker.shown(p) for p in checker.files[lab])}"))
            continue
        score, maximum, first = checker.check(lab)
        state = "passed" if first is None else "failing"
        rows.append((name, state, f"{score}/{maximum}", f"{first[0]}: {first[1]}" if first else ""))
    width = max(len(r[0]) for r in rows)
    print(f"{'lab':<{width}}  {'check':<11}  {'points':>7}  next step")
    for name, state, points, note in rows:
        print(f"{name:<{width}}  {state:<11}  {points:>7}  {terminal_text(note)}")
    passed = sum(1 for r in rows if r[1] == "passed")
    print(f"\n{passed} of {len(rows)} labs pass their checks (./sandbox watch re-checks as you save)")


def watch(checker, first_lab):
    labs = checker.labs
    if first_lab is None:
        print("sandbox watch: finding the first lab whose check does not pass ...", flush=True)
        first_lab = next((lab for lab in labs if checker.check(lab)[2] is not None), None)
        if first_lab is None:
            print("every lab passes its checks")
            return 0
    lab = first_lab
    while True:
        name = checker.folders[lab]
        print(f"\nwatching {name}: edit {', '.join(checker.shown(p) for p in checker.files[lab])} (Ctrl-C stops)",
              flush=True)
        seen = checker.stamps(lab)
        while True:
            score, maximum, first = checker.check(lab)
            print(f"{name}: {describe(score, maximum, first)}", flush=True)
            if first is None:
                break
            while True:
                time.sleep(POLL_S)
                now = checker.stamps(lab)
                if now != seen:
                    time.sleep(SETTLE_S)
                    seen = checker.stamps(lab)
                    newest = max(s[0] for s in seen if s) / 1e9
                    print(f"saved ({time.time() - newest:.2f} s ago): checking {name} ...", flush=True)
                    break
        later = [l for l in labs if l > lab]
        if not later:
            print(f"{name} passes. Every lab passes its checks.", flush=True)
            return 0
        lab = later[0]
        print(f"{name} passes. Next: {checker.folders[lab]} (labs/{checker.folders[lab]}/README.md)", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", required=True)
    parser.add_argument("--build", required=True)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("progress")
    p.add_argument("--submission")
    w = sub.add_parser("watch")
    w.add_argument("lab", nargs="?", help="a lab number or folder name (default: the first not passing)")
    w.add_argument("--submission")
    a = parser.parse_args()
    if a.submission and not os.path.isdir(a.submission):
        parser.error(f"--submission {a.submission}: no such folder")
    checker = Checker(os.path.abspath(a.root), os.path.abspath(a.build),
                      os.path.abspath(a.submission) if a.submission else None)
    if a.command == "progress":
        progress(checker)
        return 0
    lab = None
    if a.lab is not None:
        wanted = a.lab.split("_", 1)[0]
        if not wanted.isdigit() or int(wanted) not in checker.labs:
            parser.error(f"watch {a.lab}: no lab with checks of that name "
                         f"(labs: {', '.join(checker.folders[l] for l in checker.labs)})")
        lab = int(wanted)
    try:
        return watch(checker, lab)
    except KeyboardInterrupt:
        print()
        return 0


if __name__ == "__main__":
    sys.exit(main())
