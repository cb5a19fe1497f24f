#!/usr/bin/env python3
"""Grades a whole class (./sandbox grade-class): every submission with the grader, in parallel.

    grade_class.py --root REPO --grader GRADER SUBMISSIONS --out DIR [--roster CSV]
                   [--labs 1,2,...] [-j N] [--test-timeout S] [--student-timeout S] [--gl B]

SUBMISSIONS: a folder of one folder or .zip per student, or Gradescope's export (class_roster.py
says how submissions are found and matched to the roster). For each submission: its student
files are found (submission_files.py) and copied to DIR/students/<id>/submission, and the
grader grades them into DIR/students/<id> (results.json, report.html, ...) as a process of its
own, under a wall-clock limit for the whole submission (on expiry its whole process tree is
killed and the row says "grader failed: timed out"). Then DIR/grades.csv (GRADES_COLUMNS) and
DIR/class.html (class_report.py).

Resuming: DIR/students/<id>/grade-class.json keeps the key of what was graded: a sha256 of the
staged files (paths and bytes), the collector's notes, the grader's binaries (its version),
the labs and the options that change a grade. A run skips a student whose key is unchanged
and whose grading succeeded, and regrades the others.

No submission stops the run: whatever one does costs only its own row. Exit 0 when every
submission was graded or skipped, 1 when the grader failed for some, 2 for bad arguments.
Debian's python3 (and python3-yaml for Gradescope's export) only.
"""
import argparse
import concurrent.futures
import csv
import hashlib
import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import class_report  # noqa: E402
import class_roster  # noqa: E402
import safe_text  # noqa: E402
import submission_files  # noqa: E402

# The columns of grades.csv: then one per lab (its folder name, points), then these.
ID_COLUMNS = ("student_id", "name", "email")
TOTAL_COLUMNS = ("total", "max_score", "status", "missing_files", "notes", "report")
STATE_FILE = "grade-class.json"
# DIR/.staging/<id>: a submission's files while they are copied, then moved to students/<id>.
STAGING_FOLDER = ".staging"
# What one submission graded at once may need: the grader, its GL worker (llvmpipe renders with
# a thread per core) and the compiler of a student's C++ (g++ of a lab with GLM, about 1 GiB).
JOB_MEMORY_BYTES = 2 * 1024 ** 3
STATE_VERSION = 1  # of grade-class.json; another makes every student be regraded
DEFAULT_TEST_TIMEOUT = 10.0
# The whole submission's limit: start-up, then a few hung tests per lab (a hang costs the
# test time-out once per function). Only a grader that itself hangs reaches it.
STUDENT_BASE_SECONDS = 120.0
HANGS_PER_LAB = 8
USAGE_ERROR = 2


class Usage(Exception):
    pass


def graded_labs(root):
    """{lab number: its folder name} of every lab with student files."""
    labs = {}
    for path in submission_files.student_files(root, None):
        folder = path.split("/")[1]
        labs[int(folder.split("_", 1)[0])] = folder
    return dict(sorted(labs.items()))


def parse_labs(text, known):
    labs = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        if not part.isdigit() or int(part) not in known:
            raise Usage(f"--labs {text}: no graded lab {part!r} (graded labs: {', '.join(map(str, known))})")
        labs.append(int(part))
    if not labs:
        raise Usage(f"--labs {text!r}: expected lab numbers such as 1,2,4")
    return sorted(set(labs))


def safe_name(text, taken):
    """A folder name for DIR/students/ from a student id, not yet in `taken`."""
    name = re.sub(r"[^A-Za-z0-9._@+-]", "_", text).lstrip(".") or "student"
    candidate, n = name, 2
    while candidate.lower() in taken:
        candidate, n = f"{name}-{n}", n + 1
    taken.add(candidate.lower())
    return candidate


def available_memory():
    """MemAvailable of /proc/meminfo in bytes, or None where it cannot be read."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


def capped_jobs(requested, cores=None, memory=None):
    """-j N (None: as many as the machine takes), at most the cores this process may run on
    and MemAvailable / JOB_MEMORY_BYTES (at least 1); says so on stderr when it lowers N."""
    cores = cores if cores is not None else len(os.sched_getaffinity(0))
    memory = memory if memory is not None else available_memory()
    by_memory = max(1, memory // JOB_MEMORY_BYTES) if memory is not None else cores
    limit = max(1, min(cores, by_memory))
    if requested is not None and requested > limit:
        gib = f"{memory / 1024 ** 3:.1f} GiB" if memory is not None else "unknown"
        print(f"grade-class: -j {requested} lowered to {limit}: this machine has {cores} cores and {gib} of "
              f"memory available, at {JOB_MEMORY_BYTES / 1024 ** 3:g} GiB a job", file=sys.stderr)
    return limit if requested is None else min(requested, limit)


def files_digest(folder):
    """sha256 of the paths and bytes of every file below `folder`."""
    h = hashlib.sha256()
    for top, dirs, names in os.walk(folder):
        dirs.sort()
        for name in sorted(names):
            path = os.path.join(top, name)
            h.update(os.path.relpath(path, folder).encode() + b"\0")
            with open(path, "rb") as f:
                h.update(hashlib.sha256(f.read()).digest())
    return h.hexdigest()


def grader_version(grader):
    """sha256 of the grader's binaries: the grader and its GL worker beside it."""
    h = hashlib.sha256()
    for path in (grader, os.path.join(os.path.dirname(grader), "grader_gl_worker")):
        if os.path.isfile(path):
            with open(path, "rb") as f:
                for chunk in iter(lambda: f.read(1 << 20), b""):
                    h.update(chunk)
    return h.hexdigest()


def descendants(pid):
    """pid and every process below it (by parent pid)."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="utf-8", errors="replace") as f:
                parent = int(f.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        children.setdefault(parent, []).append(int(entry))
    found, todo = [], [pid]
    while todo:
        p = todo.pop()
        if p not in found:
            found.append(p)
            todo += children.get(p, [])
    return found


def kill_tree(pid):
    """Stops the whole tree first (so that nothing forks or escapes meanwhile), then kills it."""
    stopped = set()
    for _ in range(50):
        tree = set(descendants(pid)) - stopped
        if not tree:
            break
        for p in tree:
            try:
                os.kill(p, signal.SIGSTOP)
            except (ProcessLookupError, PermissionError):
                pass
        stopped |= tree
    for p in stopped:
        try:
            os.kill(p, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass


class Progress:
    """done/total, elapsed, time left (from the median so far): one line redrawn in place on a
    terminal, a line per submission otherwise."""

    def __init__(self, total, jobs, stream=sys.stderr):
        self.total, self.jobs, self.stream = total, jobs, stream
        self.done, self.skipped, self.failed = 0, 0, 0
        self.durations, self.start = [], time.monotonic()
        self.tty = stream.isatty()
        self.lock = threading.Lock()

    @staticmethod
    def clock(seconds):
        seconds = int(round(seconds))
        return f"{seconds // 60}:{seconds % 60:02d}"

    def update(self, label, outcome, seconds, skipped):
        with self.lock:
            self.done += 1
            self.skipped += skipped
            self.failed += outcome.startswith("grader failed")
            if not skipped:
                self.durations.append(seconds)
            elapsed = time.monotonic() - self.start
            left = self.total - self.done
            estimate = statistics.median(self.durations) * left / self.jobs if self.durations else 0.0
            label, outcome = safe_text.terminal_text(label), safe_text.terminal_text(outcome)  # its own \r only
            head = f"[{self.done}/{self.total}] elapsed {self.clock(elapsed)}, left ~{self.clock(estimate)}"
            if self.tty:
                width = 30
                bar = "#" * (width * self.done // max(1, self.total))
                self.stream.write(f"\r\033[K{bar:<{width}} {head}  {label[:30]}: {outcome[:40]}")
                if self.done == self.total:
                    self.stream.write("\n")
            else:
                took = "" if skipped else f" ({seconds:.1f} s)"
                self.stream.write(f"{head}  {label}: {outcome}{took}\n")
            self.stream.flush()


class Grader:
    """Stages and grades one submission at a time (several threads share one)."""

    def __init__(self, args, labs, version):
        self.args, self.labs, self.version = args, labs, version
        self.running = {}  # pid -> Popen
        self.lock = threading.Lock()
        self.stopping = False

    def key(self, submission_dir, notes):
        h = hashlib.sha256()
        parts = [f"state {STATE_VERSION}", f"grader {self.version}", f"labs {self.labs}",
                 f"test-timeout {self.args.test_timeout}", f"gl {self.args.gl or ''}",
                 f"files {files_digest(submission_dir)}", "notes " + "\n".join(notes)]
        h.update("\n".join(parts).encode())
        return h.hexdigest()

    def grade(self, name, submission):
        """The state of DIR/students/<name> after grading `submission` (or finding it graded)."""
        out = os.path.join(self.args.out, "students", name)
        # Beside students/, not in it: no student's folder name can be another's staging.
        staging = os.path.join(self.args.out, STAGING_FOLDER, name)
        start = time.monotonic()
        try:
            if os.path.exists(staging):
                shutil.rmtree(staging)
            os.makedirs(staging)  # and STAGING_FOLDER, the first time
            found = submission_files.collect(self.args.root, set(self.labs), submission.source,
                                             os.path.join(staging, "submission"))
            os.makedirs(os.path.join(staging, "submission"), exist_ok=True)
            notes = submission.notes + found["notes"]
            key = self.key(os.path.join(staging, "submission"), notes)
            old = read_state(out)
            if old.get("key") == key and old.get("status") == "graded" and \
                    os.path.isfile(os.path.join(out, "results.json")):
                shutil.rmtree(staging)
                return dict(old, skipped=True)
            if os.path.exists(out):
                shutil.rmtree(out)
            os.rename(staging, out)
        except Exception as e:  # noqa: BLE001 (whatever a submission does, the run goes on)
            shutil.rmtree(staging, ignore_errors=True)
            return {"status": f"grader failed: its files could not be read ({e})", "seconds": 0.0,
                    "skipped": False, "labs_submitted": [], "missing": [], "notes": submission.notes}
        notes_file = os.path.join(out, "notes.txt")
        with open(notes_file, "w", encoding="utf-8") as f:
            f.write("".join(n.replace("\n", " ") + "\n" for n in notes))
        submitted = sorted({int(p.split("/")[1][:2]) for p in found["found"]})
        state = {"version": STATE_VERSION, "key": key, "labs": self.labs, "labs_submitted": submitted,
                 "missing": found["missing"], "notes": notes, "source": submission.label}
        state["status"] = self.run_grader(out, notes_file)
        state["seconds"] = round(time.monotonic() - start, 2)
        with open(os.path.join(out, STATE_FILE), "w", encoding="utf-8") as f:
            json.dump(state, f, indent=2)
        return dict(state, skipped=False)

    def run_grader(self, out, notes_file):
        command = [self.args.grader, "--submission", os.path.join(out, "submission"), "--out", out,
                   "--test-timeout", f"{self.args.test_timeout:g}", "--notes", notes_file]
        for lab in self.labs:
            command += ["--lab", str(lab)]
        if self.args.gl:
            command += ["--gl", self.args.gl]
        limit = self.args.student_timeout
        with open(os.path.join(out, "grader.log"), "wb") as log:
            with self.lock:
                if self.stopping:
                    return "grader failed: the run was interrupted"
                proc = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                        start_new_session=True)
                self.running[proc.pid] = proc
            try:
                proc.wait(timeout=limit)
                timed_out = False
            except subprocess.TimeoutExpired:
                kill_tree(proc.pid)
                proc.wait()
                timed_out = True
            finally:
                with self.lock:
                    self.running.pop(proc.pid, None)
        if timed_out:
            return f"grader failed: timed out after {limit:g} s"
        if self.stopping:
            return "grader failed: the run was interrupted"
        results = read_json(os.path.join(out, "results.json"))
        if proc.returncode != 0 or not isinstance(results, dict) or not isinstance(results.get("tests"), list):
            with open(os.path.join(out, "grader.log"), encoding="utf-8", errors="replace") as f:
                last = ([line.strip() for line in f if line.strip()] or ["no output"])[-1]
            return f"grader failed: exit code {proc.returncode}: {last[:200]}"
        return "graded"

    def stop(self):
        with self.lock:
            self.stopping = True
            running = list(self.running.values())
        for proc in running:
            kill_tree(proc.pid)


def interrupted(signum, frame):
    raise KeyboardInterrupt


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def read_state(out):
    state = read_json(os.path.join(out, STATE_FILE))
    return state if isinstance(state, dict) and state.get("version") == STATE_VERSION else {}


def lab_points(results, lab_names):
    """{lab folder: (score, max)} from a results.json."""
    points = {}
    for t in results.get("tests", []):
        tags = t.get("tags") or [""]
        if tags[0] in lab_names:
            score, top = points.get(tags[0], (0, 0))
            points[tags[0]] = (score + (t.get("score") or 0), top + (t.get("max_score") or 0))
    return points


def number(x):
    return int(x) if float(x).is_integer() else round(float(x), 2)


def write_grades(path, rows, lab_names, lab_max):
    with open(path, "w", encoding="utf-8", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(ID_COLUMNS) + lab_names + list(TOTAL_COLUMNS))
        for r in rows:
            # Every text cell: a student's id, name, a file name in a note, a grader's message.
            cell = safe_text.csv_cell
            w.writerow([cell(r["id"]), cell(r["name"]), cell(r["email"])] +
                       ["" if r["points"] is None else number(r["points"].get(lab, (0, 0))[0]) for lab in lab_names] +
                       ["" if r["points"] is None else number(r["total"]),
                        number(sum(lab_max.get(lab, 0) for lab in lab_names)) if lab_max else "",
                        cell(r["status"]), r["missing_files"], cell("; ".join(r["notes"])), cell(r["report"])])


def parse_arguments(argv):
    p = argparse.ArgumentParser(prog="./sandbox grade-class", description=__doc__.split("\n\n")[0])
    p.add_argument("submissions", help="a folder of one folder or .zip per student, or Gradescope's export")
    p.add_argument("--out", required=True, help="where grades.csv, class.html and students/ go")
    p.add_argument("--roster", help="a CSV of the class (an id column: sid, student_id, id, github_username, "
                                    "roster_identifier or login; name, or first and last name; email)")
    p.add_argument("--labs", help="lab numbers, e.g. 1,2,3 (default: every graded lab)")
    p.add_argument("-j", "--jobs", help="submissions graded at once (default and at most: the number of cores, "
                                        "and the available memory / JOB_MEMORY_BYTES, 2 GiB)")
    p.add_argument("--test-timeout", default=str(DEFAULT_TEST_TIMEOUT),
                   help=f"seconds per graded test (default {DEFAULT_TEST_TIMEOUT:g}); a hang costs it")
    p.add_argument("--student-timeout", help="wall-clock seconds for one submission (default: "
                                             f"{STUDENT_BASE_SECONDS:g} + labs x {HANGS_PER_LAB} x test time-out)")
    p.add_argument("--gl", help="the grader's GL back-end (egl or osmesa)")
    p.add_argument("--root", default=os.path.dirname(HERE), help="the instructor's repository")
    p.add_argument("--grader", help="the grader (default: ROOT/build/bin/grader)")
    a = p.parse_args(argv)
    a.root = os.path.abspath(a.root)
    known = graded_labs(a.root)
    a.labs = parse_labs(a.labs, known) if a.labs is not None else list(known)
    a.lab_names = [known[lab] for lab in a.labs]

    def positive(option, text, kind):
        try:
            value = kind(text)
        except (TypeError, ValueError):
            value = 0
        if value <= 0:
            raise Usage(f"{option} {text}: expected a {'whole ' if kind is int else ''}number above 0")
        return value

    a.jobs = capped_jobs(positive("-j", a.jobs, int) if a.jobs is not None else None)
    a.test_timeout = positive("--test-timeout", a.test_timeout, float)
    a.student_timeout = positive("--student-timeout", a.student_timeout, float) if a.student_timeout else \
        STUDENT_BASE_SECONDS + len(a.labs) * HANGS_PER_LAB * a.test_timeout
    if not os.path.exists(a.submissions):
        raise Usage(f"SUBMISSIONS {a.submissions}: no such folder or zip")
    if os.path.isfile(a.submissions) and not a.submissions.lower().endswith(".zip"):
        raise Usage(f"SUBMISSIONS {a.submissions}: expected a folder or a .zip")
    if a.roster is not None and not os.path.isfile(a.roster):
        raise Usage(f"--roster {a.roster}: no such file")
    a.grader = os.path.abspath(a.grader or os.path.join(a.root, "build", "bin", "grader"))
    if not os.access(a.grader, os.X_OK):
        raise Usage(f"--grader {a.grader}: not an executable (build it: ./sandbox grade-class builds it)")
    a.out = os.path.abspath(a.out)
    a.submissions = os.path.abspath(a.submissions)
    if a.out == a.submissions or a.out.startswith(a.submissions + os.sep):
        raise Usage(f"--out {a.out}: must not be inside SUBMISSIONS")
    return a


def grade_class(a):
    start = time.monotonic()
    os.makedirs(os.path.join(a.out, "students"), exist_ok=True)
    roster = class_roster.read_roster(a.roster) if a.roster else None
    submissions, input_notes = class_roster.find_submissions(a.submissions, os.path.join(a.out, "input"))
    rows = class_roster.match(roster, submissions)
    for note in input_notes:
        print(f"grade-class: {safe_text.terminal_text(note)}", file=sys.stderr)

    # One folder per submission graded, named after its (first) student.
    taken, folder_of = set(), {}
    for row in rows:
        if row.submission is not None and id(row.submission) not in folder_of:
            folder_of[id(row.submission)] = safe_name(row.student.id, taken)
    units = [(folder_of[id(s)], s) for s in {id(r.submission): r.submission for r in rows if r.submission}.values()]
    print(f"grade-class: {len(units)} submissions, {len(rows)} students, labs {','.join(map(str, a.labs))}, "
          f"{a.jobs} at once -> {a.out}", file=sys.stderr)

    version = grader_version(a.grader)
    grader = Grader(a, a.labs, version)
    progress = Progress(len(units), a.jobs)
    states = {}

    def one(unit):
        name, submission = unit
        state = grader.grade(name, submission)
        progress.update(name, "unchanged, skipped" if state.get("skipped") else state["status"],
                        state.get("seconds", 0.0), bool(state.get("skipped")))
        return name, state

    pool = concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs)
    signal.signal(signal.SIGTERM, interrupted)  # as Ctrl-C: the graders are stopped, not left behind
    try:
        for name, state in pool.map(one, units):
            states[name] = state
    except KeyboardInterrupt:
        grader.stop()
        pool.shutdown(wait=True, cancel_futures=True)
        print("\ngrade-class: interrupted; a new run goes on where this one stopped", file=sys.stderr)
        return 130
    pool.shutdown()
    try:
        os.rmdir(os.path.join(a.out, STAGING_FOLDER))  # empty unless a grading failed
    except OSError:
        pass

    # The rows, with each lab's points; a lab's maximum from any results.json.
    lab_max, table = {}, []
    results_of = {}
    for name, state in states.items():
        results = read_json(os.path.join(a.out, "students", name, "results.json")) \
            if state["status"] == "graded" else None
        results_of[name] = results if isinstance(results, dict) else None
        for lab, (_, top) in lab_points(results_of[name] or {}, a.lab_names).items():
            lab_max[lab] = max(lab_max.get(lab, 0), top)
    for row in rows:
        name = folder_of.get(id(row.submission)) if row.submission else None
        state = states.get(name, {})
        entry = {"id": row.student.id, "name": row.student.name, "email": row.student.email,
                 "folder": name, "notes": list(row.notes), "missing_files": "", "report": "",
                 "labs_submitted": state.get("labs_submitted", [])}
        if row.submission is None:
            entry.update(status="no submission", points={lab: (0, lab_max.get(lab, 0)) for lab in a.lab_names},
                         total=0, missing_files="")
        else:
            results = results_of.get(name)
            status = state.get("status", "grader failed: not graded")
            if status == "graded" and not row.on_roster:
                status = "not on the roster"
            entry["status"] = status
            entry["notes"] += state.get("notes", [])
            entry["missing_files"] = len(state.get("missing", []))
            if state.get("missing"):
                entry["notes"].append("missing: " + ", ".join(state["missing"]))
            if results is not None:
                entry["points"] = lab_points(results, a.lab_names)
                entry["total"] = sum(score for score, _ in entry["points"].values())
                entry["report"] = f"students/{name}/report.html"
            else:
                entry.update(points=None, total=None)
        table.append(entry)

    write_grades(os.path.join(a.out, "grades.csv"), table, a.lab_names, lab_max)
    class_report.write(a.out, table, a.lab_names, lab_max, results_of)
    graded = sum(1 for s in states.values() if s["status"] == "graded")
    skipped = sum(1 for s in states.values() if s.get("skipped"))
    failed = [n for n, s in states.items() if s["status"] != "graded"]
    missing = sum(1 for r in table if r["status"] == "no submission")
    durations = [s.get("seconds", 0.0) for s in states.values() if not s.get("skipped")]
    median = f", median {statistics.median(durations):.1f} s per submission" if durations else ""
    print(f"grade-class: {graded} graded ({skipped} unchanged since the last run, skipped), {len(failed)} grader "
          f"failures, {missing} with no submission; {time.monotonic() - start:.1f} s{median}", file=sys.stderr)
    for name in failed:
        print(safe_text.terminal_text(f"grade-class: {name}: {states[name]['status']}"), file=sys.stderr)
    print(f"wrote {os.path.join(a.out, 'grades.csv')}, {os.path.join(a.out, 'class.html')}, "
          f"{os.path.join(a.out, 'students')}/<id>/report.html")
    return 1 if failed else 0


def main(argv):
    try:
        a = parse_arguments(argv)
        return grade_class(a)
    except (Usage, class_roster.RosterError) as e:
        print(f"grade-class: {e}", file=sys.stderr)
        return USAGE_ERROR


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
