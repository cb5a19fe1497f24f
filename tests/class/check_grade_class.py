#!/usr/bin/python3
"""ctest grade_class: ./sandbox grade-class (scripts/grade_class.py) on a small generated class.

    check_grade_class.py --grader build/bin/grader [--keep DIR]

bench/make_class.py writes 8 submissions of labs 1-2 (correct, a typical mistake, partial, a
shader that hangs, an attack, empty, one that does not compile, a correct zip) and a roster
with a student who handed nothing in, less one student (who is then "not on the roster").
grade-class grades them, -j 2, a short test time-out; then this checks, against what the
manifest says each submission is and not against the grader's own totals:
  - grades.csv has the columns documented, a row per student on the roster and one for the
    student not on it; the correct ones get the maximum, which is the sum of max_score in their
    results.json; the absent student 0 and "no submission"; the mistake, the hang, the attack and
    the one that does not compile less than the maximum; the empty one 0 with both files missing,
    the partial one no points for the lab it left out;
  - class.html is one page with an SVG histogram per lab, names the mistake's likely mistake
    (the "Likely mistake:" line of the mistake's failing test) and shows a Difference image
    copied into class/;
  - a second run skips every student and writes the same grades; a changed submission is
    regraded (and its new grade is in grades.csv), the others skipped;
  - Gradescope's export (a zip): a group submission counts for both its students;
  - bad arguments (no SUBMISSIONS, a roster without an id column, --labs 99, -j 0) exit 2
    with a message that names the argument;
  - two students whose ids are "alice" and "alice.staging" (once the name of alice's staging
    folder, which her grading deleted over the other's results): both get full marks and a
    report, twice; the second run, with -j far above the machine's cores, says it lowered it.
No timed assertion. Debian's python3 only.
"""
import argparse
import csv
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
GRADE_CLASS = os.path.join(ROOT, "scripts", "grade_class.py")
MAKE_CLASS = os.path.join(ROOT, "bench", "make_class.py")
LABS = "1,2"
LAB_COLUMNS = ["01_diffuse", "02_specular"]
COLUMNS = ["student_id", "name", "email", *LAB_COLUMNS, "total", "max_score", "status", "missing_files", "notes",
           "report"]
MISTAKE = "02_specular/no_exponent"  # its failures name their likely mistake
KINDS = ",".join([
    "correct@mirrored", f"mistake={MISTAKE}@flat", "partial@nested", "hang@mirrored",
    "malicious=01_diffuse/include_by_name@mirrored", "empty@zip-flat", "compile@zip-nested",
    "correct@zip-mirrored",
])
RUN_LIMIT_S = 1200  # only a hang of grade-class itself

failures = []


def fail(text):
    failures.append(text)
    print("FAIL " + text, flush=True)


def check(condition, text):
    if not condition:
        fail(text)
    return condition


def run(args, what):
    proc = subprocess.run([sys.executable, *args], capture_output=True, text=True, errors="replace",
                          timeout=RUN_LIMIT_S)
    print(f"--- {what}: exit {proc.returncode}\n{proc.stderr.strip()[-3000:]}", flush=True)
    return proc


def grade(grader, submissions, out, *extra):
    return run([GRADE_CLASS, "--root", ROOT, "--grader", grader, submissions, "--out", out, "--labs", LABS,
                "-j", "2", "--test-timeout", "3", *extra], f"grade-class {os.path.basename(submissions)}")


def read_grades(out):
    with open(os.path.join(out, "grades.csv"), encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], {r[0]: dict(zip(rows[0], r)) for r in rows[1:]}


def results_max(out, row):
    """The sum of max_score in the student's own results.json."""
    with open(os.path.join(out, row["report"].replace("report.html", "results.json")), encoding="utf-8") as f:
        return sum(t["max_score"] for t in json.load(f)["tests"])


def num(text):
    return float(text) if text != "" else None


def check_class(grader, work):
    klass, out = os.path.join(work, "class"), os.path.join(work, "graded")
    made = run([MAKE_CLASS, klass, "8", "--labs", LABS, "--kinds", KINDS, "--absent", "1", "--graded-into", out],
               "make_class")
    if not check(made.returncode == 0, f"make_class failed: {made.stderr.strip()}"):
        return
    with open(os.path.join(klass, "manifest.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    by_kind = {}
    for s in manifest["submissions"]:
        by_kind.setdefault(s["kind"], []).append(s)
    # The last correct one is left off the roster: graded all the same, "not on the roster".
    stranger = by_kind["correct"][-1]["students"][0]
    roster = os.path.join(work, "roster.csv")
    with open(os.path.join(klass, "roster.csv"), encoding="utf-8") as f:
        lines = [line for line in f if not line.startswith(stranger + ",")]
    with open(roster, "w", encoding="utf-8") as f:
        f.writelines(lines)

    first = grade(grader, os.path.join(klass, "submissions"), out, "--roster", roster)
    check(first.returncode == 0, f"grade-class exited {first.returncode}")
    header, rows = read_grades(out)
    check(header == COLUMNS, f"grades.csv's columns are {header}, not {COLUMNS}")
    expected_ids = {s["students"][0] for s in manifest["submissions"]} | set(manifest["absent"])
    check(set(rows) == expected_ids, f"grades.csv has rows {sorted(rows)}, not {sorted(expected_ids)}")
    if set(rows) != expected_ids:
        return

    def row_of(kind, index=0):
        return rows[by_kind[kind][index]["students"][0]]

    top = None
    for i, _ in enumerate(by_kind["correct"]):
        r = row_of("correct", i)
        if check(r["report"], f"{r['student_id']} (correct) has no report: {r['status']}"):
            top = results_max(out, r)
            check(num(r["total"]) == top == num(r["max_score"]),
                  f"{r['student_id']} (correct, {by_kind['correct'][i]['format']}) got {r['total']} of "
                  f"{r['max_score']}, its results.json's max_score add up to {top}")
    check(rows[stranger]["status"] == "not on the roster",
          f"{stranger}, left off the roster, has status {rows[stranger]['status']!r}")
    absent = rows[manifest["absent"][0]]
    check(absent["status"] == "no submission" and num(absent["total"]) == 0 and
          all(num(absent[c]) == 0 for c in LAB_COLUMNS) and num(absent["max_score"]) == top,
          f"the student with no submission has {absent}")
    for kind in ("mistake", "hang", "malicious", "compile"):
        r = row_of(kind)
        check(r["status"] == "graded" and num(r["total"]) is not None and num(r["total"]) < num(r["max_score"]),
              f"{kind} {r['student_id']}: {r['total']} of {r['max_score']}, {r['status']!r}: expected graded, "
              "less than the maximum")
    hang = row_of("hang")
    with open(os.path.join(out, hang["report"].replace("report.html", "results.json")), encoding="utf-8") as f:
        outputs = [t["output"] for t in json.load(f)["tests"]]
    check(any("timed out" in o for o in outputs), "the hanging submission's results say no test timed out")
    mark = by_kind["malicious"][0].get("mark")
    check(not mark or not os.path.exists(mark), f"the attack left {mark}")
    empty = row_of("empty")
    check(num(empty["total"]) == 0 and empty["missing_files"] == "2", f"the empty submission: {empty}")
    partial, left_out = row_of("partial"), by_kind["partial"][0]["left_out_labs"]
    check(all(num(partial[LAB_COLUMNS[lab - 1]]) == 0 for lab in left_out) and partial["missing_files"] == str(
        len(left_out)), f"the partial submission (labs {left_out} left out): {partial}")

    # class.html: the mistake's likely mistake, a histogram per lab, a Difference image.
    with open(os.path.join(out, row_of("mistake")["report"].replace("report.html", "results.json")),
              encoding="utf-8") as f:
        mistaken = json.load(f)
    likely = {line.split("Likely mistake:", 1)[1].strip() for t in mistaken["tests"] if t["status"] == "failed"
              for line in t["output"].split("\n") if line.strip().startswith("Likely mistake:")}
    with open(os.path.join(out, "class.html"), encoding="utf-8") as f:
        page = f.read()
    check(likely, f"the mistake {MISTAKE}'s results name no likely mistake (its failing tests' outputs: "
                  f"{[t['output'] for t in mistaken['tests'] if t['status'] == 'failed']})")
    check(any(html.escape(text, quote=True) in page for text in likely),
          f"class.html does not name the likely mistake of {MISTAKE}: {sorted(likely)}")
    check(page.count("<svg") >= len(LAB_COLUMNS), "class.html has no SVG histogram per lab")
    images = re.findall(r'<img src="(class/[^"]+)"', page)
    check(images and all(os.path.isfile(os.path.join(out, i)) for i in images),
          f"class.html shows no Difference image from class/ ({images})")
    check("What to re-teach" in page, "class.html has no 'What to re-teach'")

    # A second run skips every student; a changed submission is regraded.
    before = open(os.path.join(out, "grades.csv"), encoding="utf-8").read()
    second = grade(grader, os.path.join(klass, "submissions"), out, "--roster", roster)
    n = len(manifest["submissions"])
    check(f"{n} graded ({n} unchanged since the last run, skipped)" in second.stderr,
          f"the second run did not skip all {n} submissions")
    check(open(os.path.join(out, "grades.csv"), encoding="utf-8").read() == before,
          "the second run wrote other grades")
    mistake = by_kind["mistake"][0]
    shutil.copyfile(os.path.join(ROOT, "shaders", "solutions", "02_specular", "specular.glsl"),
                    os.path.join(klass, "submissions", mistake["submission"], "specular.glsl"))
    third = grade(grader, os.path.join(klass, "submissions"), out, "--roster", roster)
    check(f"{n} graded ({n - 1} unchanged since the last run, skipped)" in third.stderr,
          "the third run, after one submission changed, did not regrade exactly that one")
    _, rows = read_grades(out)
    fixed = rows[mistake["students"][0]]
    check(num(fixed["total"]) == num(fixed["max_score"]), f"the corrected submission got {fixed['total']}")


def check_gradescope(grader, work):
    klass, out = os.path.join(work, "gs"), os.path.join(work, "gs-graded")
    made = run([MAKE_CLASS, klass, "2", "--labs", "1", "--gradescope", "--kinds",
                "correct,mistake=01_diffuse/no_cosine", "--absent", "1"], "make_class --gradescope")
    if not check(made.returncode == 0, f"make_class --gradescope failed: {made.stderr.strip()}"):
        return
    with open(os.path.join(klass, "manifest.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    export = os.path.join(klass, "submissions")
    archive = os.path.join(work, "export.zip")
    with zipfile.ZipFile(archive, "w") as z:
        for top, _, names in os.walk(export):
            for name in names:
                z.write(os.path.join(top, name), os.path.relpath(os.path.join(top, name), export))
    proc = run([GRADE_CLASS, "--root", ROOT, "--grader", grader, archive, "--out", out, "--labs", "1", "-j", "2",
                "--roster", os.path.join(klass, "roster.csv")], "grade-class of Gradescope's export")
    check(proc.returncode == 0, f"grade-class of Gradescope's export exited {proc.returncode}")
    _, rows = read_grades(out)
    group, single = manifest["submissions"]
    check(len(group["students"]) == 2, f"make_class wrote no group submission: {group}")
    for sid in group["students"]:
        r = rows.get(sid, {})
        check(r.get("status") == "graded" and r.get("total") and num(r["total"]) == num(r["max_score"]),
              f"{sid}, of the group submission (correct), has {r}")
    r = rows.get(single["students"][0], {})
    check(r.get("status") == "graded" and r.get("total") and num(r["total"]) < num(r["max_score"]),
          f"{single['students'][0]} (a mistake) has {r}")
    r = rows.get(manifest["absent"][0], {})
    check(r.get("status") == "no submission", f"{manifest['absent'][0]} (absent) has {r}")


def check_bad_arguments(grader, work):
    folder = os.path.join(work, "one")
    os.makedirs(os.path.join(folder, "alice"), exist_ok=True)
    bad_roster = os.path.join(work, "bad-roster.csv")
    with open(bad_roster, "w", encoding="utf-8") as f:
        f.write("Nickname,Colour\nal,red\n")
    base = [GRADE_CLASS, "--root", ROOT, "--grader", grader, "--out", os.path.join(work, "bad-out")]
    for args, says in (([os.path.join(work, "nowhere")], "SUBMISSIONS"),
                       ([folder, "--roster", bad_roster], "bad-roster.csv"),
                       ([folder, "--roster", bad_roster], "'Nickname'"),
                       ([folder, "--labs", "99"], "--labs 99"),
                       ([folder, "-j", "0"], "-j 0")):
        proc = run(base + args, " ".join(args[1:]) or args[0])
        check(proc.returncode == 2 and says in proc.stderr,
              f"grade-class {' '.join(args)}: exit {proc.returncode}, expected 2 and a message with {says!r}: "
              f"{proc.stderr.strip()}")


def check_staging_collision(grader, work):
    klass, out = os.path.join(work, "collide"), os.path.join(work, "collide-graded")
    ids = ["alice", "alice.staging"]
    for sid in ids:
        folder = os.path.join(klass, sid, "shaders", "01_diffuse")
        os.makedirs(folder, exist_ok=True)
        shutil.copyfile(os.path.join(ROOT, "shaders", "solutions", "01_diffuse", "diffuse.glsl"),
                        os.path.join(folder, "diffuse.glsl"))
    base = [GRADE_CLASS, "--root", ROOT, "--grader", grader, klass, "--out", out, "--labs", "1",
            "--test-timeout", "3"]
    for attempt, jobs in (("first", "2"), ("second", "100000")):
        proc = run(base + ["-j", jobs], f"grade-class of {ids} ({attempt} run, -j {jobs})")
        check(proc.returncode == 0, f"grade-class of {ids} ({attempt} run) exited {proc.returncode}")
        _, rows = read_grades(out)
        for sid in ids:
            r = rows.get(sid, {})
            ok = r.get("status") == "graded" and r.get("report") and \
                os.path.isfile(os.path.join(out, r["report"])) and num(r["total"]) == num(r["max_score"]) > 0
            check(ok, f"{sid} (correct, beside {[i for i in ids if i != sid][0]}), {attempt} run: {r}")
        if attempt == "second":
            check("2 graded (2 unchanged since the last run, skipped)" in proc.stderr,
                  "the second run did not skip both students: one's grading reached the other's folder")
            check(re.search(r"-j 100000 lowered to \d+: this machine has \d+ cores", proc.stderr),
                  "-j 100000 was not lowered to the machine's cores, or not said on stderr")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--grader", required=True)
    parser.add_argument("--keep", help="work in this folder and keep it")
    a = parser.parse_args()
    # A folder the jails' users may pass through, as any folder of a grading machine.
    work = os.path.abspath(a.keep) if a.keep else tempfile.mkdtemp(prefix="sandbox-grade-class-", dir="/tmp")
    os.makedirs(work, exist_ok=True)
    os.chmod(work, 0o755)
    try:
        check_bad_arguments(a.grader, work)
        check_staging_collision(a.grader, work)
        check_class(a.grader, work)
        check_gradescope(a.grader, work)
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)
    if failures:
        print(f"\n{len(failures)} failures:\n" + "\n".join(failures))
        return 1
    print("grade-class: every check passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
