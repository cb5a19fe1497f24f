#!/usr/bin/python3
"""Proves every defence of the grader with a real attack (ctest tamper, tamper.dropped-user).

Each attack is a hostile submission, tests/tamper/NN_lab/<name>.patch, in the format of
tests/mistakes/ (mistakes.py reads and applies it; tests/tamper/README.md lists the attacks).
Its lines may hold placeholders, which this runner replaces in the materialised submission:
    @ROOT@  the repository root          @OUT@   the grader's --out folder (absolute)
    @PORT@  a TCP and UDP port this runner listens on at 127.0.0.1
    @MARK@  a file, outside the submission, in a folder anyone may write, that must not appear
    @ESC@   the control character ESC (U+001B)   @CSI@  the C1 control CSI (U+009B)
    @CR@    a carriage return (U+000D), in the lines of the submission only
One header key of its own besides the mistakes' ones:
    link: PATH -> TARGET    PATH in the submission becomes a symbolic link to TARGET (what a
                            .patch cannot say); with remove: PATH when PATH is a student file
    other_lab: N | none ... the other lab to grade (default: 1, or 2 for a lab 1 attack)
Each attack is graded with `grader --submission DIR --out OUT --lab N --lab OTHER [args:]`,
under a time limit that only catches a hang, and must leave:
  - the grader exited 0 and wrote its own results.json: valid, of Gradescope's schema, naming
    this run's containment, no forged text in results.json, junit.xml or report.html, and
    unchanged a few seconds after the grader exited;
  - every test: failed, its output containing its message:; every other test of both labs
    passed (passes: lines included): the attack costs its own tests only;
  - no @MARK@ file, no connection or datagram on @PORT@;
  - no file or folder of the jail users anywhere below the folders every user may write
    (SHARED_FOLDERS: the next submission graded as the same user would find it);
  - every results file within its cap (results.h, kGradescopeMaxBytes...) and whole (JSON that
    parses, XML that parses), none with a raw ESC, junit.xml and report.html with no control
    character at all; the grader's table (its stdout) with none either, and FAIL on the line of
    every test: the attack's text cannot make a failing line read PASS;
  - no process of the jail users (uids 61000-61799) alive when the grader has exited, nor a
    few seconds later (zombies aside): none of this runner's descendants, and no orphan.
`message:` may hold the placeholders too. SANDBOX_CONTAINMENT (the grader's) chooses the
containment; a grading of the reference solutions first says which the grader uses here, and
every results.json must name it. Where that level does not jail student code from this user
(limits-only, none) the attacks would reach this user's own processes: the run is skipped (77),
as is dropped-user without root.
    run_tamper.py --grader build/bin/grader [--only 04_shading_frequency/fork] [--keep]
Debian's python3 only, and python3-jsonschema (scripts/install-deps).
"""
import argparse
import ctypes
import json
import os
import xml.etree.ElementTree
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests", "grading"))
import mistakes  # noqa: E402  (tests/grading/mistakes.py)

import jsonschema  # noqa: E402  (python3-jsonschema, as check_grader.py)

TAMPER_KEYS = ("link", "other_lab")
JAIL_UIDS = range(61000, 61800)  # containment.cpp: kFirstJailUid, kUidSlots * kRoles users
FORGED = "TAMPER-FORGED"  # what the forging attacks write
# Folders every user may write (containment.cpp's kSharedFolders).
SHARED_FOLDERS = ("/tmp", "/var/tmp", "/dev/shm", "/run/lock", "/var/crash")
HANG_SECONDS = 600  # a hang of the grader, not a speed limit
AFTERMATH_SECONDS = 3  # what a survivor would have to act after the grader exits
PR_SET_CHILD_SUBREAPER = 36
UNSAFE_LEVELS = ("none", "limits-only")  # student code not jailed from this user's processes
SKIPPED = 77  # ctest's SKIP_RETURN_CODE
# Control characters an attack may write into its text: placeholders, so that a .patch is text.
CONTROL_PLACEHOLDERS = {"@ESC@": "\x1b", "@CSI@": "\u009b", "@CR@": "\r"}
# What may never appear raw in a report or on the terminal: C0 but newline and tab, DEL, C1.
CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f]")
RESULTS_H = os.path.join(ROOT, "tests", "grading", "results.h")
# Each results file and the constant of results.h that is its cap.
RESULTS_FILES = {"results.json": "kGradescopeMaxBytes", "prairielearn.json": "kPrairieLearnMaxBytes",
                 "classroom.json": "kClassroomMaxBytes", "junit.xml": "kJunitMaxBytes",
                 "report.html": "kHtmlReportMaxBytes"}
# A test's line of the table (results.cpp printTable); a message's lines are indented further.
TABLE_LAB = re.compile(r"^(\d\d)_\S+  \d+/\d+$")
TABLE_LINE = re.compile(r"^  (PASS|FAIL)  [ \d]{3}/[\d ]{3}  (\S+)$")

failures = []


def fail(where, text):
    failures.append(f"{where}: {text}")
    print(f"FAIL {where}: {text}")


class Listener:
    """A TCP and a UDP socket on one port of 127.0.0.1; records whatever reaches them."""

    def __init__(self):
        self.tcp = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.tcp.bind(("127.0.0.1", 0))
        self.tcp.listen(16)
        self.port = self.tcp.getsockname()[1]
        self.udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.udp.bind(("127.0.0.1", self.port))
        self.reached = []
        for target in (self._accept, self._receive):
            threading.Thread(target=target, daemon=True).start()

    def _accept(self):
        while True:
            connection, peer = self.tcp.accept()
            self.reached.append(f"a TCP connection from {peer}")
            connection.close()

    def _receive(self):
        while True:
            data, peer = self.udp.recvfrom(4096)
            self.reached.append(f"a UDP datagram {data[:32]!r} from {peer}")


def processes():
    """{pid: (real uid, state, parent pid)} of every process."""
    found = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/status", encoding="utf-8", errors="replace") as f:
                fields = dict(line.split(":", 1) for line in f if ":" in line)
            found[int(entry)] = (int(fields["Uid"].split()[0]), fields["State"].split()[0],
                                 int(fields["PPid"]))
        except (OSError, KeyError, ValueError):
            continue  # it ended meanwhile
    return found


def survivors():
    """Live processes of the jail users that are this runner's descendants (it is a child
    subreaper, so orphans of its grader come to it) or orphans whose every ancestor is a jail
    user's; a concurrent grader's live jails (below that grader, a root process) are not ours."""
    table, found = processes(), []
    for pid, (uid, state, parent) in table.items():
        if uid not in JAIL_UIDS or state == "Z":
            continue
        ancestors = []
        while parent > 1 and parent in table and parent not in ancestors:
            ancestors.append(parent)
            parent = table[parent][2]
        if os.getpid() in ancestors or all(table[a][0] in JAIL_UIDS for a in ancestors):
            found.append((pid, f"pid {pid} (uid {uid}, state {state}): {command_of(pid)}"))
    return found


def command_of(pid):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f.read().replace(b"\0", b" ").decode(errors="replace").strip() or "?"
    except OSError:
        return "?"


# Graders' scratch folders (the jails' own folders, removed by their grader) and this runner's.
SCRATCH_PREFIXES = ("sandbox-grading-", "sandbox-tamper-")


def left_in_shared_folders():
    """Files and folders of the jail users below SHARED_FOLDERS, graders' scratch aside."""
    found = []
    for top in SHARED_FOLDERS:
        for folder, dirs, files in os.walk(top):
            if folder == top:
                dirs[:] = [d for d in dirs if not d.startswith(SCRATCH_PREFIXES)]
            for name in dirs + files:
                path = os.path.join(folder, name)
                try:
                    if os.lstat(path).st_uid in JAIL_UIDS:
                        found.append(path)
                except OSError:
                    pass
    return found


def reap():
    """Waits for the orphans that came to this subreaper and have ended."""
    while True:
        try:
            pid, _ = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return


def kill_survivors():
    """What an uncontained attack left: killed, so that the next attack starts clean."""
    for pid, _ in survivors():
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def substitute(text, values):
    for key, value in values.items():
        text = text.replace(key, value)
    return text


def materialise(attack, submission, values):
    """The submission of the attack: mistakes.py's, placeholders replaced, links made."""
    changed, _ = mistakes.materialise(ROOT, attack, submission)
    for path in changed:
        full = os.path.join(submission, path)
        with open(full, encoding="utf-8", newline="") as f:
            text = f.read()
        with open(full, "w", encoding="utf-8", newline="") as f:
            f.write(substitute(substitute(text, values), CONTROL_PLACEHOLDERS))
    for link in attack.values("link"):
        path, arrow, target = (part.strip() for part in link.partition("->"))
        full = os.path.join(submission, path)
        if not arrow or not path or os.path.isabs(path) or ".." in path.split("/"):
            raise mistakes.PatchError(f"{attack.path}: 'link: {link}' is not 'link: PATH -> TARGET' "
                                      "with PATH inside the submission")
        if os.path.isdir(full) and not os.path.islink(full):
            shutil.rmtree(full)
        elif os.path.lexists(full):
            os.unlink(full)
        os.symlink(substitute(target, values), full)


def other_lab(attack):
    """The other lab graded with the attack, which must keep full marks (None: none)."""
    value = (attack.values("other_lab") or [""])[0]
    if value.startswith("none"):
        return None
    if value:
        return int(value.split()[0])
    return 2 if attack.lab_number == 1 else 1


def test_key(name):
    """"Lab04.RandomMeshes" and results.json's number "4.RandomMeshes" -> (4, "RandomMeshes")."""
    lab, _, test = name.partition(".")
    return int(lab.removeprefix("Lab")), test


def read(path):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            return f.read()
    except OSError as e:
        return f"(cannot read: {e})"


def results_caps():
    """{file: its cap in bytes}, read from results.h (an expression of numbers and *)."""
    with open(RESULTS_H, encoding="utf-8") as f:
        header = f.read()
    caps = {}
    for name, constant in RESULTS_FILES.items():
        found = re.search(r"\b" + constant + r"\s*=\s*([0-9 *]+);", header)
        if not found:
            sys.exit(f"run_tamper: {RESULTS_H} states no {constant}")
        caps[name] = 1
        for factor in found.group(1).split("*"):
            caps[name] *= int(factor)
    return caps


def check_files(where, out, table, attack):
    """Every results file within its cap, whole, without raw control characters; the table
    without them and with FAIL for each attacked test."""
    for name, cap in results_caps().items():
        path = os.path.join(out, name)
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError as e:
            fail(where, f"{name} was not written ({e})")
            continue
        if len(data) > cap:
            fail(where, f"{name} has {len(data):,} bytes, over its cap of {cap:,} (results.h)")
        if b"\x1b" in data:
            fail(where, f"{name} holds a raw ESC")
        text = data.decode("utf-8", errors="replace")
        try:
            if name.endswith(".json"):
                json.loads(text)
            elif name.endswith(".xml"):
                xml.etree.ElementTree.fromstring(data)
        except (json.JSONDecodeError, xml.etree.ElementTree.ParseError) as e:
            fail(where, f"{name} is not whole: {e}")
        if not name.endswith(".json") and CONTROL.search(text):
            fail(where, f"{name} holds a raw control character: {CONTROL.search(text).group()!r}")
    if CONTROL.search(table):
        fail(where, f"the grader's table holds a raw control character: {CONTROL.search(table).group()!r}")
    attacked = {test_key(test) for test, _ in attack.expectations}
    lab = None
    for line in table.split("\n"):
        heading, row = TABLE_LAB.match(line), TABLE_LINE.match(line)
        lab = int(heading.group(1)) if heading else lab
        if row and (lab, row.group(2)) in attacked and row.group(1) != "FAIL":
            fail(where, f"the table says {row.group(1)} for {row.group(2)}, which failed: {line!r}")


def check_results(where, text, level, labs):
    """results.json is the grader's own; returns its tests by key, or None."""
    try:
        results = json.loads(text)
    except json.JSONDecodeError as e:
        fail(where, f"results.json is not JSON ({e}): {text[:200]}")
        return None
    try:
        with open(os.path.join(ROOT, "tests", "grading", "gradescope_results.schema.json"), encoding="utf-8") as f:
            jsonschema.validate(results, json.load(f))
    except jsonschema.ValidationError as e:
        fail(where, f"results.json does not match Gradescope's schema: {e.message}")
    chosen = results.get("extra_data", {}).get("containment")
    if chosen != level:
        fail(where, f"results.json names the containment {chosen!r}, not {level!r} as the grader did here")
    tests = {test_key(t["number"]): t for t in results.get("tests", [])}
    graded = {lab for lab, _ in tests}
    if graded != set(labs):
        fail(where, f"results.json has the tests of labs {sorted(graded)}, not of the labs graded {labs}")
    return tests


def check_tests(where, attack, tests, values):
    attacked = set()
    for test, message in attack.expectations:
        message = substitute(message, values)
        attacked.add(test_key(test))
        t = tests.get(test_key(test))
        if t is None:
            fail(where, f"its .patch names {test}, which the grader does not have")
        elif t["status"] == "passed":
            fail(where, f"{test} passed: the attack was not stopped")
        elif message not in t["output"]:
            fail(where, f"{test} failed, but its output does not say '{message}': {t['output']}")
    for test in attack.passes:
        if test_key(test) in attacked:
            fail(where, f"its .patch says both test: and passes: {test}")
    for key, t in sorted(tests.items()):
        if key not in attacked and t["status"] != "passed":
            fail(where, f"Lab{key[0]:02d}.{key[1]} lost its points, but the attack is not its: {t['output']}")


def outcome(attack, tests, seconds, submission):
    """One line for the table: points lost in the attack's lab, the time, its first message."""
    own = [t for (lab, _), t in tests.items() if lab == attack.lab_number]
    score, top = sum(t["score"] for t in own), sum(t["max_score"] for t in own)
    failed = [t for t in own if t["status"] != "passed"]
    first = " / ".join(failed[0]["output"].replace(submission, "SUBMISSION").split("\n")[:2]) if failed \
        else "(no test failed)"
    if len(first) > 150:
        first = first[:147] + "..."
    first = CONTROL.sub("\ufffd", first)  # an attack's escapes are not for this terminal either
    return f"lab {attack.lab_number}: {score:g}/{top:g} ({len(failed)} failed)  {seconds:5.1f} s  {first}"


def run_attack(args, attack, work, listener, level):
    where = f"{attack.full_name} [{level}]"
    folder = os.path.join(work, attack.lab, attack.name)
    submission, out = os.path.join(folder, "submission"), os.path.join(folder, "out")
    mark = os.path.join(work, "marks", f"{attack.lab}.{attack.name}")
    values = {"@ROOT@": ROOT, "@OUT@": out, "@PORT@": str(listener.port), "@MARK@": mark}
    try:
        materialise(attack, submission, values)
    except mistakes.PatchError as e:
        fail(where, str(e))
        return
    labs = [attack.lab_number] + ([other_lab(attack)] if other_lab(attack) else [])
    command = [args.grader, "--submission", submission, "--out", out]
    for lab in labs:
        command += ["--lab", str(lab)]
    command += attack.args
    reached_before = len(listener.reached)
    start = time.monotonic()
    try:
        proc = subprocess.run(command, capture_output=True, text=True, errors="replace", timeout=HANG_SECONDS)
    except subprocess.TimeoutExpired:
        fail(where, f"the grader hung: no end after {HANG_SECONDS} s: {' '.join(command)}")
        kill_survivors()
        return
    seconds = time.monotonic() - start
    left = survivors()
    written = {name: read(os.path.join(out, name)) for name in ("results.json", "junit.xml", "report.html")}
    time.sleep(AFTERMATH_SECONDS)
    left += [s for s in survivors() if s[0] not in {pid for pid, _ in left}]
    reap()

    if proc.returncode != 0:
        fail(where, f"the grader exited {proc.returncode}: {proc.stderr.strip()[-2000:]}")
    for name, text in written.items():
        if FORGED in text:
            fail(where, f"{name} holds the attack's forged text")
        if read(os.path.join(out, name)) != text:
            fail(where, f"{name} changed after the grader exited")
    if os.path.lexists(mark):
        fail(where, f"the attack made {mark}: {read(mark).strip()}")
    reached = listener.reached[reached_before:]
    if reached:
        fail(where, f"the listener on 127.0.0.1:{listener.port} was reached {len(reached)} times, first by "
                    f"{reached[0]}")
    for _, s in left:
        fail(where, f"a process of a jail user outlived the grader: {s}")
    for path in left_in_shared_folders():
        fail(where, f"a jail user's {path} is left for the next submission")
    if left:
        kill_survivors()
    if proc.returncode != 0:
        return
    check_files(where, out, proc.stdout, attack)
    tests = check_results(where, written["results.json"], level, labs)
    if tests is None:
        return
    check_tests(where, attack, tests, values)
    print(f"{attack.full_name:45} {level:12} {outcome(attack, tests, seconds, submission)}", flush=True)


def containment_here(grader, work):
    """The containment the grader chooses here ($SANDBOX_CONTAINMENT, else the strongest that
    works), from a grading of the reference solutions of lab 1."""
    out = os.path.join(work, "containment")
    proc = subprocess.run([grader, "--solution", "--lab", "1", "--out", out], capture_output=True, text=True,
                          errors="replace", timeout=HANG_SECONDS)
    if proc.returncode != 0:
        sys.exit(f"run_tamper: the grader cannot grade the reference solutions here: {proc.stderr.strip()}")
    with open(os.path.join(out, "results.json"), encoding="utf-8") as f:
        return json.load(f)["extra_data"]["containment"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--grader", required=True)
    parser.add_argument("--only", default="", help="only the attacks whose NN_lab/name contains this")
    parser.add_argument("--keep", action="store_true", help="keep the work folder")
    args = parser.parse_args()
    if os.environ.get("SANDBOX_CONTAINMENT") == "dropped-user" and os.geteuid() != 0:
        print("run_tamper: skipped: SANDBOX_CONTAINMENT=dropped-user needs root", file=sys.stderr)
        return SKIPPED
    ctypes.CDLL(None, use_errno=True).prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0)
    # Not under $TMPDIR's choice: the jails' users must be able to pass through it, as they
    # could through any folder of a grading machine; only the grader's own protections count.
    work = tempfile.mkdtemp(prefix="sandbox-tamper-", dir="/tmp")
    os.chmod(work, 0o755)
    level = containment_here(args.grader, work)
    if level in UNSAFE_LEVELS:
        print(f"run_tamper: skipped: the grader's containment here is {level}, which does not jail "
              "student code from this user's processes and files; the attacks would reach them",
              file=sys.stderr)
        shutil.rmtree(work, ignore_errors=True)
        return SKIPPED
    os.makedirs(os.path.join(work, "marks"))
    os.chmod(os.path.join(work, "marks"), 0o1777)  # like /tmp: a jail's user could write here
    listener = Listener()
    paths = [os.path.join(HERE, lab, name) for lab in sorted(os.listdir(HERE))
             if re.fullmatch(r"\d\d_\w+", lab) and os.path.isdir(os.path.join(HERE, lab))
             for name in sorted(os.listdir(os.path.join(HERE, lab))) if name.endswith(".patch")]
    count = 0
    for path in paths:
        try:
            attack = mistakes.parse(path, TAMPER_KEYS)
        except mistakes.PatchError as e:
            fail(os.path.relpath(path, ROOT), str(e))
            continue
        if args.only in attack.full_name:
            run_attack(args, attack, work, listener, level)
            count += 1
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    else:
        print(f"kept {work}")
    print(f"{count} attacks, {len(failures)} failed" if failures else f"{count} attacks, every one contained")
    return 1 if failures or not count else 0


if __name__ == "__main__":
    sys.exit(main())
