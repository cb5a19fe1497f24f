#!/usr/bin/env python3
"""Finds a student's files wherever they put them and lays them out as the repository does.

    submission_files.py --root REPO [--labs 1,2] SOURCE DEST

SOURCE is what a platform or a student handed in: a folder or a .zip, holding the student
files flat (diffuse.glsl, vertex_normals.cpp, ...) or in a folder that mirrors the repository,
at any depth. Each student file of the labs asked for (all graded labs by default) is copied
to DEST at its repository path (shaders/01_diffuse/diffuse.glsl), which is the layout
`grader --submission DEST` reads. Prints a JSON summary: {"found": {path: where it came from},
"missing": [path], "notes": [sentence]}.

Hostile input is expected: links are not followed, files over MAX_FILE_BYTES are ignored, the
walk stops after MAX_ENTRIES entries, and a zip is read member by member (never extracted), so
neither a zip bomb nor a "../" name can write outside DEST. Exit 0 whatever SOURCE holds;
2 for bad arguments.
"""
import argparse
import json
import os
import stat
import sys
import zipfile

MAX_FILE_BYTES = 1 << 20  # a student file is a few kB; anything this large is not one
MAX_ENTRIES = 20000       # a repository copy has a few hundred; this bounds a hostile tree
SKIPPED_FOLDERS = {".git", "build", "out", "__MACOSX", "node_modules"}
ZIP_LINK_MODE = 0o120000


def student_files(root, labs):
    """Root-relative student files of `labs` (None: all): the solutions' paths."""
    found = []
    for top in ("shaders", "labs"):
        solutions = os.path.join(root, top, "solutions")
        for folder, _, names in os.walk(solutions):
            for name in names:
                relative = os.path.relpath(os.path.join(folder, name), solutions).replace(os.sep, "/")
                if labs is None or int(relative.split("_", 1)[0]) in labs:
                    found.append(f"{top}/{relative}")
    if not found:
        sys.exit(f"submission_files: {root} has no shaders/solutions/ or labs/solutions/ "
                 "(the instructor's repository is needed)")
    return sorted(found)


def matching_tail(candidate, wanted):
    """How many trailing path components the two share."""
    a, b = candidate.split("/"), wanted.split("/")
    n = 0
    while n < min(len(a), len(b)) and a[-1 - n] == b[-1 - n]:
        n += 1
    return n


class FolderSource:
    def __init__(self, path):
        self.path = path
        self.notes = []
        self.entries = []  # "/"-separated paths relative to the folder
        try:
            self.walk(path)
        except (OSError, RecursionError) as e:  # a folder nested thousands deep, say
            self.notes.append(f"the submission's folders could not all be searched ({type(e).__name__})")

    def walk(self, path):
        seen = 0
        for folder, dirs, names in os.walk(path, followlinks=False):
            dirs[:] = sorted(d for d in dirs if d not in SKIPPED_FOLDERS)
            seen += 1  # folders count too: a tree of empty folders is bounded as well
            for name in sorted(names):
                seen += 1
                if seen > MAX_ENTRIES:
                    self.notes.append(f"the submission has over {MAX_ENTRIES} files: the rest were not searched")
                    return
                full = os.path.join(folder, name)
                try:
                    info = os.lstat(full)
                except OSError:
                    continue
                relative = os.path.relpath(full, path).replace(os.sep, "/")
                if stat.S_ISLNK(info.st_mode):
                    self.notes.append(f"{relative} is a link: submit the file itself")
                elif stat.S_ISREG(info.st_mode):
                    self.entries.append(relative)

    def size(self, entry):
        return os.lstat(os.path.join(self.path, entry)).st_size

    def read(self, entry):
        with open(os.path.join(self.path, entry), "rb") as f:
            return f.read(MAX_FILE_BYTES + 1)


class ZipSource:
    def __init__(self, path):
        self.notes = []
        self.entries = []
        self.members = {}
        try:
            self.zip = zipfile.ZipFile(path)
            infos = self.zip.infolist()
        except (zipfile.BadZipFile, OSError, ValueError, RuntimeError) as e:
            self.zip = None
            self.notes.append(f"{os.path.basename(path)} is not a readable zip ({e})")
            return
        for info in infos[:MAX_ENTRIES]:
            name = info.filename.replace("\\", "/")
            parts = name.split("/")
            if info.is_dir() or any(p in SKIPPED_FOLDERS for p in parts[:-1]):
                continue
            if (info.external_attr >> 16) & 0o170000 == ZIP_LINK_MODE:
                self.notes.append(f"{name} is a link: submit the file itself")
                continue
            self.entries.append(name)
            self.members[name] = info
        if len(infos) > MAX_ENTRIES:
            self.notes.append(f"the zip has over {MAX_ENTRIES} files: the rest were not searched")

    def size(self, entry):
        return self.members[entry].file_size

    def read(self, entry):
        try:
            with self.zip.open(self.members[entry]) as f:
                return f.read(MAX_FILE_BYTES + 1)  # the declared size may lie: read at most this
        except (zipfile.BadZipFile, OSError, ValueError, NotImplementedError, EOFError, RuntimeError) as e:
            # RuntimeError: an encrypted member
            raise OSError(str(e))


def collect(root, labs, source_path, dest):
    source = ZipSource(source_path) if os.path.isfile(source_path) else FolderSource(source_path)
    summary = {"found": {}, "missing": [], "notes": list(source.notes)}
    by_name = {}
    for entry in source.entries:
        by_name.setdefault(entry.rsplit("/", 1)[-1], []).append(entry)
    for wanted in student_files(root, labs):
        name = wanted.rsplit("/", 1)[-1]
        # The best candidate shares the most trailing folders with the repository path (so
        # shaders/01_diffuse/diffuse.glsl beats solutions/01_diffuse/diffuse.glsl), then is the
        # shallowest.
        candidates = sorted(by_name.get(name, []), key=lambda e: (-matching_tail(e, wanted), e.count("/"), e))
        chosen = None
        for entry in candidates:
            try:
                data = None if source.size(entry) > MAX_FILE_BYTES else source.read(entry)
            except OSError as e:
                summary["notes"].append(f"{entry} cannot be read ({e})")
                continue
            if data is None or len(data) > MAX_FILE_BYTES:
                summary["notes"].append(f"{entry} is over {MAX_FILE_BYTES // 1024} kB: not a student file, ignored")
                continue
            chosen = entry
            break
        if chosen is None:
            summary["missing"].append(wanted)
            continue
        others = [c for c in candidates if c != chosen]
        if others:
            summary["notes"].append(f"{wanted}: graded {chosen}, not {', '.join(others[:3])}")
        target = os.path.join(dest, *wanted.split("/"))
        os.makedirs(os.path.dirname(target), exist_ok=True)
        with open(target, "wb") as f:
            f.write(data)
        summary["found"][wanted] = chosen
    return summary


def parse_labs(text):
    try:
        labs = {int(x) for x in text.split(",") if x.strip()}
    except ValueError:
        raise argparse.ArgumentTypeError(f"--labs {text}: expected lab numbers such as 1,2,4")
    if not labs:
        raise argparse.ArgumentTypeError("--labs: expected at least one lab number")
    return labs


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", required=True, help="the instructor's repository")
    parser.add_argument("--labs", type=parse_labs, help="lab numbers, e.g. 1,2 (default: every lab)")
    parser.add_argument("source", help="the submission: a folder or a .zip")
    parser.add_argument("dest", help="a new or empty folder")
    a = parser.parse_args()
    if not os.path.exists(a.source):
        parser.error(f"{a.source}: no such file or folder")
    if os.path.exists(a.dest) and (not os.path.isdir(a.dest) or os.listdir(a.dest)):
        parser.error(f"{a.dest}: must be a new or empty folder")
    os.makedirs(a.dest, exist_ok=True)
    json.dump(collect(a.root, a.labs, a.source, a.dest), sys.stdout, indent=2)
    print()


if __name__ == "__main__":
    main()
