#!/usr/bin/python3
"""Proves ./sandbox autograder: each course platform's package, made from this tree, run as its
platform runs it, in a temporary folder that stands in for the platform's layout.

    check_platforms.py --root ROOT --build BUILD [--labs 1,2] [--only gradescope,...] [--keep]
                       [--in-distro RELEASE]

- Gradescope: the zip unpacked to <tmp>/autograder/source, its setup.sh run for real (it builds
  the grader from the zip's sources), then run_autograder (copied to <tmp>/autograder, as
  Gradescope does) for submissions put in <tmp>/autograder/submission: a flat upload of the
  reference solutions, a folder mirroring the repository with a typical mistake, one .zip, a
  partial and an empty upload, and an install without its grader. Student code runs as on
  Gradescope, as root without namespaces (SANDBOX_CONTAINMENT=dropped-user). With --in-distro,
  setup.sh and run_autograder run in a minimal Debian (.ci/distro) that has only what setup.sh
  installs, as on Gradescope's image: a package setup.sh forgets fails there.
- PrairieLearn: the entrypoint of the package's tree, unchanged, with GRADE_ROOT=<tmp>/grade
  (results/ not made beforehand) and the build's grader, for the same kinds of submission,
  the starters of every lab (many failing images: the 1 MB limit) and a missing grader.
- Classroom: the handout with its workflow; the workflow's ids, runners and env checked, then
  each lab's step run in the handout as the workflow runs it ($GITHUB_OUTPUT a file), for the
  starters, for the solutions copied in, and for a build that cannot happen.
Each results file is validated against its platform's schema (tests/grading/*.schema.json).
The scores are compared with what the graded tests' sources declare (GRADED_TEST(LabNN, Name,
points) in tests/graded/ and, public, tests/graded/public/), not with numbers written here.
Bad arguments of ./sandbox autograder and classroom-result must exit 2 naming the culprit.
Exit 0 when every check passes. Debian's python3, python3-jsonschema and python3-yaml.
"""
import argparse
import base64
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

import jsonschema
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the repository
sys.path.insert(0, os.path.join(HERE, "..", "grading"))
import mistakes  # noqa: E402

SCHEMAS = os.path.join(HERE, "..", "grading")
SETUP_TIMEOUT_S = 2400
RUN_TIMEOUT_S = 900
PRAIRIELEARN_MAX_BYTES = 1024 * 1024
PRAIRIELEARN_MAX_TIMEOUT_S = 600
MIRROR = "my-work/gl-shading-sandbox"  # where a student's copy of the repository is, in the mistake's upload
PARTS = ("bad-input", "prairielearn", "classroom", "gradescope")
GRADED_TEST = re.compile(r"GRADED_TEST\(\s*Lab(\d+)\s*,\s*(\w+)\s*,\s*(\d+)\s*\)")
failures = []
timings = []


def fail(text):
    failures.append(text)
    print("FAIL " + text, flush=True)


def check(condition, text):
    if not condition:
        fail(text)
    return condition


def run(command, what, timeout=RUN_TIMEOUT_S, **kwargs):
    start = time.monotonic()
    done = subprocess.run(command, capture_output=True, text=True, timeout=timeout, check=False, **kwargs)
    seconds = time.monotonic() - start
    timings.append((what, seconds))
    print(f"{what}: exit {done.returncode}, {seconds:.1f} s", flush=True)
    return done


def validate(data, schema, where):
    with open(os.path.join(SCHEMAS, schema), encoding="utf-8") as f:
        try:
            jsonschema.validate(data, json.load(f))
        except jsonschema.ValidationError as e:
            fail(f"{where} does not match {schema}: {e.message} (at {'/'.join(map(str, e.absolute_path))})")


def read_json(path, where):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{where}: {path} is not readable JSON ({e})")
        return None


# ---- what the sources declare, and the submissions

def declared_tests(root, labs):
    """{(lab, name): (points, public)} from the graded tests' sources."""
    tests = {}
    for public in (False, True):
        folder = os.path.join(root, "tests", "graded", "public" if public else "")
        for path in sorted(glob.glob(os.path.join(folder, "*.cpp"))):
            with open(path, encoding="utf-8") as f:
                for m in GRADED_TEST.finditer(f.read()):
                    if int(m[1]) in labs:
                        tests[(int(m[1]), m[2])] = (int(m[3]), public)
    return tests


def student_files(root, labs):
    """Root-relative student files of the labs: the reference solutions' paths, without "solutions/"."""
    files = []
    for top in ("shaders", "labs"):
        base = os.path.join(root, top, "solutions")
        for lab in sorted(os.listdir(base)):
            if int(lab[:2]) in labs:
                files += [f"{top}/{lab}/{n}" for n in sorted(os.listdir(os.path.join(base, lab)))]
    return files


def solution_of(root, rel):
    top, rest = rel.split("/", 1)
    return os.path.join(root, top, "solutions", rest)


def flat_upload(dest, sources):
    """The files side by side, as a student drags them into an upload form."""
    os.makedirs(dest, exist_ok=True)
    for path in sources:
        shutil.copy(path, os.path.join(dest, os.path.basename(path)))


def pick_mistake(root, labs):
    """The first typical mistake of the labs that is one wrong file (no file removed, no options)."""
    for path in mistakes.patch_files(root):
        m = mistakes.parse(path)
        if m.lab_number in labs and not m.remove and not m.args and m.expectations:
            return m
    raise SystemExit(f"check_platforms: no typical mistake for labs {labs} in tests/mistakes/")


def make_submissions(root, labs, work):
    """{case: (folder, what it must give)}, each folder as a student hands it in."""
    files = student_files(root, labs)
    first = [f for f in files if int(f.split("/")[1][:2]) == labs[0]]
    cases = {}
    flat_upload(os.path.join(work, "solution"), [solution_of(root, f) for f in files])
    cases["solution"] = os.path.join(work, "solution")
    mistake = pick_mistake(root, labs)
    mirrored = os.path.join(work, "mistake", MIRROR)
    done = run([sys.executable, os.path.join(root, "tests", "grading", "mistakes.py"), mistake.full_name, mirrored],
               f"mistakes.py {mistake.full_name}")
    check(done.returncode == 0, f"mistakes.py {mistake.full_name} failed: {done.stderr.strip()}")
    cases["mistake"] = os.path.join(work, "mistake")
    os.makedirs(os.path.join(work, "zip"))
    with zipfile.ZipFile(os.path.join(work, "zip", "lab-files.zip"), "w") as z:
        for f in files:
            z.write(solution_of(root, f), "my-labs/" + f)
    cases["zip"] = os.path.join(work, "zip")
    flat_upload(os.path.join(work, "partial"), [solution_of(root, f) for f in first])
    cases["partial"] = os.path.join(work, "partial")
    os.makedirs(os.path.join(work, "empty"))
    cases["empty"] = os.path.join(work, "empty")
    missing = [f for f in files if f not in first]
    return cases, mistake, missing, files


def place(source, dest):
    """The platform's folder of the student's files, fresh."""
    shutil.rmtree(dest, ignore_errors=True)
    shutil.copytree(source, dest)


def test_key(name):
    """"Lab01.CosineLaw" or results.json's number "1.CosineLaw" -> (1, "CosineLaw")."""
    lab, _, test = name.partition(".")
    return int(lab.removeprefix("Lab")), test


def make_package(root, build, labs, platform, out):
    done = run([sys.executable, os.path.join(root, "scripts", "autograder.py"), "--root", root, "--build", build,
                platform, out, "--labs", ",".join(map(str, labs))], f"autograder.py {platform}")
    return check(done.returncode == 0, f"autograder.py {platform} failed: {done.stderr.strip()}")


# ---- bad input

def check_bad_input(root, build, work):
    env = dict(os.environ, SANDBOX_BUILD_DIR=build)
    sandbox = os.path.join(root, "sandbox")
    full = os.path.join(work, "full")
    os.makedirs(full)
    open(os.path.join(full, "a-file"), "w").close()
    for args, culprit in [
        (["autograder", "gradescope"], "OUT"),
        (["autograder", "moodle", os.path.join(work, "x")], "moodle"),
        (["autograder", "gradescope", os.path.join(work, "x.zip"), "--labs", "99"], "99"),
        (["autograder", "prairielearn", os.path.join(work, "x"), "--labs", "1,two"], "1,two"),
        (["autograder", "gradescope", os.path.join(work, "x.tar")], "x.tar"),
        (["autograder", "prairielearn", full], full),
        (["autograder", "classroom", full], full),
        (["autograder", "prairielearn", os.path.join(root, "pl-package")], "inside the repository"),
        (["classroom-result"], "usage"),
        (["classroom-result", "1", "--max-score", "lots"], "--max-score"),
        (["classroom-result", "99"], "99"),
    ]:
        done = run([sandbox, *args], "./sandbox " + " ".join(args), timeout=120, env=env)
        check(done.returncode == 2, f"./sandbox {' '.join(args)} exited {done.returncode}, not 2: {done.stderr.strip()}")
        check(culprit in done.stderr, f"./sandbox {' '.join(args)} does not name {culprit}: {done.stderr.strip()}")
    check(not os.path.exists(os.path.join(root, "pl-package")), "a refused package was written anyway")


# ---- Gradescope

def check_gradescope_results(results, case, declared, labs, mistake, missing):
    where = f"gradescope {case}"
    validate(results, "gradescope_results.schema.json", where + " results.json")
    tests = results.get("tests", [])
    score = sum(t.get("score", 0) for t in tests)
    top = sum(t.get("max_score", 0) for t in tests)
    declared_max = sum(points for points, _ in declared.values())
    got = {test_key(t["number"]): t for t in tests if "number" in t}
    check(set(got) == set(declared), f"{where}: its tests are not the labs' graded tests: "
          f"missing {sorted(set(declared) - set(got))[:5]}, extra {sorted(set(got) - set(declared))[:5]}")
    for key, (points, public) in declared.items():
        t = got.get(key)
        if t is None:
            continue
        check(t["max_score"] == points, f"{where}: {key} has max_score {t['max_score']}, its source says {points}")
        visibility = "visible" if public else "after_published"
        check(t.get("visibility") == visibility, f"{where}: {key} is {t.get('visibility')}, not {visibility}")
    check(results.get("score") == score, f"{where}: top score {results.get('score')} is not its tests' sum {score}")
    check(top == declared_max and results.get("max_score") == declared_max,
          f"{where}: max_score {results.get('max_score')} (tests: {top}) is not the sources' {declared_max}")
    check(results.get("stdout_visibility") == "hidden", f"{where}: the grader's stdout (hidden tests) is shown to students")
    output = results.get("output", "")
    if case in ("solution", "zip"):
        check(score == declared_max > 0, f"{where}: the solutions get {score}/{declared_max}")
    elif case == "mistake":
        check(score < declared_max, f"{where}: the mistake {mistake.full_name} gets full marks")
        for test, message in mistake.expectations:
            t = got.get(test_key(test))
            check(t is not None and t["status"] == "failed" and message in t["output"],
                  f"{where}: {test} does not fail with '{message}'")
    elif case == "partial":
        check(0 < score < declared_max, f"{where}: a partial upload gets {score}/{declared_max}")
        for f in missing:
            check(f in output, f"{where}: the output does not name the missing {f}: {output}")
    elif case == "empty":
        check(score == 0, f"{where}: an empty upload gets {score}")
        check("None of the files to submit was found" in output, f"{where}: the output does not say so: {output}")
    print(f"{where}: {score}/{declared_max}", flush=True)


def check_gradescope(root, build, labs, work, cases, declared, mistake, missing):
    package = os.path.join(work, "gradescope.zip")
    if not make_package(root, build, labs, "gradescope", package):
        return
    with zipfile.ZipFile(package) as z:
        names = set(z.namelist())
    for name in ("setup.sh", "run_autograder", "glad/src/gl.c", "autograder.conf", "shaders/solutions/01_diffuse/diffuse.glsl"):
        check(name in names, f"gradescope.zip has no {name} at its root")
    for name in names:
        check(not re.match(r"(build|out|\.git)(/|$)", name), f"gradescope.zip holds {name}")
    autograder = os.path.join(work, "autograder")
    source = os.path.join(autograder, "source")
    os.makedirs(source)
    done = run(["unzip", "-q", package, "-d", source], "unzip")
    check(done.returncode == 0, f"unzip failed: {done.stderr.strip()}")
    env = dict(os.environ, AUTOGRADER_ROOT=autograder)
    done = run(["bash", os.path.join(source, "setup.sh")], "gradescope setup.sh (builds the grader)",
               timeout=SETUP_TIMEOUT_S, env=env, cwd=source)
    if not check(done.returncode == 0, f"setup.sh failed: {done.stdout[-3000:]}{done.stderr[-3000:]}"):
        return
    check("installing" not in done.stdout + done.stderr, f"setup.sh installed packages here: {done.stdout}")
    # Gradescope copies run_autograder to /autograder and runs it there, as root, without namespaces.
    shutil.copy(os.path.join(source, "run_autograder"), os.path.join(autograder, "run_autograder"))
    os.chmod(os.path.join(autograder, "run_autograder"), 0o755)
    if os.geteuid() == 0:
        env["SANDBOX_CONTAINMENT"] = "dropped-user"
    results_path = os.path.join(autograder, "results", "results.json")
    for case, folder in cases.items():
        place(folder, os.path.join(autograder, "submission"))
        shutil.rmtree(os.path.join(autograder, "results"), ignore_errors=True)
        done = run([os.path.join(autograder, "run_autograder")], f"gradescope run_autograder, {case}", env=env, cwd=autograder)
        check(done.returncode == 0, f"run_autograder ({case}) exited {done.returncode}: {done.stderr[-2000:]}")
        results = read_json(results_path, f"gradescope {case}")
        if results is not None:
            check_gradescope_results(results, case, declared, labs, mistake, missing)
    # An install without its grader (a build that did not finish) still gives a results.json.
    grader = os.path.join(source, "build", "bin", "grader")
    os.rename(grader, grader + ".away")
    place(cases["solution"], os.path.join(autograder, "submission"))
    shutil.rmtree(os.path.join(autograder, "results"), ignore_errors=True)
    done = run([os.path.join(autograder, "run_autograder")], "gradescope run_autograder, no grader", env=env, cwd=autograder)
    os.rename(grader + ".away", grader)
    results = read_json(results_path, "gradescope no grader")
    if results is not None:
        validate(results, "gradescope_results.schema.json", "gradescope no grader results.json")
        check(results.get("score") == 0 and "not built" in results.get("output", ""),
              f"gradescope without its grader: {results}")



# Inside a minimal Debian (.ci/distro): only what setup.sh installs is there. setup.sh, then
# run_autograder for each case, as Gradescope runs them; the results come back through /out.
GRADESCOPE_IN_DISTRO = r"""set -u
mkdir -p /autograder
cp -a /src/package /autograder/source
bash /autograder/source/setup.sh >/out/setup.log 2>&1; echo $? >/out/setup.rc
[ "$(cat /out/setup.rc)" = 0 ] || exit 0
cp /autograder/source/run_autograder /autograder/run_autograder
for case in /src/cases/*; do
  name=$(basename "$case")
  rm -rf /autograder/submission /autograder/results
  cp -a "$case" /autograder/submission
  (cd /autograder && SANDBOX_CONTAINMENT=dropped-user ./run_autograder) >"/out/$name.log" 2>&1
  echo $? >"/out/$name.rc"
  cp /autograder/results/results.json "/out/$name.json" 2>/dev/null
done
"""


def check_gradescope_in_distro(root, build, labs, work, cases, declared, mistake, missing, release):
    """The package's setup.sh and run_autograder in a minimal Debian RELEASE that has only what
    setup.sh itself installs: a package it forgets fails here."""
    package = os.path.join(work, "gradescope.zip")
    if not make_package(root, build, labs, "gradescope", package):
        return
    tree = os.path.join(work, "distro-tree")
    os.makedirs(os.path.join(tree, "package"))
    done = run(["unzip", "-q", package, "-d", os.path.join(tree, "package")], "unzip")
    check(done.returncode == 0, f"unzip failed: {done.stderr.strip()}")
    for case, folder in cases.items():
        shutil.copytree(folder, os.path.join(tree, "cases", case))
    out = os.path.join(work, "distro-out")
    done = run([os.path.join(root, ".ci", "distro"), "--out", out, release, os.path.join(work, "distro-run"), tree,
                "--", "bash", "-c", GRADESCOPE_IN_DISTRO],
               f"gradescope in a minimal {release}: setup.sh and run_autograder", timeout=SETUP_TIMEOUT_S + RUN_TIMEOUT_S)
    check(done.returncode == 0, f".ci/distro {release} exited {done.returncode}: {done.stderr[-2000:]}")

    def read(name):
        path = os.path.join(out, name)
        return open(path, encoding="utf-8", errors="replace").read() if os.path.exists(path) else ""
    if not check(read("setup.rc").strip() == "0", f"setup.sh in {release} failed: {read('setup.log')[-3000:]}"):
        return
    for case in cases:
        check(read(f"{case}.rc").strip() == "0", f"run_autograder ({case}) in {release}: {read(case + '.log')[-2000:]}")
        results = read_json(os.path.join(out, f"{case}.json"), f"gradescope {case} in {release}")
        if results is not None:
            check_gradescope_results(results, case, declared, labs, mistake, missing)


# ---- PrairieLearn

def check_prairielearn_results(results, size, case, declared, mistake, missing, every_lab):
    where = f"prairielearn {case}"
    validate(results, "prairielearn_results.schema.json", where + " results.json")
    check(size < PRAIRIELEARN_MAX_BYTES, f"{where}: results.json has {size} bytes, over PrairieLearn's 1 MB")
    if case == "empty":
        check(results.get("gradable") is False, f"{where}: an empty upload is gradable")
        errors = " ".join(results.get("format_errors", []))
        for f in missing:
            check(f in errors, f"{where}: format_errors do not name {f}")
        return
    check(results.get("gradable") is True, f"{where}: not gradable: {results.get('format_errors')}")
    tests = results.get("tests", [])
    points = sum(t["points"] for t in tests)
    top = sum(t["max_points"] for t in tests)
    score = results.get("score", -1)
    check(all(0 <= t["points"] <= t["max_points"] for t in tests), f"{where}: a test has points outside 0..max_points")
    check(abs(score - (points / top if top else 0)) < 1e-9, f"{where}: score {score} is not {points}/{top}")
    if case == "starters":
        check(score < 1, f"{where}: the starters get {score}")
        images = [i for t in tests for i in t.get("images", [])]
        check(len(images) > 0, f"{where}: no failing test shows its images")
        graded = {t.get("description") for t in tests}
        check(graded == set(every_lab), f"{where}: graded {sorted(graded)}, not every lab (SANDBOX_LABS)")
        print(f"{where}: {score:.3f}, {len(images)} images, {size} bytes", flush=True)
        return
    declared_max = sum(p for p, _ in declared.values())
    check(top == declared_max, f"{where}: max_points add up to {top}, the sources' to {declared_max}")
    if case in ("solution", "zip"):
        check(score == 1.0, f"{where}: the solutions get {score}")
    elif case == "mistake":
        check(score < 1, f"{where}: the mistake {mistake.full_name} gets {score}")
        failed = [t for t in tests if t["points"] < t["max_points"]]
        check(any(t.get("images") for t in failed) or all("Image" not in t["name"] for t in failed),
              f"{where}: a failing image test has no images")
    elif case == "partial":
        check(0 < score < 1, f"{where}: a partial upload gets {score}")
        for f in missing:
            check(f in results.get("message", ""), f"{where}: the message does not name the missing {f}")
    print(f"{where}: {score:.3f} ({points}/{top}), {size} bytes", flush=True)


def check_prairielearn(root, build, labs, work, cases, declared, mistake, missing):
    package = os.path.join(work, "prairielearn")
    if not make_package(root, build, labs, "prairielearn", package):
        return
    info = read_json(os.path.join(package, "info.json"), "prairielearn info.json") or {}
    options = info.get("externalGradingOptions", {})
    check(info.get("gradingMethod") == "External", "info.json: gradingMethod is not External")
    check(0 < options.get("timeout", 0) <= PRAIRIELEARN_MAX_TIMEOUT_S, f"info.json: timeout {options.get('timeout')}")
    check(options.get("enableNetworking") is False, "info.json: networking is not off")
    check(options.get("environment", {}).get("SANDBOX_LABS") == ",".join(map(str, labs)), "info.json: SANDBOX_LABS")
    entrypoint = options.get("entrypoint", "")
    with open(os.path.join(package, "Dockerfile"), encoding="utf-8") as f:
        dockerfile = f.read()
    check(re.search(r"^FROM debian:12$", dockerfile, re.M), "Dockerfile: not FROM debian:12")
    copied = re.search(r"^COPY tree (\S+)$", dockerfile, re.M)
    check(copied and f'ENTRYPOINT ["{entrypoint}"]' in dockerfile, "Dockerfile: no COPY tree, or its ENTRYPOINT is not info.json's")
    script = os.path.join(package, "tree", os.path.relpath(entrypoint, copied[1] if copied else "/"))
    if not check(os.access(script, os.X_OK), f"the entrypoint {entrypoint} is not an executable {script}"):
        return
    grade = os.path.join(work, "grade")
    env = dict(os.environ, GRADE_ROOT=grade, SANDBOX_GRADER=os.path.join(build, "bin", "grader"))
    results_path = os.path.join(grade, "results", "results.json")
    runs = dict(cases)
    runs["starters"] = None
    for case, folder in runs.items():
        shutil.rmtree(grade, ignore_errors=True)  # /grade/results is not made by PrairieLearn
        student = os.path.join(grade, "student")
        case_env = env
        if case == "starters":  # every lab's starters: many failing tests with images
            every = sorted({int(f.split("/")[1][:2]) for f in student_files(root, range(100))})
            flat_upload(student, [os.path.join(root, f) for f in student_files(root, every)])
            case_env = dict(env, SANDBOX_LABS=",".join(map(str, every)))
        elif case == "mistake":  # PrairieLearn's upload is flat: the mirrored files, side by side
            flat_upload(student, [os.path.join(folder, MIRROR, f) for f in student_files(root, labs)])
        else:
            place(folder, student)
        done = run([script], f"prairielearn entrypoint, {case}", env=case_env)
        check(done.returncode == 0, f"the entrypoint ({case}) exited {done.returncode}: {done.stderr[-2000:]}")
        results = read_json(results_path, f"prairielearn {case}")
        if results is not None:
            check_prairielearn_results(results, os.path.getsize(results_path), case, declared, mistake, missing,
                                       {f.split("/")[1] for f in student_files(root, range(100))})
    shutil.rmtree(grade, ignore_errors=True)
    place(cases["solution"], os.path.join(grade, "student"))
    run([script], "prairielearn entrypoint, no grader", env=dict(env, SANDBOX_GRADER=os.path.join(work, "no-grader")))
    results = read_json(results_path, "prairielearn no grader")
    if results is not None:
        validate(results, "prairielearn_results.schema.json", "prairielearn no grader results.json")
        check(results.get("gradable") is False and "not built" in " ".join(results.get("format_errors", [])),
              f"prairielearn without its grader: {results}")


# ---- GitHub Classroom

def check_workflow(workflow, labs):
    """The workflow in Classroom's shape; returns {step id: its run command}."""
    check(workflow.get("name") == "Autograding Tests", "classroom.yml: name is not 'Autograding Tests'")
    triggers = workflow.get("on", workflow.get(True))  # YAML 1.1 reads a bare `on` as true
    check(set(triggers or []) >= {"push", "repository_dispatch", "workflow_dispatch"}, f"classroom.yml: on: {triggers}")
    check(workflow.get("permissions") == {"checks": "write", "actions": "read", "contents": "read"},
          f"classroom.yml: permissions {workflow.get('permissions')}")
    job = workflow.get("jobs", {}).get("run-autograding-tests", {})
    check(job.get("runs-on") == "ubuntu-latest", "classroom.yml: the job does not run on ubuntu-latest")
    check(job.get("if") == "github.actor != 'github-classroom[bot]'", f"classroom.yml: if: {job.get('if')}")
    steps = job.get("steps", [])
    check(steps and steps[0].get("uses", "").startswith("actions/checkout@"), "classroom.yml: no checkout first")
    runs = {s["id"]: s["run"] for s in steps if "id" in s}
    check(list(runs) == [f"lab{lab:02d}" for lab in labs], f"classroom.yml: step ids {list(runs)} are not the labs'")
    reporter = steps[-1] if steps else {}
    check(reporter.get("uses") == "classroom-resources/autograding-grading-reporter@v1", "classroom.yml: no reporter last")
    runners = [r.strip() for r in str(reporter.get("with", {}).get("runners", "")).split(",")]
    check(runners == list(runs), f"classroom.yml: runners {runners} are not the step ids {list(runs)}")
    expected_env = {f"{r.upper()}_RESULTS": f"${{{{ steps.{r}.outputs.result }}}}" for r in runners}
    check(reporter.get("env") == expected_env, f"classroom.yml: the reporter's env {reporter.get('env')}")
    return runs, dict(job.get("env") or {})


def run_step(handout, step, command, env, work):
    """The step as GitHub runs it: bash in the checkout, $GITHUB_OUTPUT a fresh file; returns the
    decoded result and the step's stdout."""
    output = os.path.join(work, f"github-output-{step}")
    open(output, "w").close()
    done = run(["bash", "-e", "-c", command], f"classroom step {step}: {command}", timeout=SETUP_TIMEOUT_S,
               env=dict(env, GITHUB_OUTPUT=output), cwd=handout)
    check(done.returncode == 0, f"classroom step {step} exited {done.returncode}: {done.stderr[-2000:]}")
    with open(output, encoding="utf-8") as f:
        lines = [line for line in f.read().splitlines() if line.startswith("result=")]
    if not check(len(lines) == 1, f"classroom step {step}: {len(lines)} result= lines in $GITHUB_OUTPUT"):
        return None, done.stdout
    try:
        result = json.loads(base64.b64decode(lines[0][len("result="):], validate=True))
    except ValueError as e:
        fail(f"classroom step {step}: result is not base64 JSON ({e})")
        return None, done.stdout
    validate(result, "classroom_result.schema.json", f"classroom step {step} result")
    return result, done.stdout


def check_guard(stdout, step):
    """What the grader printed is fenced: ::stop-commands::TOKEN ... ::TOKEN::, TOKEN unguessable."""
    m = re.match(r"::stop-commands::([0-9a-f]{32,})\n", stdout)
    if check(m, f"classroom step {step}: its output does not start with ::stop-commands::<token>"):
        check(f"\n::{m[1]}::\n" in stdout, f"classroom step {step}: the workflow commands are not turned back on")
        return m[1]
    return None


def reporter_points(results):
    """What Classroom's reporter records (notify-classroom.js): the tests' scores and the max_scores, added."""
    total = sum(t["score"] for r in results for t in r["tests"])
    top = sum(r["max_score"] for r in results if r["max_score"])
    return total, top


def check_verify_step(workflow, handout):
    """The workflow's step that verifies the checks: it passes on the handout as made, and
    refuses, naming the file, a reference image a student replaced or a test they added."""
    steps = workflow.get("jobs", {}).get("run-autograding-tests", {}).get("steps", [])
    names = [s.get("name") for s in steps]
    if not check("Verify the checks" in names, "classroom.yml: no step verifies the checks"):
        return
    verify = steps[names.index("Verify the checks")]
    check(names.index("Verify the checks") == 1 and verify.get("shell") == "python3 {0}",
          "classroom.yml: the checks are not verified first after the checkout (in python3)")

    def verdict():
        done = subprocess.run([sys.executable, "-c", verify["run"]], capture_output=True, text=True, cwd=handout,
                              timeout=SETUP_TIMEOUT_S)
        return done.returncode, done.stdout + done.stderr

    code, said = verdict()
    check(code == 0, f"classroom: the checks of the handout as made are refused: {said.strip()}")
    folder = os.path.join(handout, "tests", "graded", "reference-images", "01_diffuse")
    image = os.path.join(folder, sorted(os.listdir(folder))[0])
    relative = os.path.relpath(image, handout)
    with open(image, "rb") as f:
        original = f.read()
    added = os.path.join(handout, "tests", "graded", "public", "extra_test.cpp")
    try:
        with open(image, "wb") as f:  # the student's own render: any other PNG bytes
            f.write(original[:-1] + bytes([original[-1] ^ 1]))
        code, said = verdict()
        check(code != 0 and f"the checks were changed: {relative}" in said,
              f"classroom: a replaced {relative} was not refused by name (exit {code}): {said.strip()}")
        with open(image, "wb") as f:
            f.write(original)
        with open(added, "w", encoding="utf-8") as f:
            f.write("// a test the student added\n")
        code, said = verdict()
        check(code != 0 and os.path.relpath(added, handout) + " (added)" in said,
              f"classroom: an added test file was not refused (exit {code}): {said.strip()}")
    finally:
        with open(image, "wb") as f:
            f.write(original)
        if os.path.exists(added):
            os.remove(added)
    check(verdict()[0] == 0, "classroom: the restored handout is still refused")


def check_classroom(root, build, labs, work, declared):
    handout = os.path.join(work, "classroom")
    if not make_package(root, build, labs, "classroom", handout):
        return
    check(not os.path.exists(os.path.join(handout, "shaders", "solutions")), "the classroom handout has the solutions")
    check(not os.path.exists(os.path.join(handout, ".github", "README.md")), "the handout's README would be .github's")
    check(os.path.isfile(os.path.join(handout, ".github", "CLASSROOM.md")), "no .github/CLASSROOM.md")
    with open(os.path.join(handout, ".github", "workflows", "classroom.yml"), encoding="utf-8") as f:
        workflow = yaml.safe_load(f)
    runs, job_env = check_workflow(workflow, labs)
    check_verify_step(workflow, handout)
    public_max = {lab: sum(p for (l, _), (p, public) in declared.items() if l == lab and public) for lab in labs}
    env = dict(os.environ, **{k: str(v) for k, v in job_env.items()})
    tokens = set()
    for phase in ("starter", "solution"):
        if phase == "solution":  # the reference solutions copied over the starters
            for f in student_files(root, labs):
                shutil.copy(solution_of(root, f), os.path.join(handout, f))
        results = []
        for step, command in runs.items():
            lab = int(step[3:])
            m = re.search(r"--max-score (\d+)", command)
            check(m and int(m[1]) == public_max[lab], f"classroom step {step}: --max-score is not the public {public_max[lab]}")
            result, stdout = run_step(handout, step, command, env, work)
            tokens.add(check_guard(stdout, step))
            if result is None:
                continue
            results.append(result)
            check(result["max_score"] == public_max[lab],
                  f"classroom {phase} {step}: max_score {result['max_score']}, the public tests' {public_max[lab]}")
            check(result["status"] == ("pass" if phase == "solution" else "fail"), f"classroom {phase} {step}: {result['status']}")
        total, top = reporter_points(results)
        print(f"classroom {phase}: the reporter records {total}/{top}", flush=True)
        check(top == sum(public_max.values()) > 0, f"classroom {phase}: max {top}, the public tests' {sum(public_max.values())}")
        check(total == top if phase == "solution" else total < top, f"classroom {phase}: {total}/{top}")
    check(None not in tokens and len(tokens) == 2 * len(runs), "classroom: a step's token was missing or used twice")
    # A repository that cannot build still gives a result: status error, 0 of the lab's points.
    step, command = next(iter(runs.items()))
    result, _ = run_step(handout, step, command, dict(env, SANDBOX_BUILD_DIR="/dev/null/build"), work)
    if result is not None:
        lab = int(step[3:])
        check(result["status"] == "error" and result["max_score"] == public_max[lab] and reporter_points([result])[0] == 0,
              f"classroom: a build that fails gives {result}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", required=True)
    parser.add_argument("--build", required=True, help="the instructor's build (bin/grader, the GL loader)")
    parser.add_argument("--labs", default="1,2", help="the packages' labs (default 1,2)")
    parser.add_argument("--only", default=",".join(PARTS), help=f"some of {','.join(PARTS)} (default: all)")
    parser.add_argument("--keep", action="store_true", help="keep the temporary folder")
    parser.add_argument("--in-distro", metavar="RELEASE",
                        help="Gradescope's package in a minimal Debian RELEASE (.ci/distro, root), not here")
    a = parser.parse_args()
    root, build = os.path.abspath(a.root), os.path.abspath(a.build)
    labs = sorted({int(x) for x in a.labs.split(",")})
    work = tempfile.mkdtemp(prefix="sandbox-platforms-")
    start = time.monotonic()
    try:
        declared = declared_tests(root, labs)
        check(len(declared) > 0, f"no GRADED_TEST of labs {labs} in tests/graded/: the checks could not fail")
        cases, mistake, missing, _ = make_submissions(root, labs, os.path.join(work, "submissions"))
        only = a.only.split(",")
        if "bad-input" in only:
            check_bad_input(root, build, work)
        if "prairielearn" in only:
            check_prairielearn(root, build, labs, work, cases, declared, mistake, missing)
        if "classroom" in only:
            check_classroom(root, build, labs, work, declared)
        if "gradescope" in only and a.in_distro:
            check_gradescope_in_distro(root, build, labs, work, cases, declared, mistake, missing, a.in_distro)
        elif "gradescope" in only:
            check_gradescope(root, build, labs, work, cases, declared, mistake, missing)
    finally:
        if a.keep:
            print(f"kept {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    print("\ntimes:")
    for what, seconds in timings:
        if seconds >= 1:
            print(f"  {seconds:7.1f} s  {what}")
    print(f"  {time.monotonic() - start:7.1f} s  in all")
    print(f"{len(failures)} failed" if failures else "platform checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
