#!/usr/bin/python3
"""Writes the repository a student gets: ./sandbox handout DIR.

    handout.py --root ROOT --build BUILD DIR

Copies the files git tracks (every file, when ROOT is not a git checkout) except what would
give answers away or is the instructor's alone (EXCLUDED, each with its reason); puts the
student's README in place of the instructor's; lists the student files (the handout has no
shaders/solutions/ to list them from); and renders, with the instructor's build and the
reference solutions, every reference image the public checks compare with, recording the
renderer (Mesa's version) that made them. Exit 2 on bad usage, 1 when a step fails.
"""
import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile

# (pattern of root-relative paths, why it stays out of the handout)
EXCLUDED = [
    (r"shaders/solutions/", "the reference solutions"),
    (r"labs/solutions/", "the reference solutions (C++)"),
    (r"tests/graded/[^/]+\.cpp$", "hidden graded tests (public ones are in tests/graded/public/)"),
    (r"tests/graded/[^/]*oracle[^/]*\.h$", "C++ oracles: the student's formulas in another language"),
    (r"tests/mistakes/", "typical mistakes: patches against the reference solutions"),
    (r"tests/tamper/", "attacks on the grader, which name the solutions' paths"),
    (r"tests/(unit|gl|cli|data|support|handout|class|resetup|window|student|platforms)/", "the framework's own tests"),
    (r"tests/grading/(check_grader|check_mistakes|check_submission_files|check_load|mistakes)\.py$", "the instructor's checks of the grader"),
    (r"tests/grading/[^/]+\.schema\.json$", "the instructor's checks of the grader"),
    (r"bench/", "the framework's benchmark"),
    (r"scripts/(grade_class|class_roster|class_report|submission_files)\.py$", "grading a whole class: the instructor's"),
    (r"\.ci/", "the project's CI"),
    (r"scripts/handout", "this script and the handout's README (which is put in place)"),
    (r"scripts/(autograder\.py|platforms/)", "the instructor's packages for course platforms"),
    (r"README\.md$", "the instructor's README (the student's replaces it)"),
]
STUDENT_README = "scripts/handout-README.md"
STUDENT_FILE_LIST = "shaders/student-files.txt"
CPP_FILE_LIST = "labs/student-files.txt"     # the student's C++ files, for ./sandbox watch
STARTERS = "starters.sha256"                  # the starters as handed out: ./sandbox progress
REFERENCE_IMAGES = "tests/graded/reference-images"
RENDERER_FILE = REFERENCE_IMAGES + "/RENDERER.txt"
GRADER_TIMEOUT_S = 1800


class Failed(Exception):
    pass


def excluded(path):
    for pattern, _ in EXCLUDED:
        if re.match(pattern, path):
            return True
    return False


def tracked_files(root):
    # .git is a folder in a clone, a file in a worktree (git worktree add).
    if os.path.exists(os.path.join(root, ".git")) and shutil.which("git"):
        done = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, check=False)
        if done.returncode == 0:
            return [f for f in done.stdout.decode().split("\0") if f]
    files = []
    for folder, dirs, names in os.walk(root):
        rel = os.path.relpath(folder, root)
        dirs[:] = [d for d in dirs if not (rel == "." and (d in (".git", "out") or d.startswith("build")))]
        files += [os.path.normpath(os.path.join(rel, n)) for n in names if n != ".git"]
    return files


def student_files(root, top="shaders"):
    solutions = os.path.join(root, top, "solutions")
    found = []
    for folder, _, names in os.walk(solutions):
        found += [os.path.relpath(os.path.join(folder, n), solutions) for n in names]
    return sorted(found)


def run(command, what):
    done = subprocess.run(command, capture_output=True, text=True, timeout=GRADER_TIMEOUT_S, check=False)
    if done.returncode != 0:
        raise Failed(f"{what} failed ({' '.join(command)} exited {done.returncode}):\n{done.stderr.strip()}")
    return done.stdout


def write_handout(root, build, out):
    kept = 0
    for rel in tracked_files(root):
        if excluded(rel) or not os.path.isfile(os.path.join(root, rel)):
            continue
        target = os.path.join(out, rel)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(os.path.join(root, rel), target)
        kept += 1
    shutil.copy2(os.path.join(root, STUDENT_README), os.path.join(out, "README.md"))
    with open(os.path.join(out, STUDENT_FILE_LIST), "w", encoding="utf-8") as f:
        f.write("".join(name + "\n" for name in student_files(root)))
    with open(os.path.join(out, CPP_FILE_LIST), "w", encoding="utf-8") as f:
        f.write("".join(name + "\n" for name in student_files(root, "labs")))
    with open(os.path.join(out, STARTERS), "w", encoding="utf-8") as f:
        for top in ("shaders", "labs"):
            for name in student_files(root, top):
                with open(os.path.join(out, top, name), "rb") as starter:
                    f.write(f"{hashlib.sha256(starter.read()).hexdigest()}  {top}/{name}\n")

    images = os.path.join(out, REFERENCE_IMAGES)
    os.makedirs(images, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="sandbox-handout-") as scratch:
        run([os.path.join(build, "bin", "grader"), "--solution", "--public", "--record-references", images,
             "--out", scratch], "rendering the reference images")
    info = run([os.path.join(build, "bin", "00_hello"), "--headless", "--info", "--out",
                os.path.join(tempfile.gettempdir(), "sandbox-handout-info.png")], "asking the renderer")
    with open(os.path.join(out, RENDERER_FILE), "w", encoding="utf-8") as f:
        f.write("The reference images here were rendered with the reference solutions by:\n" + info +
                "A student's renderer may differ in the last bits; the checks tolerate that.\n")
    count = sum(len(names) for _, _, names in os.walk(images)) - 1
    return kept, count


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", required=True, help="the instructor's repository")
    parser.add_argument("--build", required=True, help="its build folder (with bin/grader)")
    parser.add_argument("out", help="the folder to write (must not exist, or be empty)")
    args = parser.parse_args()
    root, out = os.path.abspath(args.root), os.path.abspath(args.out)
    if not os.path.isdir(os.path.join(root, "shaders", "solutions")):
        print(f"handout: {root} has no shaders/solutions/: a handout is made from the instructor's "
              "repository, not from a handout", file=sys.stderr)
        return 2
    if os.path.exists(out) and (not os.path.isdir(out) or os.listdir(out)):
        print(f"handout: {out} exists and is not an empty folder", file=sys.stderr)
        return 2
    if out == root or out.startswith(root + os.sep) and not out.startswith(os.path.join(root, "out") + os.sep):
        print(f"handout: {out} is inside the repository; write it elsewhere (or under out/)", file=sys.stderr)
        return 2
    os.makedirs(out, exist_ok=True)
    try:
        kept, images = write_handout(root, os.path.abspath(args.build), out)
    except (Failed, OSError, subprocess.TimeoutExpired) as error:
        print(f"handout: {error}", file=sys.stderr)
        return 1
    print(f"handout: wrote {out}: {kept} files, {images} reference images "
          f"(left out: {'; '.join(sorted({why for _, why in EXCLUDED}))})")
    print(f"handout: a student runs  cd {out} && ./sandbox run 01_diffuse && ./sandbox check 1")
    return 0


if __name__ == "__main__":
    sys.exit(main())
