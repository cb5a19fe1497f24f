#!/usr/bin/python3
"""Proves the grader can fail: the reference solutions get full marks, the unmodified
starters do not, and every typical mistake in tests/mistakes/ loses the points of the test it
names, with a message that names the mistake. Also checks results.json against Gradescope's
schema and that report.html shows the images it names.

A mistake is a folder tests/mistakes/NN_lab/<name>/ that mirrors the repository (its
shaders/NN_lab/... or labs/NN_lab/... files replace the student's) and holds expect.txt:
    test: Lab01.NoLightFromBehind
    message: max(0, n·l)
(one or more test/message pairs; every named test must fail and its output contain the text).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

import jsonschema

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


def by_lab(results):
    labs = {}
    for t in results["tests"]:
        lab = t["tags"][0]
        score, top = labs.get(lab, (0, 0))
        labs[lab] = (score + t["score"], top + t["max_score"])
    return labs


def read_expectations(path):
    pairs, test = [], None
    with open(path, encoding="utf-8") as f:
        for line in f:
            key, _, value = line.strip().partition(":")
            if key == "test":
                test = value.strip()
            elif key == "message" and test:
                pairs.append((test, value.strip()))
    return pairs


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--grader", required=True)
    parser.add_argument("--root", required=True)
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="sandbox-check-grader-")

    solution = grade(args.grader, os.path.join(work, "solution"), "--solution")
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

    starter = grade(args.grader, os.path.join(work, "starter"))
    if starter:
        for lab, (score, top) in sorted(by_lab(starter).items()):
            print(f"starter {lab}: {score}/{top}")
            if score >= top:
                fail(f"the unmodified starter of {lab} gets full marks")

    mistakes_root = os.path.join(args.root, "tests", "mistakes")
    for lab in sorted(os.listdir(mistakes_root)) if os.path.isdir(mistakes_root) else []:
        for name in sorted(os.listdir(os.path.join(mistakes_root, lab))):
            folder = os.path.join(mistakes_root, lab, name)
            expect = os.path.join(folder, "expect.txt")
            if not os.path.isfile(expect):
                fail(f"{folder}: no expect.txt")
                continue
            results = grade(args.grader, os.path.join(work, "mistakes", lab, name), "--submission", folder,
                            "--lab", str(int(lab[:2])))
            if not results:
                continue
            tests = {t["number"].split(".", 1)[1]: t for t in results["tests"]}
            for test, message in read_expectations(expect):
                t = tests.get(test.split(".", 1)[1])
                if t is None:
                    fail(f"{lab}/{name}: expect.txt names {test}, which the grader does not have")
                elif t["status"] == "passed":
                    fail(f"{lab}/{name}: {test} passed, but it must catch this mistake")
                elif message not in t["output"]:
                    fail(f"{lab}/{name}: {test} failed, but its message does not say '{message}': {t['output']}")
                else:
                    print(f"caught {lab}/{name} by {test}")

    print(f"{len(failures)} failed" if failures else "grader checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
