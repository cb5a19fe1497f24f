#!/usr/bin/python3
"""Proves the mistakes of tests/mistakes/ can fail, without GL or a build (ctest "mistakes"):
every .patch applies to the reference solutions and changes its file, its header names tests
as LabNN.Name of its own lab, each test: with a message:; a patch whose context or removed
line no longer matches the reference, or that changes nothing, is refused with a message that
names the .patch file, the file and the hunk; `./sandbox mistake` writes a submission into a
new folder and refuses a folder that is not empty, an unknown name and missing arguments.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

import mistakes

failures = []


def fail(text):
    failures.append(text)
    print("FAIL " + text)


def check_header(mistake):
    where = mistake.full_name
    if not mistake.expectations:
        fail(f"{where}: its header has no test: with a message:")
    entries = list(mistake.entries())
    for k, (key, value) in enumerate(entries):
        if key in ("test", "passes"):
            m = re.fullmatch(r"Lab(\d\d)\.[A-Za-z][A-Za-z0-9_]*", value)
            if not m:
                fail(f"{where}: '{key}: {value}' is not a test's name LabNN.Name")
            elif int(m[1]) != mistake.lab_number:
                fail(f"{where}: '{key}: {value}' is a test of another lab than {mistake.lab}")
        if key == "test" and (k + 1 == len(entries) or entries[k + 1][0] != "message"):
            fail(f"{where}: 'test: {value}' has no message: line after it")


def check_every_patch(root, work):
    for stray in mistakes.strays(root):
        fail(f"tests/mistakes/{stray}: a mistake is tests/mistakes/NN_lab/<name>.patch")
    students = mistakes.student_files(root)
    count = 0
    for path in mistakes.patch_files(root):
        try:
            mistake = mistakes.parse(path)
            check_header(mistake)
            into = os.path.join(work, "every", mistake.lab, mistake.name)
            changed, removed = mistakes.materialise(root, mistake, into)
        except mistakes.PatchError as e:
            fail(str(e))
            continue
        for relative in changed:
            with open(students[relative], "rb") as a, open(os.path.join(into, relative), "rb") as b:
                if a.read() == b.read():
                    fail(f"{mistake.full_name}: {relative} is the reference solution's")
        for relative in removed:
            if os.path.exists(os.path.join(into, relative)):
                fail(f"{mistake.full_name}: remove: {relative} is still in the submission")
        count += 1
    print(f"{count} mistakes apply and change a student file")
    return count


def refused(root, work, what, example, text, *expected):
    """A copy of the mistake `example` with the text `text` must be refused, its message
    naming the copy and each of `expected`."""
    copy = os.path.join(work, "refused", what, example.lab, example.name + ".patch")
    os.makedirs(os.path.dirname(copy))
    with open(copy, "w", encoding="utf-8") as f:
        f.write(text)
    try:
        mistakes.materialise(root, mistakes.parse(copy), os.path.join(work, "refused", what, "out"))
    except mistakes.PatchError as e:
        missing = [x for x in (copy, *expected) if x not in str(e)]
        if missing:
            fail(f"{what}: refused, but its message does not say {missing}: {e}")
        else:
            print(f"refused {what}: {e}")
        return
    fail(f"{what}: the patch was applied")


def corrupted(example, tag):
    """(the text of example's .patch with the first `tag` line of a hunk changed, its file
    diff, the hunk), or None if it has no such line."""
    with open(example.path, encoding="utf-8") as f:
        lines = f.read().splitlines(keepends=True)
    for diff in example.diffs:
        for hunk in diff.hunks:
            k = hunk.line  # the line after its @@ line
            while k < len(lines) and lines[k][:1] in (" ", "-", "+") and \
                    not lines[k].startswith(("--- a/", "@@")):
                if lines[k].startswith(tag) and lines[k][1:].strip():
                    text = "".join(lines[:k] + [tag + "CHANGED " + lines[k][1:]] + lines[k + 1:])
                    return text, diff, hunk
                k += 1
    return None


def check_refused(root, work, candidates):
    """Patches whose context or removed line is not the reference's, or that change nothing."""
    for tag, what in ((" ", "a changed context line"), ("-", "a changed removed line")):
        found = next(((m, c) for m in candidates if (c := corrupted(m, tag))), None)
        if not found:
            fail(f"no mistake has a hunk with {what[2:]}")
            continue
        example, (text, diff, hunk) = found
        refused(root, work, what, example, text, diff.path, f":{hunk.line}:", hunk.text)
    example = candidates[0]
    with open(mistakes.student_files(root)[example.diffs[0].path], encoding="utf-8") as f:
        first = f.readline()
    same = "".join(line + "\n" for line in example.header) + "".join(
        f"{line}\n" for line in (f"--- a/{example.diffs[0].path}", f"+++ b/{example.diffs[0].path}",
                                 "@@ -1 +1 @@")) + f"-{first}+{first}"
    refused(root, work, "a diff that changes nothing", example, same, example.diffs[0].path,
            "changes nothing")


def sandbox(root, *args):
    return subprocess.run([os.path.join(root, "sandbox"), "mistake", *args],
                          capture_output=True, text=True, timeout=60)


def check_driver(root, work, example, count):
    into = os.path.join(work, "driver", "submission")
    bare = [m.name for m in mistakes.list_mistakes(root)]
    name = example.name if bare.count(example.name) == 1 else example.full_name
    proc = sandbox(root, name, into)
    wrote = os.path.join(work, "every", example.lab, example.name)
    if proc.returncode != 0:
        fail(f"./sandbox mistake {name} DIR exited {proc.returncode}: {proc.stderr}")
    elif shlex.join(["./sandbox", "grade", "--submission", into, *example.grader_args()]) \
            not in proc.stdout:
        fail(f"./sandbox mistake {name} DIR does not print the command to grade it: {proc.stdout}")
    else:
        for relative in set(mistakes.student_files(root)) - set(example.remove):
            with open(os.path.join(wrote, relative), "rb") as a, open(os.path.join(into, relative), "rb") as b:
                if a.read() != b.read():
                    fail(f"./sandbox mistake {name} DIR wrote another {relative} than mistakes.py")
        print(f"./sandbox mistake {name} DIR: {proc.stdout.strip()}")
    listed = sandbox(root, "--list")
    if listed.returncode != 0 or len(listed.stdout.splitlines()) != count:
        fail(f"./sandbox mistake --list exited {listed.returncode} with "
             f"{len(listed.stdout.splitlines())} lines, not {count}: {listed.stderr}")
    ambiguous = sorted({n for n in bare if bare.count(n) > 1})
    refusals = [((name, into), "not an empty folder"),
                (("no_such_mistake", os.path.join(work, "driver", "unknown")), "unknown mistake"),
                ((name[:-1], os.path.join(work, "driver", "close")), example.full_name),
                ((), "usage"), ((name,), "usage")]
    if ambiguous:
        refusals.append(((ambiguous[0], os.path.join(work, "driver", "ambiguous")), "several labs"))
    for args, says in refusals:
        proc = sandbox(root, *args)
        if proc.returncode != 2 or says not in proc.stderr:
            fail(f"./sandbox mistake {' '.join(args)} exited {proc.returncode}, not 2 saying "
                 f"'{says}': {proc.stderr}")
        else:
            print(f"./sandbox mistake {' '.join(args)}: refused: {proc.stderr.splitlines()[0]}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--root", required=True)
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="sandbox-check-mistakes-")
    try:
        count = check_every_patch(args.root, work)
        with_diff = [m for m in mistakes.list_mistakes(args.root) if m.diffs]
        if not with_diff:
            fail("no mistake has a diff")
        else:
            check_refused(args.root, work, with_diff)
            check_driver(args.root, work, with_diff[0], count)
    finally:
        shutil.rmtree(work)
    print(f"{len(failures)} failed" if failures else "mistake checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
