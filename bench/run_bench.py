#!/usr/bin/env python3
"""Lab 00 through the framework against bench/bare_hello (the same work in plain GL).

    python3 bench/run_bench.py --build BUILD_DIR [--runs N]
    python3 bench/run_bench.py --build BUILD_DIR --class [--class-size N] [--class-size-all N]
    python3 bench/run_bench.py --build BUILD_DIR --views [--labs 1,2] [--frames N] [--smoke]

For each headless back-end it runs both programs with SANDBOX_TIMINGS=1 and no DISPLAY:
the default headless run (512x512, 1 frame, 3 views; wall time measured here), then
--frames 60 at 512x512 and at 1280x720. Framework and bare runs alternate so that drift hits
both. It prints medians and the ratios framework/bare next to the goals, and the largest
channel difference between the two programs' PNGs. Exit 0 unless a program fails to run.
With --class, only ./sandbox grade-class on generated classes (bench/make_class.py): 100
submissions of labs 01-04 (goal: the whole run in at most 10 minutes, -j 2) and 20 of labs
01-08, each with the whole run and the median per submission.
With --views, only the window: every view of every lab (or of --labs) at 1280x720 in a GLFW
window on an Xvfb of its own, the reference solutions, the panel shown, --no-check; per view
the median loop period (fps), render+panel and the panel alone (each ended by glFinish), the
panel's cost (the panel alone less ImGui's empty frame with --no-panel), and the period with
the panel hidden, when the scene takes the whole window instead of the part beside the panel;
the goals of issue 13 beside them. --smoke: one view, a few frames (the ctest bench.views_smoke).
"""
import argparse
import json
import os
import re
import resource
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import zlib

BACKENDS = ("osmesa", "egl")
VIEWS = ("color", "no_depth", "depth")
SCENARIOS = {  # name -> extra arguments
    "default": [],
    "512": ["--size", "512x512", "--frames", "60"],
    "720p": ["--size", "1280x720", "--frames", "60"],
}
TIMING_LINE = re.compile(r"^timing (\w+) ([-+0-9.eE]+)\s*$")
TIMINGS = ("context_ms", "setup_ms", "frame_ms", "total_ms")
TIMEOUT_S = 300
# (label, scenario, timing name or "wall", goal for framework/bare or None)
ROWS = (
    ("context creation ms", "default", "context_ms", None),
    ("setup (compile+link) ms", "default", "setup_ms", None),
    ("ms/frame 512x512", "512", "frame_ms", 1.05),
    ("ms/frame 1280x720", "720p", "frame_ms", 1.05),
    ("whole run, wall ms", "default", "wall", 1.2),
    ("  in-process total_ms", "default", "total_ms", None),
    ("  CPU user+sys ms", "default", "cpu", None),
)


class RunFailed(Exception):
    pass


def run_once(command, env):
    """Runs one program; returns (wall ms, {timing: ms}, other stderr lines). The timings also
    get "cpu": the process's user + system CPU time (all threads), which another job on the
    machine disturbs less than wall time."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    try:
        done = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, timeout=TIMEOUT_S)
    except (OSError, subprocess.TimeoutExpired) as error:
        raise RunFailed(f"{' '.join(command)}: {error}")
    wall = (time.perf_counter() - start) * 1000.0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime) * 1000.0
    if done.returncode != 0:
        raise RunFailed(f"{' '.join(command)} exited with {done.returncode}:\n{done.stderr.rstrip()}")
    timings, other = {}, []
    for line in done.stderr.splitlines():
        match = TIMING_LINE.match(line)
        if match:
            timings[match.group(1)] = float(match.group(2))
        elif line.strip():
            other.append(line)
    missing = [t for t in TIMINGS if t not in timings]
    if missing:
        raise RunFailed(f"{' '.join(command)} printed no timing line for {', '.join(missing)} "
                        f"(is SANDBOX_TIMINGS=1 supported?); stderr:\n{done.stderr.rstrip()}")
    timings["cpu"] = cpu
    return wall, timings, other


def read_png(path):
    """(width, height, RGBA bytes top row first) of an 8-bit RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    width, height, depth, colour_type, _, _, interlace = header
    if (depth, colour_type, interlace) != (8, 6, 0):
        raise ValueError(f"{path}: only 8-bit RGBA non-interlaced PNGs are read here")
    raw = zlib.decompress(b"".join(idat))
    stride, bpp = width * 4, 4
    out, prev = bytearray(), bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if kind == 1:
            for i in range(bpp, stride):
                row[i] = (row[i] + row[i - bpp]) & 255
        elif kind == 2:
            row = bytearray((a + b) & 255 for a, b in zip(row, prev))
        elif kind == 3:
            for i in range(stride):
                left = row[i - bpp] if i >= bpp else 0
                row[i] = (row[i] + ((left + prev[i]) >> 1)) & 255
        elif kind == 4:
            for i in range(stride):
                a = row[i - bpp] if i >= bpp else 0
                b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += row
        prev = row
    return width, height, bytes(out)


def max_difference(path_a, path_b):
    wa, ha, a = read_png(path_a)
    wb, hb, b = read_png(path_b)
    if (wa, ha) != (wb, hb):
        return f"sizes differ ({wa}x{ha} vs {wb}x{hb})"
    return max(abs(x - y) for x, y in zip(a, b)) if a != b else 0


def median(values):
    return statistics.median(values) if values else float("nan")


def bench_backend(backend, programs, runs, env, scratch):
    """{(program, scenario): [(wall, timings), ...]} for one back-end."""
    def command(program, scenario):
        out_dir = os.path.join(scratch, backend, program, scenario)
        os.makedirs(out_dir, exist_ok=True)
        return programs[program] + ["--gl", backend, "--out-dir", out_dir] + SCENARIOS[scenario]

    # Warm-up (page cache, shader cache, CPU frequency); its PNGs are compared below.
    for program in programs:
        _, _, other = run_once(command(program, "default"), env)
        for line in other:
            print(f"  note: {program} ({backend}) printed: {line}")
    results = {(p, s): [] for p in programs for s in SCENARIOS}
    names = list(programs)
    for run in range(runs):
        order = names if run % 2 == 0 else names[::-1]  # framework first, then bare first, ...
        for scenario in SCENARIOS:
            for program in order:
                wall, timings, _ = run_once(command(program, scenario), env)
                results[(program, scenario)].append((wall, timings))
        print(f"  {backend}: run {run + 1}/{runs} done", file=sys.stderr, flush=True)

    differences = {}
    for view in VIEWS:
        a = os.path.join(scratch, backend, "framework", "default", view + ".png")
        b = os.path.join(scratch, backend, "bare", "default", view + ".png")
        try:
            differences[view] = max_difference(a, b)
        except (OSError, ValueError, TypeError) as error:
            differences[view] = f"not compared ({error})"
    return results, differences


def report(backend, results, differences, runs):
    def values(program, scenario, name):
        samples = results[(program, scenario)]
        return [wall if name == "wall" else timings[name] for wall, timings in samples]

    print(f"\n== {backend}: medians of {runs} runs (ms; min-max in brackets) ==")
    header = f"{'':26} {'framework':>24} {'bare':>24} {'fw/bare':>8}  goal"
    print(header)
    print("-" * len(header))
    for label, scenario, name, goal in ROWS:
        fw, bare = values("framework", scenario, name), values("bare", scenario, name)
        mf, mb = median(fw), median(bare)
        ratio = mf / mb if mb > 0 else float("nan")
        def cell(v, m):
            digits = 2 if max(v) < 10 else 1
            return f"{m:8.{digits}f} [{min(v):.{digits}f}-{max(v):.{digits}f}]"
        verdict = ""
        if goal is not None:
            verdict = f"<= {goal:.2f} " + ("met" if ratio <= goal else "MISSED")
        print(f"{label:26} {cell(fw, mf):>24} {cell(bare, mb):>24} {ratio:8.2f}  {verdict}")
    shown = ", ".join(f"{view} {diff}" for view, diff in differences.items())
    print(f"PNG max channel difference framework vs bare (default run, 0..255): {shown}")


GRADING_LABS = ("1", "2", "3", "4", "5", "6", "7", "8")
GRADING_GOAL_S = 10.0
# Each lab graded alone, contained: issues 8-11's goals for labs 05-08 (None: none stated).
LAB_GOALS_S = {"1": None, "2": None, "3": None, "4": None, "5": 3.0, "6": 3.0, "7": 3.0, "8": 5.0}
# Frame times of the newest labs' views at 1280x720 (reference solutions, llvmpipe), with the
# goals the issues state (ms per frame; None: none stated). Issue 11: >= 30 fps with a 2048^2 map
# and PCSS; the views that draw PCSS are soft and ray_traced.
VIEW_FRAMES = 20
VIEW_GOALS_MS = {
    "07_bump_mapping": {},
    "08_shadow_mapping": {"soft": 1000.0 / 30.0, "ray_traced": 1000.0 / 30.0},
}
# Grading is at most this much slower than the grader before it (--baseline-grader): issue 7's
# 1.5 for containment, 1.2 for the jail's hardening (issue 22).
CONTAINMENT_GOAL_RATIO = 1.2


def time_grader(grader, env, runs, scratch, labs=GRADING_LABS):
    command = [grader, "--solution", "--out", os.path.join(scratch, "grade")]
    for lab in labs:
        command += ["--lab", lab]
    walls = []
    for _ in range(runs):
        start = time.perf_counter()
        done = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              timeout=TIMEOUT_S)
        if done.returncode != 0:
            raise RunFailed(f"{' '.join(command)} exited with {done.returncode}:\n{done.stderr.rstrip()}")
        walls.append(time.perf_counter() - start)
    return walls


def bench_grading(build, runs, env, scratch, baseline):
    """Grading every lab with the reference solutions, wall time per back-end and containment
    (goal: at most 10 s on this 2-core machine); with --baseline-grader, the same with an older
    grader (the one before containment, say), runs alternating so that drift hits both."""
    grader = os.path.join(build, "bin", "grader")
    if not os.access(grader, os.X_OK):
        print(f"\n(grading not measured: {grader} is missing)")
        return
    cases = [("contained (default)", grader, {}), ("uncontained", grader, {"SANDBOX_CONTAINMENT": "none"})]
    if os.geteuid() == 0:
        cases.insert(1, ("dropped-user", grader, {"SANDBOX_CONTAINMENT": "dropped-user"}))
    if baseline:
        cases.append(("baseline grader", baseline, {}))
    print(f"\n== grading labs {', '.join(GRADING_LABS)} with the solutions: median of {runs} runs ==")
    for backend in BACKENDS:
        walls = {label: [] for label, _, _ in cases}
        for _ in range(runs):
            for label, program, extra in cases:
                walls[label] += time_grader(program, dict(env, SANDBOX_GL=backend, **extra), 1, scratch)
        reference = "baseline grader" if baseline else "uncontained"
        for label, _, _ in cases:
            m = median(walls[label])
            ratio = m / median(walls[reference])
            goal = ""
            if label == "contained (default)":
                verdict = "met" if m <= GRADING_GOAL_S else "MISSED"
                goal = f"   goal <= {GRADING_GOAL_S:.0f} s {verdict}"
                if baseline:
                    verdict = "met" if ratio <= CONTAINMENT_GOAL_RATIO else "MISSED"
                    goal += f"; <= {CONTAINMENT_GOAL_RATIO}x the baseline {verdict}"
            print(f"  {backend:7s} {label:20s} {m:6.2f} s [{min(walls[label]):.2f}-{max(walls[label]):.2f}]"
                  f"  x{ratio:.2f} of {reference}{goal}")


def bench_each_lab(build, runs, env, scratch):
    """Each lab graded alone with the solutions, contained (the default), per back-end."""
    grader = os.path.join(build, "bin", "grader")
    if not os.access(grader, os.X_OK):
        return
    print(f"\n== grading one lab alone, contained, with the solutions: median of {runs} runs ==")
    for backend in BACKENDS:
        for lab, goal in LAB_GOALS_S.items():
            walls = time_grader(grader, dict(env, SANDBOX_GL=backend), runs, scratch, (lab,))
            m = median(walls)
            verdict = "" if goal is None else f"   goal <= {goal:.0f} s " + ("met" if m <= goal else "MISSED")
            print(f"  {backend:7s} lab {lab:2s} {m:6.2f} s [{min(walls):.2f}-{max(walls):.2f}]{verdict}")


def lab_views(program):
    done = subprocess.run([program, "--list-views"], stdout=subprocess.PIPE, text=True, timeout=TIMEOUT_S, check=True)
    return [line.split()[0] for line in done.stdout.splitlines() if line.strip()]


def bench_views(build, runs, env, scratch):
    """Median frame time of every view of labs 07 and 08 at 1280x720, per back-end (the window's
    size; headless, so no swap): what a student's window costs on this CPU."""
    print(f"\n== frame times at 1280x720 with the solutions: median of {VIEW_FRAMES} frames, median of {runs} runs ==")
    for lab, goals in VIEW_GOALS_MS.items():
        program = os.path.join(build, "bin", lab)
        if not os.access(program, os.X_OK):
            continue
        for backend in BACKENDS:
            for view in lab_views(program):
                command = [program, "--headless", "--solution", "--view", view, "--size", "1280x720",
                           "--frames", str(VIEW_FRAMES), "--out", os.path.join(scratch, "view.png")]
                frames = [run_once(command, dict(env, SANDBOX_GL=backend))[1]["frame_ms"] for _ in range(runs)]
                m = median(frames)
                goal = goals.get(view)
                verdict = "" if goal is None else f"   goal <= {goal:.1f} ms " + ("met" if m <= goal else "MISSED")
                print(f"  {backend:7s} {lab} {view:16s} {m:7.1f} ms{verdict}")


# Issue 12: a class of 100 submissions of labs 01-04 graded in at most 10 minutes here (-j 2).
CLASS_SIZE, CLASS_LABS, CLASS_GOAL_S = 100, "1,2,3,4", 600.0
CLASS_SIZE_ALL, CLASS_LABS_ALL = 20, "1,2,3,4,5,6,7,8"
CLASS_JOBS = 2
CLASS_TIMEOUT_S = 3600  # a hang of grade-class itself, not a speed limit


def bench_class(build, env, scratch, size, labs, goal):
    """A generated class (bench/make_class.py: correct, partial, broken, hanging, malicious and
    empty submissions) graded by ./sandbox grade-class -j 2: the whole run, the median per
    submission (each submission's own wall time, in its grade-class.json), per kind."""
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    grader = os.path.join(build, "bin", "grader")
    folder = os.path.join(scratch, f"class-{size}-{labs.replace(',', '')}")
    shutil.rmtree(folder, ignore_errors=True)  # a kept folder of an earlier run: graded afresh
    os.makedirs(folder)
    os.chmod(folder, 0o755)  # the jails' users pass through it, as through any folder of a grading machine
    out = os.path.join(folder, "graded")
    subprocess.run([sys.executable, os.path.join(here, "make_class.py"), os.path.join(folder, "class"), str(size),
                    "--labs", labs, "--graded-into", out], check=True, stdout=subprocess.DEVNULL, env=env)
    with open(os.path.join(folder, "class", "manifest.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    command = [sys.executable, os.path.join(root, "scripts", "grade_class.py"), "--root", root, "--grader", grader,
               os.path.join(folder, "class", "submissions"), "--out", out, "--labs", labs, "-j", str(CLASS_JOBS),
               "--roster", os.path.join(folder, "class", "roster.csv")]
    start = time.perf_counter()
    done = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=CLASS_TIMEOUT_S)
    wall = time.perf_counter() - start
    if done.returncode not in (0, 1):
        raise RunFailed(f"{' '.join(command)} exited with {done.returncode}:\n{done.stderr.rstrip()[-3000:]}")
    seconds, by_kind, failed = [], {}, []
    for sub in manifest["submissions"]:
        state_path = os.path.join(out, "students", sub["students"][0], "grade-class.json")
        with open(state_path, encoding="utf-8") as f:
            state = json.load(f)
        seconds.append(state["seconds"])
        by_kind.setdefault(sub["kind"], []).append(state["seconds"])
        if state["status"] != "graded":
            failed.append(f"{sub['students'][0]} ({sub['kind']}): {state['status']}")
    kinds = ", ".join(f"{k} {len(v)} x {median(v):.1f} s" for k, v in sorted(by_kind.items()))
    verdict = "" if goal is None else f"   goal <= {goal:.0f} s " + ("met" if wall <= goal else "MISSED")
    print(f"\n== grade-class: {size} generated submissions of labs {labs}, -j {CLASS_JOBS} ==")
    print(f"  whole run {wall:7.1f} s{verdict}")
    print(f"  per submission: median {median(seconds):.1f} s [{min(seconds):.1f}-{max(seconds):.1f}]; "
          f"{wall / size:.1f} s of the whole run each")
    print(f"  by kind (count x median): {kinds}")
    print(f"  grader failures: {len(failed)}" + "".join(f"\n    {f}" for f in failed))


# Issue 13: every view at 1280x720 in the window with the panel shown at >= 60 fps (08's PCSS
# views soft and ray_traced at >= 30, issue 11's goal), the panel adding at most 1 ms.
WINDOW_SIZE = "1280x720"
WINDOW_SCREEN = "1920x1080x24"  # the Xvfb screen: larger than the window
WINDOW_FRAMES = 120  # the first ones (llvmpipe compiling state variants) are not timed: app.cpp
FPS_GOAL, FPS_GOAL_BY_VIEW = 60.0, {("08_shadow_mapping", "soft"): 30.0, ("08_shadow_mapping", "ray_traced"): 30.0}
PANEL_GOAL_MS = 1.0
SMOKE_FRAMES = 8  # half warm-up (app.cpp), then one finished and one free frame at least
WINDOW_TIMINGS = ("period_ms", "frame_ms", "panel_ms")


def lab_programs(build, labs):
    """[(lab, program)] of BUILD/bin in lecture order; labs: None (all) or numbers ("1", "08")."""
    wanted = None if labs is None else {int(n) for n in labs.split(",") if n.strip()}
    found = []
    for name in sorted(os.listdir(os.path.join(build, "bin"))):
        if re.fullmatch(r"\d\d_\w+", name) and (wanted is None or int(name[:2]) in wanted):
            found.append((name, os.path.join(build, "bin", name)))
    return found


def window_timings(program, view, frames, panel, env, scratch):
    command = [program, "--gl", "glfw", "--solution", "--no-check", "--view", view, "--size", WINDOW_SIZE,
               "--frames", str(frames), "--out", os.path.join(scratch, "view.png")]
    if not panel:
        command.append("--no-panel")
    _, timings, _ = run_once(command, env)
    missing = [t for t in WINDOW_TIMINGS if t not in timings]
    if missing:
        raise RunFailed(f"{' '.join(command)} printed no {', '.join(missing)} (not in a window?)")
    return timings


def view_row(program, lab, view, frames, runs, env, scratch):
    """Medians over the runs of each timing with the panel shown, and of the period and the
    panel's time with it hidden (--no-panel: ImGui's empty frame); the two take turns."""
    shown, hidden = [], []
    for _ in range(runs):
        shown.append(window_timings(program, view, frames, True, env, scratch))
        hidden.append(window_timings(program, view, frames, False, env, scratch))
    row = {"lab": lab, "view": view}
    for name in WINDOW_TIMINGS:
        row[name] = median([t[name] for t in shown])
    row["period_no_panel_ms"] = median([t["period_ms"] for t in hidden])
    row["panel_hidden_ms"] = median([t["panel_ms"] for t in hidden])
    return row


def bench_window_views(build, labs, frames, runs, env, scratch, first_view_only=False):
    rows = []
    for lab, program in lab_programs(build, labs):
        views = lab_views(program)
        for view in views[:1] if first_view_only else views:
            rows.append(view_row(program, lab, view, frames, runs, env, scratch))
            print_window_row(rows[-1])
        if first_view_only:
            break
    return rows


WINDOW_HEADER = (f"{'lab':22} {'view':16} {'period':>7} {'fps':>6} {'render+':>8} {'panel':>6} {'hidden':>6} "
                 f"{'period':>7} {'panel':>6}  goal")
WINDOW_HEADER_2 = (f"{'':22} {'':16} {'ms':>7} {'':>6} {'panel ms':>8} {'ms':>6} {'ms':>6} "
                   f"{'no-pnl':>7} {'cost':>6}")


def panel_cost(row):
    """The panel's glFinish-ended time less that of ImGui's empty frame (--no-panel). The periods
    with and without it do not measure it: the shown panel also narrows the scene beside it."""
    return row["panel_ms"] - row["panel_hidden_ms"]


def print_window_row(row):
    fps = 1000.0 / row["period_ms"] if row["period_ms"] > 0 else float("inf")
    goal = FPS_GOAL_BY_VIEW.get((row["lab"], row["view"]), FPS_GOAL)
    verdicts = [f">= {goal:.0f} fps " + ("met" if fps >= goal else "MISSED")]
    if panel_cost(row) > PANEL_GOAL_MS:
        verdicts.append(f"panel > {PANEL_GOAL_MS:.0f} ms")
    print(f"{row['lab']:22} {row['view']:16} {row['period_ms']:7.2f} {fps:6.1f} {row['frame_ms']:8.2f} "
          f"{row['panel_ms']:6.2f} {row['panel_hidden_ms']:6.2f} {row['period_no_panel_ms']:7.2f} "
          f"{panel_cost(row):6.2f}  {'; '.join(verdicts)}", flush=True)


def main_views(args, build):
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, os.path.join(os.path.dirname(here), "tests", "window"))
    from xvfb import start_xvfb, stop_xvfb
    programs = lab_programs(build, args.labs)
    if not programs:
        print(f"run_bench: no lab programs in {build}/bin" + (f" for --labs {args.labs}" if args.labs else ""),
              file=sys.stderr)
        return 1
    frames = SMOKE_FRAMES if args.smoke else args.frames
    runs = args.runs or 1
    print(f"every view in a {WINDOW_SIZE} window (Xvfb), reference solutions, panel shown, --no-check; "
          f"{frames} frames, medians of {runs} run(s)")
    print("period: the loop's median period, swap included (fps = 1000/period); render+panel and panel: "
          "ended by glFinish;\nhidden: the panel's glFinish-ended time with --no-panel (ImGui's empty frame and "
          "the two glFinish); panel cost: panel - hidden;\nperiod no-pnl: with --no-panel, the scene the "
          "whole window wide (with the panel, it is drawn beside it)")
    print("load average at start: %.2f %.2f %.2f (on %d CPUs)" % (os.getloadavg() + (os.cpu_count() or 0,)))
    server = start_xvfb(WINDOW_SCREEN)
    try:
        env = dict(os.environ, SANDBOX_TIMINGS="1")
        env.pop("WAYLAND_DISPLAY", None)
        with tempfile.TemporaryDirectory(prefix="sandbox-bench-views-") as scratch:
            print(WINDOW_HEADER + "\n" + WINDOW_HEADER_2 + "\n" + "-" * len(WINDOW_HEADER))
            rows = bench_window_views(build, args.labs, frames, runs, env, scratch, first_view_only=args.smoke)
    except RunFailed as error:
        print(f"run_bench: {error}", file=sys.stderr)
        return 1
    finally:
        stop_xvfb(server)
    met = sum(1000.0 / r["period_ms"] >= FPS_GOAL_BY_VIEW.get((r["lab"], r["view"]), FPS_GOAL) for r in rows)
    print(f"\n{met} of {len(rows)} views meet their fps goal; the panel's cost, median over the views: "
          f"{median([panel_cost(r) for r in rows]):.2f} ms (panel - hidden, glFinish); "
          f"{sum(1000.0 / r['period_no_panel_ms'] >= FPS_GOAL_BY_VIEW.get((r['lab'], r['view']), FPS_GOAL) for r in rows)} "
          f"of {len(rows)} views meet it with the panel hidden (the whole window)")
    print("load average at the end: %.2f %.2f %.2f" % os.getloadavg())
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(rows, f, indent=1)
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True, help="the CMake build folder")
    parser.add_argument("--runs", type=int, help="measured runs per case (default 9; with --views 1)")
    parser.add_argument("--baseline-grader", help="an older build's bin/grader to time grading against")
    parser.add_argument("--class", dest="klass", action="store_true",
                        help=f"only grade-class: {CLASS_SIZE} generated submissions of labs {CLASS_LABS}, then "
                             f"{CLASS_SIZE_ALL} of labs {CLASS_LABS_ALL}")
    parser.add_argument("--class-size", type=int, default=CLASS_SIZE, help="submissions of labs 01-04")
    parser.add_argument("--class-size-all", type=int, default=CLASS_SIZE_ALL,
                        help="submissions of labs 01-08 (0: none)")
    parser.add_argument("--class-keep", help="grade the classes in this new folder and keep it (class.html, "
                                             "grades.csv), instead of a temporary one")
    parser.add_argument("--views", action="store_true",
                        help=f"only the window: every view at {WINDOW_SIZE}, the panel shown and hidden")
    parser.add_argument("--labs", help="with --views: these labs only, by number (1,2)")
    parser.add_argument("--frames", type=int, default=WINDOW_FRAMES,
                        help=f"with --views: frames per run (default {WINDOW_FRAMES})")
    parser.add_argument("--smoke", action="store_true", help="with --views: one view, a few frames")
    parser.add_argument("--json", help="with --views: also write the rows to this file")
    args = parser.parse_args()
    if args.runs is not None and args.runs < 1:
        parser.error("--runs must be at least 1")
    if args.frames < 2:
        parser.error("--frames must be at least 2")

    build = os.path.abspath(args.build)
    if args.views:
        return main_views(args, build)
    args.runs = args.runs or 9
    if args.klass:
        return main_class(args, build, {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")})
    # The lab programs live in BUILD/bin (cmake/Lab.cmake); BUILD/labs/00_hello in older trees.
    lab = next((p for p in (os.path.join(build, "bin", "00_hello"), os.path.join(build, "labs", "00_hello"))
                if os.path.isfile(p)), os.path.join(build, "bin", "00_hello"))
    programs = {
        "framework": [lab, "--headless"],
        "bare": [os.path.join(build, "bench", "bare_hello")],
    }
    for cmd in programs.values():
        if not os.access(cmd[0], os.X_OK):
            print(f"run_bench: {cmd[0]} is missing; build it first "
                  f"(cmake --build {args.build} --target 00_hello bare_hello)", file=sys.stderr)
            return 1

    env = dict(os.environ, SANDBOX_TIMINGS="1")
    for var in ("DISPLAY", "WAYLAND_DISPLAY"):
        env.pop(var, None)

    print(f"lab 00: framework ({programs['framework'][0]}) vs bare ({programs['bare'][0]})")
    print("cases: default headless run (512x512, 1 frame x 3 views); "
          "--frames 60 at 512x512 and 1280x720 (frame_ms: median frame, ended by glFinish)")
    print("load average at start: %.2f %.2f %.2f (on %d CPUs; a busy machine makes the numbers noisy)"
          % (os.getloadavg() + (os.cpu_count() or 0,)))
    try:
        with tempfile.TemporaryDirectory(prefix="sandbox-bench-") as scratch:
            for backend in BACKENDS:
                results, differences = bench_backend(backend, programs, args.runs, env, scratch)
                report(backend, results, differences, args.runs)
            bench_grading(build, args.runs, env, scratch, args.baseline_grader)
            bench_each_lab(build, args.runs, env, scratch)
            bench_views(build, args.runs, env, scratch)
    except RunFailed as error:
        print(f"run_bench: {error}", file=sys.stderr)
        return 1
    print("\nload average at the end: %.2f %.2f %.2f" % os.getloadavg())
    return 0


def main_class(args, build, env):
    print("load average at start: %.2f %.2f %.2f (on %d CPUs; a busy machine makes the numbers noisy)"
          % (os.getloadavg() + (os.cpu_count() or 0,)))
    try:
        scratch = os.path.abspath(args.class_keep) if args.class_keep else \
            tempfile.mkdtemp(prefix="sandbox-bench-class-", dir="/tmp")
        os.makedirs(scratch, exist_ok=True)
        os.chmod(scratch, 0o755)
        try:
            if args.class_size > 0:
                bench_class(build, env, scratch, args.class_size, CLASS_LABS,
                            CLASS_GOAL_S if args.class_size == CLASS_SIZE else None)
            if args.class_size_all > 0:
                bench_class(build, env, scratch, args.class_size_all, CLASS_LABS_ALL, None)
        finally:
            if args.class_keep:
                print(f"\nkept {scratch} (each class's graded/class.html and grades.csv)")
            else:
                shutil.rmtree(scratch, ignore_errors=True)
    except (RunFailed, subprocess.CalledProcessError, OSError) as error:
        print(f"run_bench: {error}", file=sys.stderr)
        return 1
    print("\nload average at the end: %.2f %.2f %.2f" % os.getloadavg())
    return 0


if __name__ == "__main__":
    sys.exit(main())
