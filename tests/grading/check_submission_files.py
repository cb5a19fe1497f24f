#!/usr/bin/env python3
"""scripts/submission_files.py on what students really hand in: flat files, a copy of the
repository (with the instructor's solutions folder in it too), a zip, and hostile input: links,
huge files, a zip with "../" names, a broken zip. Every student file must land at its
repository path with the bytes the student wrote, and nothing outside DEST may be written.

    check_submission_files.py --root REPO
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import zipfile

failures = []


def fail(text):
    failures.append(text)
    print(f"FAIL: {text}")


def collect(root, source, dest, labs="1,2,4"):
    done = subprocess.run([sys.executable, os.path.join(root, "scripts", "submission_files.py"), "--root", root,
                           "--labs", labs, source, dest], capture_output=True, text=True, timeout=60)
    if done.returncode != 0:
        fail(f"submission_files.py {source} exited {done.returncode}: {done.stderr.strip()}")
        return {"found": {}, "missing": [], "notes": []}
    return json.loads(done.stdout)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


LAB_FILES = ["shaders/01_diffuse/diffuse.glsl", "shaders/02_specular/specular.glsl",
             "labs/04_shading_frequency/vertex_normals.cpp", "shaders/04_shading_frequency/flat_shading.glsl",
             "shaders/04_shading_frequency/gouraud_shading.glsl", "shaders/04_shading_frequency/phong_shading.glsl"]


def check_flat_and_mirrored(root, work):
    flat = os.path.join(work, "flat")
    for f in LAB_FILES[:3]:
        write(os.path.join(flat, os.path.basename(f)), f"// the student's {f}\n")
    got = collect(root, flat, os.path.join(work, "flat-out"))
    for f in LAB_FILES[:3]:
        if got["found"].get(f) != os.path.basename(f):
            fail(f"flat upload: {f} not found from its file name: {got}")
        elif read(os.path.join(work, "flat-out", f)) != f"// the student's {f}\n":
            fail(f"flat upload: {f} does not hold the student's bytes")
    if sorted(got["missing"]) != sorted(LAB_FILES[3:]):
        fail(f"flat upload: missing should be exactly {LAB_FILES[3:]}, got {got['missing']}")

    # A whole repository copy, one folder down, with solutions/ beside the student's files.
    repo = os.path.join(work, "mirror", "my-repo")
    for f in LAB_FILES:
        write(os.path.join(repo, f), f"// mine: {f}\n")
        top, rest = f.split("/", 1)
        write(os.path.join(repo, top, "solutions", rest), "// not mine\n")
    got = collect(root, os.path.join(work, "mirror"), os.path.join(work, "mirror-out"))
    for f in LAB_FILES:
        if read(os.path.join(work, "mirror-out", f)) != f"// mine: {f}\n":
            fail(f"mirrored upload: {f} was taken from {got['found'].get(f)}, not the student's own")
    if got["missing"]:
        fail(f"mirrored upload: nothing is missing, got {got['missing']}")
    print("flat and mirrored uploads: every file at its repository path, the student's own bytes")


def check_hostile(root, work):
    hostile = os.path.join(work, "hostile")
    os.makedirs(hostile)
    os.symlink(os.path.join(root, "shaders", "solutions", "01_diffuse", "diffuse.glsl"),
               os.path.join(hostile, "diffuse.glsl"))
    with open(os.path.join(hostile, "specular.glsl"), "wb") as f:
        f.truncate(4 << 20)  # 4 MiB: no student file is that large
    got = collect(root, hostile, os.path.join(work, "hostile-out"))
    if "shaders/01_diffuse/diffuse.glsl" in got["found"]:
        fail("a link to the reference solution was followed")
    if "shaders/02_specular/specular.glsl" in got["found"]:
        fail("a 4 MiB file was taken as a student file")
    if not any("link" in n for n in got["notes"]) or not any("kB" in n for n in got["notes"]):
        fail(f"the notes should say why the link and the huge file were ignored: {got['notes']}")

    archive = os.path.join(work, "escape.zip")
    with zipfile.ZipFile(archive, "w") as z:
        z.writestr("../../escaped/diffuse.glsl", "// from a zip\n")
        z.writestr("/abs/specular.glsl", "// absolute\n")
    dest = os.path.join(work, "zip-out")
    got = collect(root, archive, dest)
    if read(os.path.join(dest, "shaders/01_diffuse/diffuse.glsl")) != "// from a zip\n":
        fail(f"a zip member is found by its name whatever its folders: {got}")
    written = {os.path.relpath(os.path.join(d, n), work) for d, _, names in os.walk(work) for n in names}
    if any(p.startswith("escaped") or p.startswith("abs") for p in written) or os.path.exists("/abs/specular.glsl"):
        fail("a zip's '../' or absolute name wrote outside DEST")

    broken = os.path.join(work, "broken.zip")
    with open(broken, "wb") as f:
        f.write(b"PK\x03\x04 not really a zip")
    got = collect(root, broken, os.path.join(work, "broken-out"))
    if sorted(got["missing"]) != sorted(LAB_FILES) or not got["notes"]:
        fail(f"a broken zip: every file missing, and a note that says so: {got}")
    print("hostile uploads: links and huge files ignored with a note, zip names cannot escape, a broken zip is a note")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--root", required=True)
    a = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="sandbox-submission-files-") as work:
        check_flat_and_mirrored(a.root, work)
        check_hostile(a.root, work)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
