#!/usr/bin/python3
"""Proves ./sandbox handout: the repository a student gets holds no line of any reference
solution or C++ oracle, builds, runs every lab, and its ./sandbox check 1 fails the starter and
passes a correct submission (so do checks 2 to 5, labs 04 and 05 with the student's C++); the
instructor's commands and --solution say clearly that the reference is not there. The quick
start (run 01_diffuse, check 1) also works for a student without root: with user namespaces
(the check's jail is bubblewrap's) and where they are refused (limits-only, and it says so).

    check_handout.py --root ROOT --build BUILD

ROOT is the instructor's repository (in CI a fresh clone: the handout takes the files git
tracks), BUILD its build folder. Exit 0 when every check passes.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

# A solution's line shorter than this (stripped) is no secret: "}", "return n;".
MIN_SECRET_CHARS = 12
# Nor are directives, comments and declarations without code ("#include <glm/glm.hpp>",
# "struct Material {"): a secret line computes something.
NOT_CODE = ("#", "//", "/*", "*")
CODE_MARKS = ("(", "=")
ORACLE = re.compile(r"tests/graded/[^/]*oracle[^/]*\.h$")
STEP_TIMEOUT_S = 1500
# A student without root: an unnamed uid, as on a machine the student does not administer.
STUDENT_UID = 64123
failures = []


def fail(text):
    failures.append(text)
    print("FAIL " + text)


def lines_of(path):
    try:
        with open(path, encoding="utf-8") as f:
            return [line.strip() for line in f]
    except (UnicodeDecodeError, OSError):
        return []


def secret_lines(root):
    """{stripped line: the file it comes from} of every line of code of every solution and
    oracle, less the lines its starter has too (signatures, the task's comments)."""
    secrets = {}
    sources = []
    for folder in ("shaders/solutions", "labs/solutions"):
        for base, _, names in os.walk(os.path.join(root, folder)):
            for name in names:
                path = os.path.join(base, name)
                rel = os.path.relpath(path, os.path.join(root, folder))
                starter = os.path.join(root, "shaders" if folder.startswith("shaders") else "labs", rel)
                sources.append((path, set(lines_of(starter))))
    for base, _, names in os.walk(os.path.join(root, "tests", "graded")):
        for name in names:
            path = os.path.join(base, name)
            if ORACLE.search(os.path.relpath(path, root).replace(os.sep, "/")):
                sources.append((path, set()))
    for path, starter in sources:
        for line in lines_of(path):
            code = not line.startswith(NOT_CODE) and any(mark in line for mark in CODE_MARKS)
            if code and len(line) >= MIN_SECRET_CHARS and line not in starter:
                secrets.setdefault(line, os.path.relpath(path, root))
    return secrets


def check_no_secrets(root, handout):
    secrets = secret_lines(root)
    if not secrets:
        fail("found no solution lines to look for: the check could not fail")
    for base, _, names in os.walk(handout):
        for name in names:
            path = os.path.join(base, name)
            for number, line in enumerate(lines_of(path), 1):
                if line in secrets:
                    fail(f"{os.path.relpath(path, handout)}:{number} is a line of {secrets[line]}: {line}")
    for gone in ("shaders/solutions", "labs/solutions", "tests/mistakes", "tests/tamper"):
        if os.path.exists(os.path.join(handout, gone)):
            fail(f"the handout has {gone}")
    print(f"looked for {len(secrets)} solution and oracle lines in the handout")


def sandbox(handout, *args, expect=0, prefix=(), env=None):
    env = dict(os.environ, SANDBOX_BUILD_DIR=os.path.join(handout, "build"), **(env or {}))
    done = subprocess.run([*prefix, os.path.join(handout, "sandbox"), *args], cwd=handout, capture_output=True,
                          text=True, timeout=STEP_TIMEOUT_S, env=env)
    if done.returncode != expect:
        fail(f"{' '.join(prefix)} ./sandbox {' '.join(args)} in the handout exited {done.returncode}, not {expect}:\n"
             f"{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return done


def chown_tree(path, uid):
    for top, dirs, files in os.walk(path):
        for name in [top, *(os.path.join(top, n) for n in dirs + files)]:
            os.lchown(name, uid, uid)


def check_without_root(work, handout):
    """The quick start as a student without root (run as STUDENT_UID when this runs as root):
    the check's jail is bubblewrap's, through an unprivileged user namespace; and with user
    namespaces refused (bubblewrap's --disable-userns), the check still works, limits-only,
    and says so."""
    prefix = []
    if os.geteuid() == 0:
        os.chmod(work, 0o755)
        chown_tree(handout, STUDENT_UID)
        prefix = ["setpriv", f"--reuid={STUDENT_UID}", f"--regid={STUDENT_UID}", "--clear-groups"]
    home = os.path.join(handout, "out", "home")  # the Mesa shader cache, a student's own
    os.makedirs(home, exist_ok=True)
    env = {"HOME": home}
    try:
        ran = sandbox(handout, "run", "01_diffuse", "--headless", prefix=prefix, env=env)
        if ran.returncode == 0 and not os.path.isfile(os.path.join(handout, "out", "01_diffuse", "shaded.png")):
            fail("./sandbox run 01_diffuse without root wrote no out/01_diffuse/shaded.png")
        checked = sandbox(handout, "check", "1", prefix=prefix, env=env)
        check_score(handout, "01_diffuse", want_full=False)
        if "namespaces: student code ran in bubblewrap" not in checked.stdout + checked.stderr:
            fail(f"./sandbox check 1 without root did not jail in bubblewrap:\n{checked.stdout[-2000:]}")
        # The kernel refusing user namespaces (a distribution's policy): bubblewrap's own
        # user namespace that allows no further one, the student's uid inside it.
        refused = ["bwrap", "--bind", "/", "/", "--dev", "/dev", "--proc", "/proc", "--unshare-user",
                   "--disable-userns", "--uid", str(os.geteuid() or STUDENT_UID), "--"]
        checked = sandbox(handout, "check", "1", prefix=prefix + refused, env=env)
        check_score(handout, "01_diffuse", want_full=False)
        if "limits-only" not in checked.stdout + checked.stderr:
            fail(f"./sandbox check 1 with user namespaces refused does not say limits-only:\n{checked.stdout[-2000:]}")
        print("quick start without root: run and check 1 passed, with namespaces and limits-only")
    finally:
        if prefix:
            chown_tree(handout, 0)


def check_score(handout, lab, want_full):
    path = os.path.join(handout, "out", "check", lab, "results.json")
    try:
        with open(path, encoding="utf-8") as f:
            results = json.load(f)
    except (OSError, ValueError) as error:
        fail(f"{path}: {error}")
        return
    score, top = results["score"], results["max_score"]
    print(f"check of {lab} in the handout: {score}/{top} ({'correct submission' if want_full else 'starter'})")
    if top == 0:
        fail(f"the handout's check of {lab} has no public tests")
    elif want_full and score != top:
        lost = [f"{t['name']}: {t['output']}" for t in results["tests"] if t["status"] != "passed"]
        fail(f"a correct {lab} gets {score}/{top} in the handout: " + "; ".join(lost))
    elif not want_full and score >= top:
        fail(f"the starter of {lab} gets full marks in the handout's check")


def check_renderer_line(handout, output):
    """The check names the renderer it drew with beside RENDERER.txt's: on the machine that
    made the handout, the same one (so the file is read as handout.py writes it)."""
    with open(os.path.join(handout, "tests", "graded", "reference-images", "RENDERER.txt"), encoding="utf-8") as f:
        recorded = re.search(r"^GL_RENDERER\s+(.+)$", f.read(), re.M)
    lines = [line for line in output.splitlines() if line.startswith("renderer: ")]
    if not recorded or len(lines) != 1 or recorded.group(1).strip() not in lines[0] \
            or "as for the reference images" not in lines[0]:
        fail(f"./sandbox check in the handout does not name the renderer of RENDERER.txt "
             f"({recorded.group(1) if recorded else 'none recorded'}) as its own: {lines}")
    else:
        print(f"check in the handout: {lines[0]}")


def check_progress(handout):
    """./sandbox progress in the handout, lab 01 done and the rest untouched: it knows the
    starters (starters.sha256) and the student's C++ files (labs/student-files.txt)."""
    table = sandbox(handout, "progress").stdout
    rows = {line.split()[0]: line for line in table.splitlines() if re.match(r"\d\d_", line)}
    for lab, want in (("01_diffuse", "passed"), ("02_specular", "not started"), ("04_shading_frequency", "not started")):
        if want not in rows.get(lab, ""):
            fail(f"./sandbox progress in the handout: {lab} should be '{want}':\n{table}")
    if "labs/04_shading_frequency/vertex_normals.cpp" not in rows.get("04_shading_frequency", ""):
        fail(f"./sandbox progress in the handout does not name lab 04's C++ file:\n{table}")
    print("progress in the handout: 01 passed, the others not started")


def starter_then_correct(root, handout, lab, starters, solution_cpp):
    """The handout's check of `lab` fails with `starters` (root-relative files) put back, and
    passes with the lab's reference GLSL and its C++ files `solution_cpp` (of labs/solutions/)."""
    for rel in starters:
        shutil.copy(os.path.join(root, rel), os.path.join(handout, rel))
    sandbox(handout, "check", lab[:2])
    check_score(handout, lab, want_full=False)
    shutil.copytree(os.path.join(root, "shaders", "solutions", lab), os.path.join(handout, "shaders", lab),
                    dirs_exist_ok=True)
    for name in solution_cpp:
        shutil.copy(os.path.join(root, "labs", "solutions", lab, name), os.path.join(handout, "labs", lab))
    sandbox(handout, "check", lab[:2])
    check_score(handout, lab, want_full=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--root", required=True)
    parser.add_argument("--build", required=True)
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="sandbox-check-handout-")
    handout = os.path.join(work, "handout")
    try:
        made = subprocess.run([os.path.join(args.root, "sandbox"), "handout", handout], capture_output=True,
                              text=True, timeout=STEP_TIMEOUT_S, env=dict(os.environ, SANDBOX_BUILD_DIR=args.build))
        print(made.stdout.strip())
        if made.returncode != 0:
            fail(f"./sandbox handout exited {made.returncode}: {made.stderr.strip()}")
            return 1
        check_no_secrets(args.root, handout)

        ran = sandbox(handout, "run", "01_diffuse", "--headless")
        if ran.returncode == 0 and not os.path.isfile(os.path.join(handout, "out", "01_diffuse", "shaded.png")):
            fail("./sandbox run 01_diffuse in the handout wrote no out/01_diffuse/shaded.png")
        for lab in sorted(os.listdir(os.path.join(handout, "labs"))):
            if re.match(r"\d\d_", lab):
                sandbox(handout, "run", lab, "--headless")  # every lab runs, with its starters
        no_solution = sandbox(handout, "run", "01_diffuse", "--headless", "--solution", expect=2)
        if "not in this handout" not in no_solution.stderr:
            fail(f"--solution in the handout does not say the reference is not there: {no_solution.stderr.strip()}")
        grade = sandbox(handout, "grade", expect=2)
        if "no reference solutions" not in grade.stderr:
            fail(f"./sandbox grade in the handout does not say why it cannot: {grade.stderr.strip()}")

        sandbox(handout, "check", "1")
        check_score(handout, "01_diffuse", want_full=False)
        check_without_root(work, handout)
        shutil.copy(os.path.join(args.root, "shaders", "solutions", "01_diffuse", "diffuse.glsl"),
                    os.path.join(handout, "shaders", "01_diffuse", "diffuse.glsl"))
        correct = sandbox(handout, "check", "1")
        check_score(handout, "01_diffuse", want_full=True)
        check_renderer_line(handout, correct.stdout)
        check_progress(handout)

        # Lab 04 has the student's C++ too, which a handout's GL worker renders with: correct
        # work in every lab, then lab 04's starter files, fail; its correct files pass.
        shutil.copytree(os.path.join(args.root, "shaders", "solutions"), os.path.join(handout, "shaders"),
                        dirs_exist_ok=True)
        for lab in ("01_diffuse", "02_specular", "03_ambient"):
            sandbox(handout, "check", lab[:2])
            check_score(handout, lab, want_full=True)
        starter_then_correct(args.root, handout, "04_shading_frequency", ["shaders/04_shading_frequency/flat_shading.glsl"],
                             ["vertex_normals.cpp"])
        # Lab 05's C++ (barycentric.cpp), with its GLSL correct: the starter fails, the correct file passes.
        starter_then_correct(args.root, handout, "05_texture_mapping", [], ["barycentric.cpp"])
        # Lab 06 against the shipped reference images: its starter GLSL fails; correct GLSL (and
        # its C++ cube faces) passes.
        starter_then_correct(args.root, handout, "06_environment_mapping", ["shaders/06_environment_mapping/environment.glsl"],
                             ["cube_from_latlong.cpp"])
        # Lab 07: its views need the student's tangents too (the handout's worker renders with them).
        starter_then_correct(args.root, handout, "07_bump_mapping", ["shaders/07_bump_mapping/bump_mapping.glsl"],
                             ["tangents.cpp"])
        # Lab 08: its views use the student's light camera in a handout.
        starter_then_correct(args.root, handout, "08_shadow_mapping", ["shaders/08_shadow_mapping/shadow_mapping.glsl"],
                             ["light_camera.cpp"])
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"{len(failures)} failed" if failures else "handout checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
