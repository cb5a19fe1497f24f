#!/usr/bin/env python3
"""The window's panel under a virtual X server of its own (Xvfb -displayfd: no display
number to race other tests for).

Each check runs lab 01 in a GLFW window, drives it with xdotool (keys, clicks), takes the
window's picture with ImageMagick's `import` and compares it with the headless picture:
  panel_appears      the panel's area differs from the headless picture; beside it is the
                     headless picture of that area's size (the scene is laid out beside the
                     panel, not under it)
  hide_key           after H the window is the headless picture of the whole window
  frames_out         the --frames/--out picture (panel shown) is the headless picture
  shader_error       a broken shader shows its error (red text, bottom) over the last picture,
                     the terminal prints file:line; fixing the file clears it
  slider             a click at the left end of the intensity slider darkens the picture
  reference_switch   the starter is black; Y shows the reference (lit), Y the difference (the
                     grader's heat map and share of differing pixels, against an oracle made
                     here from the headless pictures), Y yours again
  light_drag         a right-drag of D pixels turns the light by D * 0.4 degrees about world +y
                     through the camera's target: the picture is the headless one with that light
  handout            in a handout (SANDBOX_ROOT: no solutions, a shipped reference image) Y shows
                     the shipped image, Y the difference from it
Usage: check_panel.py BIN_DIR SOURCE_ROOT (needs Xvfb, xdotool, ImageMagick)
"""
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

from xvfb import start_xvfb, stop_xvfb

BIN, ROOT = sys.argv[1], sys.argv[2]
LAB = "01_diffuse"
W, H = 480, 360
PANEL_WIDTH = 300        # common/app/panel.h kWidth
SCENE_W = W - PANEL_WIDTH  # the scene's width beside the shown panel
BORDER = 2               # the panel's border, drawn over the scene's first columns
CHANNEL_TOLERANCE = 24   # 8-bit levels
SAME_FRACTION = 0.005    # "the same": at most this share of pixels differ
DIFFERENT_FRACTION = 0.05
CHECK_TIMEOUT_S = 120  # the lab's public check, run by the window in the background
SETTLE_S = 1.5           # frames to render after a change (llvmpipe, a shared machine)
DIFFERENCE_S = 4         # a difference renders the lab twice afresh, after the state settled
GRADER_TOLERANCE = 3     # image/compare.h CompareOptions: channel levels, and a shift of
GRADER_SHIFT = 1         # this many pixels (both ways) still counts as a match
MARKED_LEVEL = 40        # a heat-map pixel brighter than this marks a differing pixel
SHARE_TOLERANCE = 0.005  # the window's share against the oracle's (GLX and EGL round alike)
DEGREES_PER_PIXEL = 0.4  # the window's orbit and light drag (app/window.cpp)
DRAG_PIXELS = 100
START_TIMEOUT_S = 60

failures = []


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + (": " + detail if detail else ""), flush=True)
    if not ok:
        failures.append(name)


def rgb(path, width=W):
    """The PNG's pixels as bytes, RGB, top row first."""
    out = subprocess.run(["convert", path, "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
    if len(out) != width * H * 3:
        raise RuntimeError(f"{path}: {len(out)} bytes, expected {width}x{H} RGB")
    return out


def beside_panel(picture):
    """A SCENE_W x H picture where the window shows it: right of the panel in a W x H one."""
    return b"".join(bytes(3 * PANEL_WIDTH) + picture[3 * SCENE_W * y:3 * SCENE_W * (y + 1)] for y in range(H))


def differing(a, b, x0=0, y0=0, x1=W, y1=H):
    """The share of pixels in the box that differ by more than the tolerance."""
    bad = 0
    for y in range(y0, y1):
        row = y * W * 3
        for x in range(x0, x1):
            i = row + 3 * x
            if max(abs(a[i] - b[i]), abs(a[i + 1] - b[i + 1]), abs(a[i + 2] - b[i + 2])) > CHANNEL_TOLERANCE:
                bad += 1
    return bad / float((x1 - x0) * (y1 - y0))


def red_pixels(a, x0=0, y0=0, x1=W, y1=H):
    n = 0
    for y in range(y0, y1):
        for x in range(x0, x1):
            i = 3 * (y * W + x)
            n += a[i] > 200 and a[i + 1] < 140 and a[i + 2] < 140
    return n


def grader_bad(expected, actual):
    """The pixels the grader's comparison (image/compare.h) counts as differing: those whose
    colour has no match within GRADER_SHIFT pixels in the other picture, either way."""
    def near(a, b, x, y):
        i = 3 * (y * W + x)
        for yy in range(max(0, y - GRADER_SHIFT), min(H, y + GRADER_SHIFT + 1)):
            for xx in range(max(0, x - GRADER_SHIFT), min(W, x + GRADER_SHIFT + 1)):
                j = 3 * (yy * W + xx)
                if all(abs(a[i + c] - b[j + c]) <= GRADER_TOLERANCE for c in range(3)):
                    return True
        return False
    bad = set()
    for y in range(H):
        for x in range(W):
            i = 3 * (y * W + x)
            if all(abs(expected[i + c] - actual[i + c]) <= GRADER_TOLERANCE for c in range(3)):
                continue  # matches where it is
            if not near(actual, expected, x, y) or not near(expected, actual, x, y):
                bad.add((x, y))
    return bad


def heat_map_agrees(picture, bad):
    """The share of pixels where the heat map's marking disagrees with the oracle's set."""
    wrong = 0
    for y in range(H):
        for x in range(W):
            i = 3 * (y * W + x)
            wrong += (max(picture[i:i + 3]) > MARKED_LEVEL) != ((x, y) in bad)
    return wrong / float(W * H)


def printed_share(output):
    """The last share the window printed for a difference, 0..1, or None."""
    found = re.findall(r"difference: ([0-9.]+)% of the pixels differ", output)
    return float(found[-1]) / 100.0 if found else None


def check_difference(name, win, picture, bad):
    marked = heat_map_agrees(picture, bad)
    share = printed_share(win.output())
    want = len(bad) / float(W * H)
    check(name, marked < SAME_FRACTION and share is not None and abs(share - want) <= SHARE_TOLERANCE,
          f"the heat map disagrees with the oracle at {marked:.1%} of the pixels; the window says "
          f"{share if share is None else f'{share:.2%}'} differ, the oracle {want:.2%}")


def headless(out, *args, width=W):
    subprocess.run([f"{BIN}/{LAB}", "--headless", "--gl", "egl", "--view", "shaded", "--size", f"{width}x{H}",
                    "--out", out, *args], check=True, capture_output=True, timeout=120)
    return rgb(out, width)


class Window:
    def __init__(self, tmp, *args, env=None):
        self.tmp = tmp
        self.log = open(os.path.join(tmp, "window.log"), "w+")
        self.proc = subprocess.Popen([f"{BIN}/{LAB}", "--gl", "glfw", "--view", "shaded", "--size", f"{W}x{H}",
                                      "--out-dir", tmp, *args], stdout=self.log, stderr=subprocess.STDOUT,
                                     env={**os.environ, **(env or {})})
        deadline = time.time() + START_TIMEOUT_S
        self.id = None
        while time.time() < deadline and self.proc.poll() is None:
            r = subprocess.run(["xdotool", "search", "--name", "GL Shading Sandbox - " + LAB],
                               capture_output=True, text=True)
            if r.returncode == 0 and r.stdout.split():
                self.id = r.stdout.split()[0]
                break
            time.sleep(0.2)
        if self.id is None:
            raise RuntimeError("the window did not open:\n" + self.output())
        subprocess.run(["xdotool", "windowfocus", "--sync", self.id], capture_output=True)  # may race the map
        time.sleep(SETTLE_S)

    def output(self):
        self.log.flush()
        self.log.seek(0)
        return self.log.read()

    def key(self, name):
        subprocess.run(["xdotool", "windowfocus", "--sync", self.id], capture_output=True)  # may race the map
        subprocess.run(["xdotool", "key", name], check=True)
        time.sleep(SETTLE_S)

    def click(self, x, y):
        subprocess.run(["xdotool", "mousemove", "--window", self.id, str(x), str(y)], check=True)
        time.sleep(0.3)
        subprocess.run(["xdotool", "click", "1"], check=True)
        time.sleep(SETTLE_S)

    def right_drag(self, dx):
        x, y = W // 2, H // 2
        subprocess.run(["xdotool", "mousemove", "--window", self.id, str(x), str(y), "mousedown", "3", "sleep", "0.3",
                        "mousemove", "--window", self.id, str(x + dx), str(y), "sleep", "0.3", "mouseup", "3"],
                       check=True)
        time.sleep(SETTLE_S)

    def picture(self, name):
        path = os.path.join(self.tmp, name + ".png")
        subprocess.run(["import", "-window", self.id, path], check=True)
        return rgb(path)

    def close(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()


def lit_shaders(tmp):
    """A --shaders folder with the reference diffuse.glsl as the student's file."""
    folder = os.path.join(tmp, "shaders")
    os.makedirs(os.path.join(folder, LAB))
    student = os.path.join(folder, LAB, "diffuse.glsl")
    shutil.copy(os.path.join(ROOT, "shaders/solutions", LAB, "diffuse.glsl"), student)
    return folder, student


def rewrite(path, text):
    with open(path, "w") as f:
        f.write(text)
    later = time.time() + 2  # a new modification time even on a coarse clock
    os.utime(path, (later, later))


def light_drag_oracle():
    """The light after a right-drag of DRAG_PIXELS: turned about world +y through the view's
    camera target (the origin) by DRAG_PIXELS * DEGREES_PER_PIXEL degrees."""
    out = subprocess.run([f"{BIN}/{LAB}", "--help"], check=True, capture_output=True, text=True).stdout
    x, y, z = (float(v) for v in re.search(r"^\s*light = ([-0-9.e]+),([-0-9.e]+),([-0-9.e]+)", out, re.M).groups())
    t = math.radians(DRAG_PIXELS * DEGREES_PER_PIXEL)
    return f"{math.cos(t) * x + math.sin(t) * z},{y},{-math.sin(t) * x + math.cos(t) * z}"


def check_handout(tmp, black):
    """A handout's root (SANDBOX_ROOT): the shaders without the solutions, the student-file
    list and one shipped reference image of the view, rendered here with the solutions."""
    root = os.path.join(tmp, "handout")
    shutil.copytree(os.path.join(ROOT, "shaders"), os.path.join(root, "shaders"),
                    ignore=shutil.ignore_patterns("solutions"))
    shutil.copytree(os.path.join(ROOT, "assets"), os.path.join(root, "assets"))
    solutions = os.path.join(ROOT, "shaders", "solutions")
    with open(os.path.join(root, "shaders", "student-files.txt"), "w") as f:
        for folder, _, files in os.walk(solutions):
            for name in files:
                f.write(os.path.relpath(os.path.join(folder, name), solutions) + "\n")
    os.makedirs(os.path.join(root, "labs"))
    open(os.path.join(root, "labs", "student-files.txt"), "w").close()
    images = os.path.join(root, "tests", "graded", "reference-images", LAB)
    os.makedirs(images)
    shipped = headless(os.path.join(images, f"shaded_{W}x{H}_f1.png"), "--solution")
    win = Window(tmp, "--no-panel", "--no-check", env={"SANDBOX_ROOT": root})
    try:
        win.key("y")
        shown = differing(win.picture("handout_reference"), shipped)
        check("handout: Y shows the shipped reference image", shown < SAME_FRACTION, f"{shown:.1%} differ from it")
        win.key("y")
        time.sleep(DIFFERENCE_S)
        check_difference("handout: the difference from the shipped image", win, win.picture("handout_difference"),
                         grader_bad(shipped, black))
    finally:
        win.close()


def main():
    xvfb = start_xvfb()
    try:
        return run_checks()
    finally:
        stop_xvfb(xvfb)


def run_checks():
    tmp = tempfile.mkdtemp(prefix="panel-test-")
    try:
        folder, student = lit_shaders(tmp)
        lit = headless(os.path.join(tmp, "headless_lit.png"), "--shaders", folder)
        lit_beside = beside_panel(headless(os.path.join(tmp, "headless_lit_beside.png"), "--shaders", folder,
                                           width=SCENE_W))
        black = headless(os.path.join(tmp, "headless_starter.png"))
        reference = headless(os.path.join(tmp, "headless_reference.png"), "--solution")
        check("the starter and the reference differ (the test can see a switch)", differing(black, reference) > 0.05)

        widgets = os.path.join(tmp, "widgets.txt")
        win = Window(tmp, "--shaders", folder, env={"SANDBOX_PANEL_WIDGETS": widgets})
        try:
            shot = win.picture("panel")
            inside = differing(shot, lit, 0, 0, PANEL_WIDTH, H)
            outside = differing(shot, lit_beside, PANEL_WIDTH + BORDER, 0, W, H)
            check("panel_appears", inside > DIFFERENT_FRACTION and outside < SAME_FRACTION,
                  f"{inside:.1%} of the panel's area differ from headless, and {outside:.1%} of the rest from "
                  f"headless at {SCENE_W}x{H}")

            rects = {}
            with open(widgets) as f:
                for line in f:
                    name, *box = line.split()
                    rects[name] = [float(v) for v in box]
            x0, y0, x1, y1 = rects["I"]  # the light intensity (scene/shading_params.h)
            win.click(int(x0) + 2, int((y0 + y1) / 2))
            dark = win.picture("slider")
            changed = differing(dark, lit_beside, PANEL_WIDTH + BORDER, 0, W, H)
            check("slider", changed > DIFFERENT_FRACTION, f"{changed:.1%} of the picture changed after the click")
            win.key("c")  # reset camera: the camera had not moved, the parameters stay
            defaults_changed = differing(win.picture("after_camera_reset"), dark, PANEL_WIDTH + BORDER, 0, W, H)
            check("camera reset keeps the parameters", defaults_changed < SAME_FRACTION,
                  f"{defaults_changed:.1%} differ")
        finally:
            win.close()

        win = Window(tmp, "--shaders", folder)
        try:
            win.key("h")
            hidden = differing(win.picture("hidden"), lit)
            check("hide_key", hidden < SAME_FRACTION, f"{hidden:.1%} differ from headless")

            good = open(student).read()
            rewrite(student, good + "\nthis is not GLSL\n")
            time.sleep(SETTLE_S)
            broken = win.picture("broken")
            reds = red_pixels(broken, 0, H // 2, W, H)
            top = differing(broken, lit, 0, 0, W, H // 3)
            printed = "diffuse.glsl:" in win.output()
            check("shader_error shown", reds > 200 and printed,
                  f"{reds} red pixels in the lower half; terminal names diffuse.glsl:line: {printed}")
            check("shader_error keeps the last picture", top < SAME_FRACTION, f"{top:.1%} of the top third differ")

            rewrite(student, good)
            time.sleep(SETTLE_S)
            fixed = win.picture("fixed")
            gone = differing(fixed, lit)
            check("shader_error clears when fixed", gone < SAME_FRACTION and red_pixels(fixed) < 20,
                  f"{gone:.1%} differ from headless")
        finally:
            win.close()

        out = os.path.join(tmp, "frames.png")
        r = subprocess.run([f"{BIN}/{LAB}", "--gl", "glfw", "--view", "shaded", "--size", f"{W}x{H}", "--shaders",
                            folder, "--frames", "5", "--out", out], capture_output=True, text=True, timeout=120)
        framed = differing(rgb(out), lit) if r.returncode == 0 else 1.0
        check("frames_out has no panel", framed < SAME_FRACTION, f"{framed:.1%} differ; exit {r.returncode} {r.stderr}")

        win = Window(tmp, "--no-panel")
        try:
            # The working tree's starter: the window runs the lab's public check, which fails
            # it. Waited for first: the check's grader takes the CPU the switches need.
            deadline = time.time() + CHECK_TIMEOUT_S
            while time.time() < deadline and "01_diffuse check:" not in win.output():
                time.sleep(0.5)
            line = next((l for l in win.output().splitlines() if l.startswith("01_diffuse check:")), "")
            points = re.search(r"check: (\d+)/(\d+), first failing: \w+", line)
            check("public check in the window", points is not None and int(points.group(1)) < int(points.group(2)),
                  f"the terminal says: {line or win.output()[-500:]}")
            starter = differing(win.picture("starter"), black)
            win.key("y")
            solved = differing(win.picture("reference"), reference)
            win.key("y")
            time.sleep(DIFFERENCE_S)
            heat = win.picture("difference")
            win.key("y")
            back = differing(win.picture("starter_again"), black)
            check("reference_switch", starter < SAME_FRACTION and solved < SAME_FRACTION and back < SAME_FRACTION,
                  f"starter {starter:.1%}, reference {solved:.1%}, back {back:.1%} differ from headless")
            check_difference("difference from the reference solutions", win, heat, grader_bad(reference, black))
        finally:
            win.close()

        light = light_drag_oracle()
        turned = headless(os.path.join(tmp, "headless_turned.png"), "--solution", "--set", "light=" + light)
        win = Window(tmp, "--no-panel", "--no-check", "--solution")
        try:
            win.right_drag(DRAG_PIXELS)
            dragged = differing(win.picture("dragged"), turned)
            moved = differing(turned, reference)
            check("light_drag", dragged < SAME_FRACTION and moved > DIFFERENT_FRACTION,
                  f"{dragged:.1%} differ from headless with light={light} ({moved:.1%} differ from before the drag)")
        finally:
            win.close()

        check_handout(tmp, black)
    finally:
        if failures:
            print("pictures kept in " + tmp)
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    if failures:
        print("failed: " + ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
