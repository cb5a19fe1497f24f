#!/usr/bin/env python3
"""Who is in the class and what each handed in: the roster, the submissions, and which is whose.

Used by grade_class.py (./sandbox grade-class); importable, no command of its own.

- read_roster(path): a CSV with a header row. Its columns are found case-insensitively, with
  spaces, dashes and underscores alike ("Student ID" = student_id): the student's id is the
  first of ID_COLUMNS there is (else the email), the name NAME_COLUMNS or first and last name,
  the email EMAIL_COLUMNS. RosterError names the file and the headers it has when there is no
  id and no email column.
- find_submissions(path, scratch): SUBMISSIONS is a folder holding one folder or .zip per
  student (its name, less .zip, says whose), or Gradescope's export of an assignment (a folder
  `assignment_<id>_export/` with submission_metadata.yml and one `submission_<n>/` per
  submission), or a .zip of either, which is unpacked into `scratch` (links left out, sizes
  bounded, never outside it).
- match(roster, submissions): the rows of grades.csv, one per student on the roster (with
  their submission or None), then one per submitter who is not on it.
Debian's python3 and python3-yaml only.
"""
import csv
import os
import re
import shutil
import stat
import zipfile
from dataclasses import dataclass, field

ID_COLUMNS = ("sid", "student_id", "id", "github_username", "roster_identifier", "login", "username",
              "student_number", "sis_user_id")
NAME_COLUMNS = ("name", "full_name", "student_name", "student")
FIRST_COLUMNS = ("first_name", "first", "given_name")
LAST_COLUMNS = ("last_name", "last", "surname", "family_name")
EMAIL_COLUMNS = ("email", "email_address", "e_mail", "mail")
METADATA = "submission_metadata.yml"
SKIPPED = {"__MACOSX", ".DS_Store", "Thumbs.db"}
# Unpacking a class's zip: bounds that no real class reaches.
MAX_MEMBERS = 200000
MAX_MEMBER_BYTES = 256 << 20
MAX_TOTAL_BYTES = 8 << 30
ZIP_LINK_MODE = 0o120000


class RosterError(Exception):
    """A roster or a SUBMISSIONS that cannot be used; the message says why."""


@dataclass
class Student:
    id: str
    name: str = ""
    email: str = ""


@dataclass
class Submission:
    label: str                 # what it is called in SUBMISSIONS: "alice.zip", "submission_123"
    source: str                # the folder or .zip to collect the student files from
    names: list                # the names it goes by: a folder's or zip's stem; a submitter's sid, email
    submitters: list = field(default_factory=list)  # Student, from Gradescope's metadata
    created: str = ""          # Gradescope's :created_at:, or the file's modification time
    notes: list = field(default_factory=list)


@dataclass
class Row:
    student: Student
    submission: object = None  # Submission or None
    on_roster: bool = True
    notes: list = field(default_factory=list)


def normalised(header):
    return re.sub(r"[\s_\-]+", "_", header.strip().lower()).strip("_")


def read_roster(path):
    try:
        with open(path, encoding="utf-8-sig", newline="") as f:
            rows = list(csv.reader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise RosterError(f"--roster {path}: cannot be read ({e})")
    if not rows:
        raise RosterError(f"--roster {path}: the file is empty (expected a header row, e.g. sid,name,email)")
    headers = [normalised(h) for h in rows[0]]

    def column(names):
        return next((headers.index(n) for n in names if n in headers), None)

    id_at, email_at = column(ID_COLUMNS), column(EMAIL_COLUMNS)
    name_at, first_at, last_at = column(NAME_COLUMNS), column(FIRST_COLUMNS), column(LAST_COLUMNS)
    if id_at is None and email_at is None:
        raise RosterError(f"--roster {path}: no column says who the student is; its headers are "
                          f"{', '.join(repr(h) for h in rows[0]) or '(none)'}; expected one of "
                          f"{', '.join(ID_COLUMNS)}, or an email column")
    students, seen = [], set()
    for line in rows[1:]:
        def cell(at):
            return line[at].strip() if at is not None and at < len(line) else ""
        email = cell(email_at)
        sid = cell(id_at) or email
        if not sid or sid.lower() in seen:
            continue  # a blank line, or the same student twice
        seen.add(sid.lower())
        name = cell(name_at) or " ".join(p for p in (cell(first_at), cell(last_at)) if p)
        students.append(Student(sid, name, email))
    return students


def _safe_member(name):
    """A zip member's path inside the folder it is unpacked in, or None."""
    parts = [p for p in name.replace("\\", "/").split("/") if p not in ("", ".")]
    if not parts or ".." in parts or re.match(r"^[A-Za-z]:", parts[0]) or name.startswith(("/", "\\")):
        return None
    return os.path.join(*parts)


def unpack(zip_path, into):
    """Unpacks a class's zip into `into` (made fresh): no links, nothing outside it, bounded."""
    if os.path.exists(into):
        shutil.rmtree(into)
    os.makedirs(into)
    notes, total = [], 0
    try:
        with zipfile.ZipFile(zip_path) as z:
            infos = z.infolist()
            if len(infos) > MAX_MEMBERS:
                notes.append(f"{zip_path} has over {MAX_MEMBERS} members: the rest were not unpacked")
            for info in infos[:MAX_MEMBERS]:
                relative = _safe_member(info.filename)
                if relative is None or info.is_dir():
                    continue
                if (info.external_attr >> 16) & 0o170000 == ZIP_LINK_MODE:
                    notes.append(f"{info.filename} is a link: left out")
                    continue
                target = os.path.join(into, relative)
                os.makedirs(os.path.dirname(target), exist_ok=True)
                written = 0
                with z.open(info) as src, open(target, "wb") as dst:
                    while True:
                        chunk = src.read(1 << 20)
                        if not chunk:
                            break
                        written += len(chunk)
                        total += len(chunk)
                        if written > MAX_MEMBER_BYTES or total > MAX_TOTAL_BYTES:
                            break
                        dst.write(chunk)
                if written > MAX_MEMBER_BYTES:
                    os.remove(target)
                    notes.append(f"{info.filename} is over {MAX_MEMBER_BYTES >> 20} MB: left out")
                if total > MAX_TOTAL_BYTES:
                    notes.append(f"{zip_path} unpacks to over {MAX_TOTAL_BYTES >> 30} GB: the rest was left out")
                    break
    except (zipfile.BadZipFile, OSError, ValueError, NotImplementedError, EOFError) as e:
        raise RosterError(f"{zip_path}: not a readable zip ({e})")
    return notes


def _key(k):
    """Gradescope's Ruby-symbol keys (":submitters") as plain names."""
    return str(k).lstrip(":")


def _plain(value):
    if isinstance(value, dict):
        return {_key(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def _export_folder(path):
    """The folder of Gradescope's export within `path` (it, or its only folder that has the
    metadata), or None."""
    if os.path.isfile(os.path.join(path, METADATA)):
        return path
    inner = [os.path.join(path, e) for e in sorted(os.listdir(path))
             if os.path.isfile(os.path.join(path, e, METADATA))]
    return inner[0] if len(inner) == 1 else None


def _yaml_loader():
    """yaml's SafeLoader that reads a Ruby-tagged value (Gradescope writes a score as
    `!ruby/object:BigDecimal 18:0.5E1`) as the plain value under the tag."""
    import yaml  # python3-yaml (scripts/install-deps)

    class Loader(yaml.SafeLoader):
        pass

    def untagged(loader, suffix, node):
        if isinstance(node, yaml.MappingNode):
            return loader.construct_mapping(node)
        if isinstance(node, yaml.SequenceNode):
            return loader.construct_sequence(node)
        return loader.construct_scalar(node)

    Loader.add_multi_constructor("!", untagged)
    return Loader


def _gradescope(export):
    import yaml
    try:
        with open(os.path.join(export, METADATA), encoding="utf-8") as f:
            metadata = _plain(yaml.load(f, Loader=_yaml_loader()) or {})
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise RosterError(f"{os.path.join(export, METADATA)}: cannot be read ({e})")
    if not isinstance(metadata, dict):
        raise RosterError(f"{os.path.join(export, METADATA)}: expected submission_<n>: entries")
    submissions, described = [], set()
    for name, entry in sorted(metadata.items()):
        entry = entry if isinstance(entry, dict) else {}
        source = os.path.join(export, name)
        if not os.path.isdir(source) and os.path.isfile(source + ".zip"):
            source += ".zip"
        described.add(os.path.basename(source))
        submitters = []
        for s in entry.get("submitters") or []:
            if isinstance(s, dict):
                submitters.append(Student(str(s.get("sid") or "").strip(), str(s.get("name") or "").strip(),
                                          str(s.get("email") or "").strip()))
        sub = Submission(name, source, [name], submitters, str(entry.get("created_at") or ""))
        if not os.path.exists(source):
            sub.notes.append(f"{name}: Gradescope's export has no files for it")
        submissions.append(sub)
    for entry in _entries(export):
        if os.path.basename(entry) not in described and os.path.basename(entry) != METADATA:
            submissions.append(_plain_submission(entry))
    return submissions


def _entries(folder):
    out = []
    for e in sorted(os.listdir(folder)):
        if e.startswith(".") or e in SKIPPED:
            continue
        out.append(os.path.join(folder, e))
    return out


def _plain_submission(path):
    base = os.path.basename(path)
    stem = base[:-4] if base.lower().endswith(".zip") else base
    mtime = os.lstat(path).st_mtime
    return Submission(base, path, [stem], [], f"{mtime:017.6f}")


def find_submissions(path, scratch):
    """(submissions, notes) in SUBMISSIONS."""
    notes = []
    if os.path.isfile(path):
        notes += unpack(path, scratch)
        path = scratch
    export = _export_folder(path)
    if export is not None:
        return _gradescope(export), notes
    submissions = []
    for entry in _entries(path):
        info = os.lstat(entry)
        if stat.S_ISLNK(info.st_mode):
            notes.append(f"{os.path.basename(entry)} is a link: left out (hand in the folder or zip itself)")
        elif stat.S_ISDIR(info.st_mode) or entry.lower().endswith(".zip"):
            submissions.append(_plain_submission(entry))
        elif os.path.basename(entry) != METADATA:
            notes.append(f"{os.path.basename(entry)}: neither a folder nor a .zip, left out")
    return submissions, notes


def match(roster, submissions):
    """The rows of grades.csv. Without a roster (None): one per submission, or per submitter of
    a Gradescope submission. With one: a submission is a student's when one of its names (its
    folder or zip name, its submitters' sid or email) is the student's id or email (case does
    not matter); a student with several has the latest, the others noted."""
    rows = []
    if roster is None:
        for sub in submissions:
            people = [s for s in sub.submitters if s.id or s.email] or [Student(sub.names[0])]
            for person in people:
                rows.append(Row(Student(person.id or person.email, person.name, person.email), sub, True))
        return rows
    by_name = {}
    for student in roster:
        for name in (student.id, student.email):
            if name:
                by_name.setdefault(name.lower(), student)
    theirs = {}  # student id -> [submission]
    strangers = []
    for sub in submissions:
        people = sub.submitters or [None]
        for person in people:
            names = [sub.names[0]] if person is None else [person.id, person.email]
            student = next((by_name[n.lower()] for n in names if n and n.lower() in by_name), None)
            if student is not None:
                if sub not in theirs.setdefault(student.id, []):
                    theirs[student.id].append(sub)
            else:
                who = person if person is not None and (person.id or person.email) else Student(sub.names[0])
                strangers.append(Row(Student(who.id or who.email, who.name, who.email), sub, False))
    for student in roster:
        subs = sorted(theirs.get(student.id, []), key=lambda s: s.created, reverse=True)
        row = Row(student, subs[0] if subs else None, True)
        if len(subs) > 1:
            row.notes.append(f"graded {subs[0].label}, the latest; also handed in: "
                             + ", ".join(s.label for s in subs[1:]))
        rows.append(row)
    return rows + strangers
