#!/usr/bin/python3
"""Packages the grader for a course platform: ./sandbox autograder PLATFORM OUT [--labs 1,2].

    autograder.py --root ROOT --build BUILD gradescope OUT.zip [--labs 1,2]
    autograder.py --root ROOT --build BUILD prairielearn DIR [--labs 1,2]
    autograder.py --root ROOT --build BUILD classroom DIR [--labs 1,2]
    autograder.py --root ROOT --check ...      only checks the arguments (exit 0 or 2)

--labs: the assignment's labs (default: every graded lab). The platform files are the
templates of scripts/platforms/<platform>/ (each says what the platform does with it):
  gradescope    OUT.zip: setup.sh and run_autograder at its root, beside the instructor's tree
                (the files git tracks, less TREE_EXCLUDED), the generated GL loader (glad/,
                from BUILD) and autograder.conf (the labs).
  prairielearn  DIR: Dockerfile, tree/ (the instructor's tree and autograder.conf, with the
                entrypoint in tree/scripts/platforms/prairielearn/), an example question
                (info.json, question.html) and README.md.
  classroom     DIR: the handout (scripts/handout.py, with BUILD) with
                .github/workflows/classroom.yml, one step per lab, and .github/CLASSROOM.md.
Exit 2 on bad usage (naming the argument), 1 when a step fails. Debian's python3 only.
"""
import argparse
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import uuid
import zipfile

sys.dont_write_bytecode = True  # no __pycache__ in the repository
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import handout  # noqa: E402  (the files git tracks)
import submission_files  # noqa: E402  (the student files of the labs)

PLATFORMS = ("gradescope", "prairielearn", "classroom")
# What the grader never reads, left out of the instructor's tree in a package (the zip stays small).
TREE_EXCLUDED = [
    (r"slides-notes/", "the lecture notes and their figures"),
    (r"bench/", "the framework's benchmark"),
]
CONFIG_FILE = "autograder.conf"
GLAD_FOLDER = "glad"
# PrairieLearn's own limit on a grading job is 600 s (externalGrading.md).
PRAIRIELEARN_MAX_TIMEOUT_S = 600
# The job's time: start-up, then each lab's grading on PrairieLearn's 0.9 of a CPU with room
# (every lab, the solutions, with a cold shader cache: ~25 s on one core here).
PRAIRIELEARN_BASE_SECONDS = 60
PRAIRIELEARN_SECONDS_PER_LAB = 30
PRAIRIELEARN_IMAGE = "DOCKERHUB_USER/gl-shading-grader"
GRADER_TIMEOUT_S = 1800


class Failed(Exception):
    pass


def graded_labs(root):
    """{lab number: folder name} of the labs with student files (their reference solutions)."""
    labs = {}
    for top in ("shaders", "labs"):
        folder = os.path.join(root, top, "solutions")
        for name in os.listdir(folder) if os.path.isdir(folder) else []:
            if re.match(r"\d\d_", name):
                labs[int(name[:2])] = name
    return dict(sorted(labs.items()))


def labs_argument(known):
    def parse(text):
        try:
            labs = sorted({int(x) for x in text.split(",") if x.strip()})
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}': expected lab numbers such as 1,2,4")
        unknown = [n for n in labs if n not in known]
        if not labs or unknown:
            raise argparse.ArgumentTypeError(
                f"'{text}': {'no graded lab ' + ', '.join(map(str, unknown)) if unknown else 'no lab'} "
                f"(graded labs: {', '.join(map(str, known))})")
        return labs
    return parse


def check_arguments(parser, root, a):
    out = os.path.abspath(a.out)
    if a.platform == "gradescope":
        if not out.endswith(".zip"):
            parser.error(f"gradescope {a.out}: the package is a .zip file (OUT.zip)")
        if os.path.isdir(out):
            parser.error(f"gradescope {a.out}: is a folder; give the .zip file to write")
        if not os.path.isdir(os.path.dirname(out)):
            parser.error(f"gradescope {a.out}: no folder {os.path.dirname(out)} to write it in")
        return
    if os.path.exists(out) and (not os.path.isdir(out) or os.listdir(out)):
        parser.error(f"{a.platform} {a.out}: exists and is not an empty folder")
    if out == root or out.startswith(root + os.sep) and not out.startswith(os.path.join(root, "out") + os.sep):
        parser.error(f"{a.platform} {a.out}: is inside the repository; write it elsewhere (or under out/)")


def tree_files(root):
    """The instructor's tree as a package holds it: root-relative paths of the tracked files."""
    files = []
    for rel in handout.tracked_files(root):
        rel = rel.replace(os.sep, "/")
        if os.path.isfile(os.path.join(root, rel)) and not any(re.match(p, rel) for p, _ in TREE_EXCLUDED):
            files.append(rel)
    return sorted(files)


def config_text(labs):
    return ("# The labs this autograder grades (./sandbox autograder --labs); "
            "scripts/platforms/grade_submission.sh reads it.\n"
            f"labs={','.join(map(str, labs))}\n")


def template(root, platform, name):
    return os.path.join(root, "scripts", "platforms", platform, name)


def fill(path, values):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    for key, value in values.items():
        text = text.replace(f"@{key}@", value)
    left = re.findall(r"@[A-Z_]+@", text)
    if left:
        raise Failed(f"{path}: no value for {', '.join(sorted(set(left)))}")
    return text


def glad_dir(build):
    """The generated GL loader of the instructor's build (cmake/Glad.cmake)."""
    configured = ""
    try:
        with open(os.path.join(build, "CMakeCache.txt"), encoding="utf-8") as f:
            for line in f:
                if line.startswith("SANDBOX_GLAD_DIR:"):
                    configured = line.split("=", 1)[1].strip()
    except OSError:
        pass
    folder = configured or os.path.join(build, "glad")
    if not os.path.isfile(os.path.join(folder, "src", "gl.c")):
        raise Failed(f"{folder}/src/gl.c: no generated GL loader; configure the build first "
                     "(./sandbox autograder gradescope does)")
    return folder


def write_gradescope(root, build, labs, out):
    glad = glad_dir(build)
    files = tree_files(root)
    partial = out + ".part"
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
        for name in ("setup.sh", "run_autograder"):
            z.write(template(root, "gradescope", name), name)
        for rel in files:
            z.write(os.path.join(root, rel), rel)
        for folder, _, names in os.walk(glad):
            for name in sorted(names):
                path = os.path.join(folder, name)
                z.write(path, GLAD_FOLDER + "/" + os.path.relpath(path, glad).replace(os.sep, "/"))
        info = zipfile.ZipInfo(CONFIG_FILE, date_time=(2020, 1, 1, 0, 0, 0))
        info.external_attr = 0o644 << 16
        z.writestr(info, config_text(labs))
    os.replace(partial, out)
    return f"{len(files)} files of the tree, the GL loader, setup.sh, run_autograder"


def copy_tree(root, dest):
    files = tree_files(root)
    for rel in files:
        target = os.path.join(dest, rel)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(os.path.join(root, rel), target)
    return len(files)


def labs_title(known, labs):
    return ", ".join(known[n] for n in labs) if len(labs) <= 2 else f"labs {', '.join(map(str, labs))}"


def write_prairielearn(root, known, labs, out):
    count = copy_tree(root, os.path.join(out, "tree"))
    with open(os.path.join(out, "tree", CONFIG_FILE), "w", encoding="utf-8") as f:
        f.write(config_text(labs))
    shutil.copy2(template(root, "prairielearn", "Dockerfile"), os.path.join(out, "Dockerfile"))
    shutil.copy2(template(root, "prairielearn", "README.md"), os.path.join(out, "README.md"))
    files = submission_files.student_files(root, set(labs))
    values = {
        "UUID": str(uuid.uuid4()),
        "TITLE": labs_title(known, labs),
        "IMAGE": PRAIRIELEARN_IMAGE,
        "TIMEOUT": str(min(PRAIRIELEARN_MAX_TIMEOUT_S, PRAIRIELEARN_BASE_SECONDS + PRAIRIELEARN_SECONDS_PER_LAB * len(labs))),
        "LABS": ",".join(map(str, labs)),
        "FILES": ", ".join(f"<code>{f}</code>" for f in files),
        "FILE_NAMES": ", ".join(f.rsplit("/", 1)[1] for f in files),
    }
    for name in ("info.json", "question.html"):
        with open(os.path.join(out, name), "w", encoding="utf-8") as f:
            f.write(fill(template(root, "prairielearn", name), values))
    with open(os.path.join(out, "info.json"), encoding="utf-8") as f:
        json.load(f)  # a template that is not JSON once filled fails here
    return f"{count} files of the tree in tree/, Dockerfile, info.json, question.html, README.md"


def public_max_scores(build, labs):
    """{lab: the points of its public tests}, from the instructor's grader (the solutions pass
    every test, so each test's max_score is there)."""
    with tempfile.TemporaryDirectory(prefix="sandbox-autograder-") as scratch:
        command = [os.path.join(build, "bin", "grader"), "--solution", "--public", "--out", scratch]
        for lab in labs:
            command += ["--lab", str(lab)]
        done = subprocess.run(command, capture_output=True, text=True, timeout=GRADER_TIMEOUT_S, check=False)
        if done.returncode != 0:
            raise Failed(f"counting the public tests' points failed ({' '.join(command)}): {done.stderr.strip()}")
        with open(os.path.join(scratch, "results.json"), encoding="utf-8") as f:
            tests = json.load(f)["tests"]
    scores = {lab: 0 for lab in labs}
    for t in tests:
        scores[int(t["number"].split(".", 1)[0])] += t["max_score"]
    return scores


# What a Classroom workflow verifies before it builds anything: every file of the handout but
# these, by its SHA-256 (a student's own reference images took the starter from 0 to 20).
# Not verified: the workflow's own folder, the student files, the notes a student may edit,
# the lecture figures the labs write.
UNVERIFIED = re.compile(r"(\.github/|slides-notes/|.*\.md$)")
# Where a file the handout did not have is refused too: a graded test or a framework source
# added there would be built into the grader.
ADDED_REFUSED_UNDER = ("tests", "common", "cmake", "scripts", "shaders", "labs")
VERIFY_STEP = """      - name: Verify the checks
        shell: python3 {0}
        run: |
          # The course's files by SHA-256, written by ./sandbox autograder classroom: the tests,
          # their reference images and the grader's sources are the course's, or nothing runs.
          import hashlib, os, sys
          EXPECTED = {
@HASHES@
          }
          STUDENT_FILES = {@STUDENT_FILES@}
          changed = []
          for path, digest in sorted(EXPECTED.items()):
              try:
                  with open(path, "rb") as f:
                      same = hashlib.sha256(f.read()).hexdigest() == digest
              except OSError:
                  same = False
              if not same:
                  changed.append(path)
          for top in (@ADDED_REFUSED_UNDER@):
              for folder, _, names in os.walk(top):
                  for name in sorted(names):
                      path = os.path.join(folder, name)
                      if path not in EXPECTED and path not in STUDENT_FILES and not path.endswith(".md"):
                          changed.append(path + " (added)")
          if changed:
              print("the checks were changed: " + ", ".join(changed))
              print("Restore them from the assignment's template: a Classroom score needs the course's checks.")
              sys.exit(1)
          print(f"the checks are the course's ({len(EXPECTED)} files)")"""


def student_files_of(handout):
    """The handout's student files (scripts/handout.py lists them), root-relative."""
    files = set()
    for top in ("shaders", "labs"):
        listing = os.path.join(handout, top, "student-files.txt")
        if os.path.isfile(listing):
            with open(listing, encoding="utf-8") as f:
                files |= {f"{top}/{line.strip()}" for line in f if line.strip()}
    return files


def verify_step(handout):
    """The workflow's first step after the checkout: the handout's files by SHA-256."""
    student = student_files_of(handout)
    hashes = []
    for folder, dirs, names in os.walk(handout):
        dirs.sort()
        for name in sorted(names):
            path = os.path.relpath(os.path.join(folder, name), handout).replace(os.sep, "/")
            if path in student or UNVERIFIED.match(path) or os.path.islink(os.path.join(folder, name)):
                continue
            with open(os.path.join(folder, name), "rb") as f:
                hashes.append(f"              {json.dumps(path)}: \"{hashlib.sha256(f.read()).hexdigest()}\",")
    return (VERIFY_STEP.replace("@HASHES@", "\n".join(hashes))
            .replace("@STUDENT_FILES@", ", ".join(json.dumps(f) for f in sorted(student)))
            .replace("@ADDED_REFUSED_UNDER@", ", ".join(json.dumps(t) for t in ADDED_REFUSED_UNDER) + ","))


def write_classroom(root, build, known, labs, out):
    done = subprocess.run([sys.executable, os.path.join(root, "scripts", "handout.py"), "--root", root,
                           "--build", build, out], capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise Failed(f"the handout failed: {done.stderr.strip()}")
    scores = public_max_scores(build, labs)
    steps, env = [], []
    for lab in labs:
        step = f"lab{lab:02d}"
        steps.append(f"      - name: {known[lab]}\n"
                     f"        id: {step}\n"
                     f"        run: ./sandbox classroom-result {lab} --max-score {scores[lab]}")
        env.append(f"          {step.upper()}_RESULTS: \"${{{{ steps.{step}.outputs.result }}}}\"")
    workflow = fill(template(root, "classroom", "classroom.yml"), {
        "VERIFY_STEP": verify_step(out),
        "LAB_STEPS": "\n".join(steps),
        "REPORTER_ENV": "\n".join(env),
        "RUNNERS": ",".join(f"lab{lab:02d}" for lab in labs),
    })
    os.makedirs(os.path.join(out, ".github", "workflows"), exist_ok=True)
    with open(os.path.join(out, ".github", "workflows", "classroom.yml"), "w", encoding="utf-8") as f:
        f.write(workflow)
    # Not .github/README.md: GitHub would show that as the repository's README.
    shutil.copy2(template(root, "classroom", "README.md"), os.path.join(out, ".github", "CLASSROOM.md"))
    points = ", ".join(f"lab {lab}: {scores[lab]}" for lab in labs)
    return f"the handout, .github/workflows/classroom.yml (public points: {points}), .github/CLASSROOM.md"


def main():
    parser = argparse.ArgumentParser(prog="./sandbox autograder", description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", required=True, help="the instructor's repository")
    parser.add_argument("--build", help="its build folder (gradescope: the GL loader; classroom: the grader)")
    parser.add_argument("--check", action="store_true", help="only check the arguments")
    parser.add_argument("platform", choices=PLATFORMS, help="the course platform")
    parser.add_argument("out", metavar="OUT", help="gradescope: OUT.zip; prairielearn, classroom: a new or empty DIR")
    root = os.path.abspath(parser.parse_known_args()[0].root)
    known = graded_labs(root)
    if not known:
        parser.error(f"--root {root}: no shaders/solutions/ or labs/solutions/: packages are made from "
                     "the instructor's repository, not from a handout")
    parser.add_argument("--labs", type=labs_argument(known), default=list(known),
                        help="the assignment's labs, e.g. 1,2 (default: every graded lab)")
    a = parser.parse_args()
    check_arguments(parser, root, a)
    if a.check:
        return 0
    if a.platform != "prairielearn" and not a.build:
        parser.error(f"{a.platform}: needs --build (the instructor's build folder)")
    out = os.path.abspath(a.out)
    try:
        if a.platform == "gradescope":
            what = write_gradescope(root, os.path.abspath(a.build), a.labs, out)
        elif a.platform == "prairielearn":
            os.makedirs(out, exist_ok=True)
            what = write_prairielearn(root, known, a.labs, out)
        else:
            what = write_classroom(root, os.path.abspath(a.build), known, a.labs, out)
    except (Failed, OSError, subprocess.TimeoutExpired, ValueError) as error:
        print(f"autograder: {error}", file=sys.stderr)
        return 1
    print(f"autograder: wrote {out} for {a.platform}, labs {','.join(map(str, a.labs))}: {what}")
    print(f"autograder: what to do with it: {template(root, a.platform, 'README.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
