#!/usr/bin/python3
"""The typical mistakes of tests/mistakes/: each is one file NN_lab/<name>.patch, a header of
what the grader must say about it, then a unified diff from the reference solutions to the
mistaken student file(s) (tests/mistakes/README.md describes the format).

Used by the grader's self-check (check_grader.py), by its own test (check_mistakes.py) and by
the driver:
    ./sandbox mistake NAME DIR     DIR: a submission with the mistake, to grade
    ./sandbox mistake --list       every mistake, with its lab
NAME is NN_lab/<name>, or <name> alone when only one lab has it, or a path to a .patch file.
A submission is every student file from the reference solutions (shaders/solutions/ ->
DIR/shaders/, labs/solutions/NN_lab/ -> DIR/labs/NN_lab/), the diff applied over them, then the
`remove:` files deleted. The diff is applied strictly: every hunk at its own line numbers, its
context and removed lines exactly as they are in the reference; anything else is an error that
names the .patch file, the file it changes and the hunk's line.
Debian's python3 only.
"""
import difflib
import os
import re
import shlex
import shutil
import signal
import sys
from dataclasses import dataclass, field

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HEADER_KEYS = ("test", "message", "passes", "args", "other_labs", "remove")
HUNK = re.compile(r"@@ -(\d+)(?:,(\d+))? \+(\d+)(?:,(\d+))? @@")
NO_NEWLINE = "\\ No newline at end of file"


class PatchError(Exception):
    """A .patch file that cannot be read or does not apply."""


@dataclass
class Hunk:
    line: int        # of its @@ line in the .patch file
    text: str        # that line
    old_start: int
    old: list = field(default_factory=list)  # the reference's lines (context, removed), with line ends
    new: list = field(default_factory=list)  # the mistaken file's lines (context, added)


@dataclass
class FileDiff:
    path: str        # in the submission's layout, e.g. shaders/01_diffuse/diffuse.glsl
    hunks: list = field(default_factory=list)


@dataclass
class Mistake:
    path: str        # the .patch file
    lab: str         # 01_diffuse
    name: str        # no_clamp
    header: list     # the header's lines, without their line ends
    diffs: list      # FileDiff
    keys: tuple = HEADER_KEYS  # the header keys it may have (a caller's own besides, see parse)

    @property
    def full_name(self):
        return f"{self.lab}/{self.name}"

    @property
    def lab_number(self):
        return int(self.lab[:2])

    def values(self, key):
        return [value for k, value in self.entries() if k == key]

    def entries(self):
        """(key, value) for each header line that is not a comment, in order."""
        for line in self.header:
            key, _, value = line.strip().partition(":")
            if key in self.keys:
                yield key, value.strip()

    @property
    def expectations(self):
        """(test, message) pairs: the test must fail and its output contain the message."""
        pairs, test = [], None
        for key, value in self.entries():
            if key == "test":
                test = value
            elif key == "message" and test:
                pairs.append((test, value))
        return pairs

    @property
    def passes(self):
        return self.values("passes")

    @property
    def args(self):
        return [a for value in self.values("args") for a in shlex.split(value)]

    @property
    def other_labs(self):
        return bool(self.values("other_labs"))

    @property
    def remove(self):
        return self.values("remove")

    def grader_args(self):
        """The grader's arguments for it: its lab only (unless other_labs), then args:."""
        only_its_lab = [] if self.other_labs else ["--lab", str(self.lab_number)]
        return only_its_lab + self.args


def _lines(text):
    """text's lines, each with its "\\n" (the last one may have none); only "\\n" ends a line."""
    lines = [line + "\n" for line in text.split("\n")]
    lines[-1] = lines[-1].removesuffix("\n")
    return lines if lines[-1] else lines[:-1]


def parse(path, extra_keys=()):
    """The Mistake in a .patch file, its lab from the folder it is in (NN_lab). extra_keys: header
    keys of the caller's own besides HEADER_KEYS (tests/tamper/'s link:)."""
    keys = HEADER_KEYS + tuple(extra_keys)
    lab = os.path.basename(os.path.dirname(os.path.abspath(path)))
    name = os.path.basename(path).removesuffix(".patch")
    if not re.fullmatch(r"\d\d_\w+", lab) or not path.endswith(".patch"):
        raise PatchError(f"{path}: a mistake is tests/mistakes/NN_lab/<name>.patch")
    with open(path, encoding="utf-8") as f:
        lines = [line.removesuffix("\n") for line in _lines(f.read())]
    header = []
    while lines and not lines[0].startswith(("--- ", "diff ")):
        line = lines.pop(0)
        header.append(line)
        if line.strip() and not line.startswith("#") and line.strip().partition(":")[0] not in keys:
            raise PatchError(f"{path}:{len(header)}: '{line}' is neither a header line (# a comment, "
                             f"or {', '.join(k + ':' for k in keys)}) nor '--- a/FILE'")
    return Mistake(path, lab, name, header, _Reader(path, lines, len(header) + 1).diffs(), keys)


class _Reader:
    """The file diffs of a .patch file: lines[0] is its line `first`."""

    def __init__(self, path, lines, first):
        self.path, self.lines, self.first, self.i = path, lines, first, 0

    def where(self):
        return f"{self.path}:{self.first + self.i}"

    def peek(self):
        return self.lines[self.i] if self.i < len(self.lines) else None

    def diffs(self):
        diffs = []
        while self.peek() is not None:
            if self.peek().startswith("diff ") or not self.peek().strip():
                self.i += 1  # diff -r and git diff put a line before each file
                continue
            where, diff = self.where(), self.file_diff()
            if any(d.path == diff.path for d in diffs):
                raise PatchError(f"{where}: a second diff of {diff.path}: a file has one diff")
            diffs.append(diff)
        return diffs

    def file_diff(self):
        old = self.peek()
        self.i += 1
        new = self.peek() or ""
        if not old.startswith("--- a/") or not new.startswith("+++ b/"):
            self.i -= 1
            raise PatchError(f"{self.where()}: expected a file's diff, '--- a/FILE' then "
                             f"'+++ b/FILE', found '{old}'")
        target = old[len("--- a/"):].split("\t")[0]  # diff -u without --label adds a time
        if new[len("+++ b/"):].split("\t")[0] != target:
            raise PatchError(f"{self.where()}: '{new}' is not '{old}'s file: a mistake changes "
                             "student files, it does not add or rename them")
        if os.path.isabs(target) or ".." in target.split("/"):
            raise PatchError(f"{self.where()}: {target} is not a path inside a submission")
        self.i += 1
        diff = FileDiff(target)
        while (self.peek() or "").startswith("@@"):
            diff.hunks.append(self.hunk(diff))
        if not diff.hunks:
            raise PatchError(f"{self.where()}: the diff of {target} has no hunk '@@ -L,N +L,N @@'")
        line = self.peek() or ""
        if line[:1] in ("-", "+", " ") and not line.startswith("--- a/"):
            raise PatchError(f"{self.where()}: {target}: '{line}' is past the end of the hunk at "
                             f"line {diff.hunks[-1].line}: its header '{diff.hunks[-1].text}' "
                             "counts fewer lines")
        return diff

    def hunk(self, diff):
        text = self.peek()
        m = HUNK.match(text)
        if not m:
            raise PatchError(f"{self.where()}: '{text}' is not a hunk header '@@ -L,N +L,N @@'")
        hunk = Hunk(self.first + self.i, text, int(m[1]))
        old_count, new_count = (int(c) if c is not None else 1 for c in (m[2], m[4]))
        self.i += 1
        while len(hunk.old) < old_count or len(hunk.new) < new_count:
            line = self.peek()
            if line is None or line.startswith(("@@", "--- a/", "diff ")):
                raise PatchError(f"{self.where()}: {diff.path}: the hunk at line {hunk.line} ends "
                                 f"after {len(hunk.old)} old and {len(hunk.new)} new lines, its "
                                 f"header '{text}' says {old_count} and {new_count}")
            # An empty line is an empty context line whose space an editor took away.
            tag, content = (line[0], line[1:] + "\n") if line else (" ", "\n")
            if tag not in " -+":
                raise PatchError(f"{self.where()}: {diff.path}: '{line}' in the hunk at line "
                                 f"{hunk.line} starts with neither ' ', '-' nor '+'")
            sides = {" ": (hunk.old, hunk.new), "-": (hunk.old,), "+": (hunk.new,)}[tag]
            self.i += 1
            if self.peek() == NO_NEWLINE:
                content = content.removesuffix("\n")
                self.i += 1
            for side in sides:
                side.append(content)
        if len(hunk.old) != old_count or len(hunk.new) != new_count:
            raise PatchError(f"{self.where()}: {diff.path}: the hunk at line {hunk.line} has more "
                             f"lines than its header '{text}' says")
        before = diff.hunks[-1] if diff.hunks else None
        if before and hunk.old_start < before.old_start + len(before.old):
            raise PatchError(f"{self.path}:{hunk.line}: {diff.path}: the hunk '{text}' starts "
                             "before the hunk above it ends")
        return hunk


def apply(mistake, diff, text):
    """text (the reference's file) with diff applied: every hunk at its own line, its context
    and removed lines exactly those of the reference, else PatchError."""
    lines, out, done = _lines(text), [], 0
    for hunk in diff.hunks:
        start = hunk.old_start - 1 if hunk.old else hunk.old_start  # -L,0 inserts after line L
        if start > len(lines) or lines[start:start + len(hunk.old)] != hunk.old:
            raise PatchError(f"{mistake.path}:{hunk.line}: the hunk '{hunk.text}' does not apply "
                             f"to {diff.path}: {_mismatch(lines, start, hunk)}")
        out += lines[done:start] + hunk.new
        done = start + len(hunk.old)
    return "".join(out + lines[done:])


def _mismatch(lines, start, hunk):
    """Says where the reference and the hunk's old lines differ."""
    if not hunk.old:
        return f"the reference has {len(lines)} lines, there is no line {start} to add lines after"
    k = next(k for k, line in enumerate(hunk.old) if start + k >= len(lines) or lines[start + k] != line)
    found = repr(lines[start + k].removesuffix("\n")) if start + k < len(lines) else "past its end"
    text = (f"its line {start + k + 1} is {found} in the reference, "
            f"{hunk.old[k].removesuffix(chr(10))!r} in the hunk")
    moved = [s + 1 for s in range(len(lines)) if lines[s:s + len(hunk.old)] == hunk.old]
    if moved:
        text += (f" (the hunk's lines are at line {moved[0]}: the reference has changed since the "
                 "diff was made; make it again)")
    return text


def student_files(root):
    """{submission path: reference solution} for every student file."""
    files = {}
    for into, solutions in (("shaders", os.path.join(root, "shaders", "solutions")),
                            ("labs", os.path.join(root, "labs", "solutions"))):
        for dirpath, _, names in os.walk(solutions):
            for name in names:
                path = os.path.join(dirpath, name)
                files[os.path.join(into, os.path.relpath(path, solutions))] = path
    return files


def materialise(root, mistake, into):
    """Writes the submission with the mistake into `into` (absent or empty): every student file
    from the reference solutions, the diff applied over them, the remove: files deleted.
    Returns the submission paths it changed and removed. PatchError, before it writes anything,
    if the mistake does not apply or changes nothing."""
    students = student_files(root)
    for path in [d.path for d in mistake.diffs] + mistake.remove:
        if path not in students:
            raise PatchError(f"{mistake.path}: {path} is not a student file (one with a reference "
                             "solution in shaders/solutions/ or labs/solutions/)")
    if not mistake.diffs and not mistake.remove:
        raise PatchError(f"{mistake.path}: it has neither a diff nor a remove: line")
    changed = {}
    for diff in mistake.diffs:
        with open(students[diff.path], encoding="utf-8", newline="") as f:
            reference = f.read()
        changed[diff.path] = apply(mistake, diff, reference)
        if changed[diff.path] == reference:
            raise PatchError(f"{mistake.path}: its diff of {diff.path} changes nothing")
    for path, reference in students.items():
        os.makedirs(os.path.dirname(os.path.join(into, path)), exist_ok=True)
        if path in changed:
            with open(os.path.join(into, path), "w", encoding="utf-8", newline="") as f:
                f.write(changed[path])
        elif path not in mistake.remove:
            shutil.copy2(reference, os.path.join(into, path))
    return list(changed), mistake.remove


def folder(root):
    return os.path.join(root, "tests", "mistakes")


def patch_files(root):
    """Every tests/mistakes/NN_lab/<name>.patch, in order."""
    top = folder(root)
    labs = sorted(lab for lab in os.listdir(top) if os.path.isdir(os.path.join(top, lab))) \
        if os.path.isdir(top) else []
    return [os.path.join(top, lab, name)
            for lab in labs for name in sorted(os.listdir(os.path.join(top, lab)))
            if name.endswith(".patch")]


def list_mistakes(root):
    """Every mistake, parsed (PatchError at the first that cannot be)."""
    return [parse(path) for path in patch_files(root)]


def strays(root):
    """What tests/mistakes/ holds besides README.md and NN_lab/<name>.patch files."""
    top, found = folder(root), []
    for lab in sorted(os.listdir(top)) if os.path.isdir(top) else []:
        if not os.path.isdir(os.path.join(top, lab)):
            found += [] if lab == "README.md" else [lab]
            continue
        found += [f"{lab}/{name}" for name in sorted(os.listdir(os.path.join(top, lab)))
                  if not (name.endswith(".patch") and os.path.isfile(os.path.join(top, lab, name)))]
    return found


def find(root, name):
    """The mistake NAME (NN_lab/<name>, <name> when unique, or a .patch file); LookupError
    with the close or known names otherwise."""
    if name.endswith(".patch") and os.path.isfile(name):
        return parse(name)
    known = list_mistakes(root)
    matches = [m for m in known if name in (m.full_name, m.name)]
    if len(matches) == 1:
        return matches[0]
    if matches:
        raise LookupError(f"'{name}' is a mistake of several labs: "
                          + ", ".join(m.full_name for m in matches))
    names = [m.full_name for m in known]
    close = difflib.get_close_matches(name, names + [m.name for m in known], n=8, cutoff=0.5)
    close = sorted({n for c in close for n in names if c in (n, n.split("/")[1])})
    if close:
        raise LookupError(f"unknown mistake '{name}'; close: {', '.join(close)} "
                          "(./sandbox mistake --list shows them all)")
    raise LookupError(f"unknown mistake '{name}'; the mistakes are: {', '.join(names)}")


USAGE = """usage: ./sandbox mistake NAME DIR   write a submission with the mistake NAME into DIR
       ./sandbox mistake --list       the mistakes, with their lab
NAME: NN_lab/<name>, or <name> when only one lab has it (tests/mistakes/NN_lab/<name>.patch)"""


def main(argv):
    if argv == ["--list"]:
        known = list_mistakes(ROOT)
        labs, names = (max((len(x) for x in xs), default=0) for xs in
                       ([m.lab for m in known], [m.name for m in known]))
        for m in known:
            tests = ", ".join(dict.fromkeys(t for t, _ in m.expectations))
            print(f"  {m.lab:<{labs}}  {m.name:<{names}}  {tests}")
        return 0
    if len(argv) != 2 or argv[0].startswith("-"):
        print(USAGE, file=sys.stderr)
        return 2
    name, into = argv[0], os.path.abspath(argv[1])
    try:
        mistake = find(ROOT, name)
    except LookupError as e:
        print(f"sandbox: {e.args[0]}", file=sys.stderr)
        return 2
    if os.path.exists(into) and not (os.path.isdir(into) and not os.listdir(into)):
        print(f"sandbox: {into} exists and is not an empty folder; give a new one", file=sys.stderr)
        return 2
    changed, removed = materialise(ROOT, mistake, into)
    print(f"wrote {into}: every student file from the reference solutions, with the mistake "
          f"{mistake.full_name}:")
    for path in changed:
        print(f"  changed  {path}")
    for path in removed:
        print(f"  removed  {path}")
    command = ["./sandbox", "grade", "--submission", into, *mistake.grader_args()]
    every_lab = "   (every lab: the others keep full marks)" if mistake.other_labs else ""
    print(f"grade it:  {shlex.join(command)}{every_lab}")
    tests = dict.fromkeys(t for t, _ in mistake.expectations)
    print(f"it fails:  {', '.join(tests)}")
    return 0


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # ./sandbox mistake --list | head
    try:
        sys.exit(main(sys.argv[1:]))
    except PatchError as e:
        print(f"sandbox: {e}", file=sys.stderr)
        sys.exit(1)
