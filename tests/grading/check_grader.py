#!/usr/bin/python3
"""Proves the grader can fail: the reference solutions get full marks, the unmodified
starters do not, and every typical mistake in tests/mistakes/ loses the points of the test it
names, with a message that names the mistake. Also checks results.json against Gradescope's
schema, that report.html shows the images it names, and that its function tests' plots are
well-formed SVG with numbers for coordinates, open on a failing test and folded on a passing one.

A mistake is a file tests/mistakes/NN_lab/<name>.patch (tests/mistakes/README.md): a header
that says what the grader must say about it, then a unified diff from the reference solution
to the mistaken student file. It is graded as one wrong file of a whole submission
(mistakes.py writes it): every student file from the reference solutions, the diff applied over
them, so only the mistake costs points. The header:
    test: Lab01.NoLightFromBehind
    message: max(0, n·l)
(one or more test/message pairs; every named test must fail and its output contain the text).
Optional lines:
    passes: Lab04.RandomMeshes      that test must still pass (a crash or a hang in one test
                                    must not cost the others)
    args: --test-timeout 10         more arguments for the grader (a hang must not take 30 s)
    other_labs: full marks          grade every lab, not only the mistake's: every other lab
                                    must get full marks (a mistake costs points once, in its lab)
    remove: shaders/01_diffuse/diffuse.glsl
                                    leave this file out of the submission (a missing file)
A .patch that does not apply fails the check, naming the file and the hunk.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from xml.etree import ElementTree

import jsonschema

import mistakes

HERE = os.path.dirname(os.path.abspath(__file__))
failures = []


def fail(text):
    failures.append(text)
    print("FAIL " + text)


def grade(grader, out, *args):
    cmd = [grader, "--out", out, *args]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if proc.returncode != 0:
        fail(f"{' '.join(cmd)} exited {proc.returncode}: {proc.stderr.strip()}")
        return None
    with open(os.path.join(out, "results.json"), encoding="utf-8") as f:
        results = json.load(f)
    with open(os.path.join(HERE, "gradescope_results.schema.json"), encoding="utf-8") as f:
        schema = json.load(f)
    try:
        jsonschema.validate(results, schema)
    except jsonschema.ValidationError as e:
        fail(f"{out}/results.json does not match Gradescope's schema: {e.message}")
    check_report(out)
    return results


def check_report(out):
    for name in ("junit.xml", "report.html"):
        if not os.path.isfile(os.path.join(out, name)):
            fail(f"{out}/{name} was not written")
    with open(os.path.join(out, "report.html"), encoding="utf-8") as f:
        html = f.read()
    for src in re.findall(r'<img src="([^"]+)"', html):
        if not os.path.isfile(os.path.join(out, src)):
            fail(f"report.html shows {src}, which does not exist")
    check_plots(out, html)


PLACES = ("cx", "cy", "x", "y", "x1", "x2", "y1", "y2", "d")


def check_plots(out, html):
    """Every function plot of report.html is well-formed SVG whose coordinates are numbers (a
    student's NaN or Inf must never reach them)."""
    for svg in re.findall(r"<svg .*?</svg>", html, re.S):
        try:
            root = ElementTree.fromstring(svg)
        except ElementTree.ParseError as e:
            fail(f"{out}/report.html: a plot is not well-formed SVG ({e}): {svg[:200]}")
            continue
        for element in root.iter():
            for name in PLACES:
                value = element.get(name)
                if value is not None and re.search(r"nan|inf", value, re.I):
                    fail(f"{out}/report.html: a plot's {name}=\"{value}\" is not a number")


def plots_by_test(html):
    """(passed, open plots, folded plots) of each test block of report.html."""
    blocks = re.findall(r'<div class="test( failed)?">(.*?)\n</div>\n(?=<div class="test|<h2>|</body>)', html, re.S)
    for failed, body in blocks:
        folded = len(re.findall(r"<details>.*?<svg ", body, re.S))
        yield not failed, body.count("<svg ") - folded, folded


def by_lab(results):
    labs = {}
    for t in results["tests"]:
        lab = t["tags"][0]
        score, top = labs.get(lab, (0, 0))
        labs[lab] = (score + t["score"], top + t["max_score"])
    return labs


def test_key(name):
    """"Lab04.RandomMeshes" and results.json's number "4.RandomMeshes" -> (4, "RandomMeshes")."""
    lab, _, test = name.partition(".")
    return int(lab.removeprefix("Lab")), test


def check_mistake(mistake, results):
    where = mistake.full_name
    tests = {test_key(t["number"]): t for t in results["tests"]}
    for test, message in mistake.expectations:
        t = tests.get(test_key(test))
        if t is None:
            fail(f"{where}: its .patch names {test}, which the grader does not have")
        elif t["status"] == "passed":
            fail(f"{where}: {test} passed, but it must catch this mistake")
        elif message not in t["output"]:
            fail(f"{where}: {test} failed, but its message does not say '{message}': {t['output']}")
        else:
            print(f"caught {where} by {test}")
    for test in mistake.passes:
        t = tests.get(test_key(test))
        if t is None:
            fail(f"{where}: its .patch names {test}, which the grader does not have")
        elif t["status"] != "passed":
            fail(f"{where}: {test} must still pass with this mistake: {t['output']}")
        else:
            print(f"{where}: {test} still passes")


def check_mistake_patch(args, mistake, work):
    where, lab = mistake.full_name, mistake.lab
    submission = os.path.join(work, "submission")
    try:
        mistakes.materialise(args.root, mistake, submission)
    except mistakes.PatchError as e:
        fail(str(e))
        return
    results = grade(args.grader, os.path.join(work, "grade"), "--submission", submission,
                    *mistake.grader_args())
    if not results:
        return
    check_mistake(mistake, results)
    if not mistake.other_labs:
        return
    labs = by_lab(results)
    for other, (score, top) in sorted(labs.items()):
        if other != lab and score != top:
            fail(f"{where}: with it, {other} gets {score}/{top} instead of full marks")
    others = [other for other in labs if other != lab]
    print(f"{where}: every other lab at full marks ({', '.join(sorted(others)) or 'none graded'})")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--grader", required=True)
    parser.add_argument("--root", required=True)
    parser.add_argument("--lab", type=int, action="append", default=[],
                        help="check only this lab (repeatable): its solution, starter and mistakes")
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="sandbox-check-grader-")
    only = [arg for lab in args.lab for arg in ("--lab", str(lab))]

    solution = grade(args.grader, os.path.join(work, "solution"), "--solution", *only)
    if solution:
        images = 0
        for lab, (score, top) in sorted(by_lab(solution).items()):
            print(f"solution {lab}: {score}/{top}")
            if score != top:
                lost = [t for t in solution["tests"] if t["tags"][0] == lab and t["status"] != "passed"]
                fail(f"the reference solution of {lab} loses points: " +
                     "; ".join(f"{t['name']}: {t['output']}" for t in lost))
        with open(os.path.join(work, "solution", "report.html"), encoding="utf-8") as f:
            images = f.read().count("<figure>")
        if images == 0:
            fail("report.html of the solutions shows no Expected | Yours | Difference images")
        with open(os.path.join(work, "solution", "report.html"), encoding="utf-8") as f:
            plots = list(plots_by_test(f.read()))
        if not any(folded for _, _, folded in plots):
            fail("report.html of the solutions shows no function test's plot (folded away, as it passed)")
        if any(shown for _, shown, _ in plots):
            fail("report.html of the solutions shows a plot open: a passing test's plot is folded away")

    starter = grade(args.grader, os.path.join(work, "starter"), *only)
    if starter:
        for lab, (score, top) in sorted(by_lab(starter).items()):
            print(f"starter {lab}: {score}/{top}")
            if score >= top:
                fail(f"the unmodified starter of {lab} gets full marks")
        with open(os.path.join(work, "starter", "report.html"), encoding="utf-8") as f:
            plots = list(plots_by_test(f.read()))
        if not any(shown and not passed for passed, shown, _ in plots):
            fail("report.html of the starters shows no failing function test's plot open")

    for stray in mistakes.strays(args.root):
        fail(f"tests/mistakes/{stray}: a mistake is tests/mistakes/NN_lab/<name>.patch")
    for path in mistakes.patch_files(args.root):
        try:
            mistake = mistakes.parse(path)
        except mistakes.PatchError as e:
            fail(str(e))
            continue
        if args.lab and mistake.lab_number not in args.lab:
            continue
        check_mistake_patch(args, mistake, os.path.join(work, mistake.lab, mistake.name))

    if failures:
        print(f"{len(failures)} failed; the grader's outputs are kept in {work}")
        return 1
    shutil.rmtree(work, ignore_errors=True)
    print("grader checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
