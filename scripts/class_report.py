#!/usr/bin/env python3
"""class.html: what a class's grading says to the lecturer (grade_class.py writes it).

One self-contained page (inline CSS and SVG, no JavaScript):
- what to re-teach: the tests that most of the class got wrong (the image comparisons aside:
  they show where a view went wrong, the others say what), with their most common likely
  mistake;
- per lab, a histogram of its scores, then per test the share of the class that failed it,
  the most common "Likely mistake:" line among its failures (count and share), and the worst
  Difference image (the largest share of differing pixels), copied into DIR/class/ and linked
  to that student's report;
- every student's row.
A test's share counts the graded students who handed in a file of its lab. A failure whose
message says the code never ran to an answer (it did not compile, hung, crashed: DID_NOT_RUN)
is counted apart: it is failed, but it says nothing about the formula, so "what to re-teach"
ranks the tests by their wrong answers. Importable: write(out, table, lab_names, lab_max, results).
"""
import collections
import html
import os
import re
import shutil
import time

LIKELY = "Likely mistake:"
# The grader's words for a test whose code gave no answer (tests/grading/*.cpp, graded/*.cpp).
DID_NOT_RUN = re.compile(r"cannot be built|does not compile|failed to compile|failed to link|was not built|"
                         r"cannot include|timed out|crashed|"
                         r"stopped with exit code|could not run|not graded:")
IMAGE_MESSAGE = "differ from the reference"  # an image test's first line: pixels, not a reason
RETEACH_SHARE = 0.10   # a test that at least this share of the class got wrong is worth re-teaching
RETEACH_MOST = 8
BINS = 10
MESSAGE_CHARS = 160
THUMBNAIL_PX = 128
MAX_IMAGE_BYTES = 20 << 20

CSS = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1180px; color: #222; line-height: 1.35; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 2px solid #ddd; padding-bottom: 0.2em; margin-top: 2em; }
.summary { color: #555; } .summary b { color: #222; }
.reteach { background: #fff8e6; border-left: 6px solid #e0a000; padding: 0.2em 1.2em 0.6em; }
.reteach h2 { border: none; margin-top: 0.5em; } .reteach li { margin: 0.45em 0; }
table { border-collapse: collapse; width: 100%; margin: 0.8em 0; }
th, td { text-align: left; padding: 0.35em 0.6em; border-bottom: 1px solid #e4e4e4; vertical-align: top; }
th { background: #f3f3f3; font-weight: 600; }
td.num, th.num { text-align: right; white-space: nowrap; } td.share { white-space: nowrap; }
.bar { display: inline-block; height: 10px; vertical-align: middle; }
.bar.wrong { background: #c33; } .bar.norun { background: #e8a0a0; }
.barbox { display: inline-block; width: 100px; background: #eee; margin-right: 0.4em; white-space: nowrap;
          font-size: 0; }
.muted { color: #888; } .legend { font-size: 0.85em; color: #666; }
.labhead { display: flex; gap: 2em; align-items: center; flex-wrap: wrap; }
figure { margin: 0; } figure img { width: THUMBNAILpx; height: auto; border: 1px solid #999; image-rendering: pixelated; }
figcaption { font-size: 0.8em; color: #555; max-width: 170px; }
a { color: #1a5fb4; }
""".replace("THUMBNAIL", str(THUMBNAIL_PX))


def esc(text):
    return html.escape(str(text), quote=True)


def short_name(test):
    """"01_diffuse: NoLightFromBehind" -> "NoLightFromBehind"."""
    name = str(test.get("name", ""))
    return name.split(": ", 1)[1] if ": " in name else name


def likely_mistakes(output):
    return [line.strip()[len(LIKELY):].strip() for line in str(output).split("\n")
            if line.strip().startswith(LIKELY)]


def first_line(output):
    """A failure's first sentence with its numbers as #, when it gives a reason (an image
    test's first line counts pixels)."""
    first = str(output).split("\n", 1)[0].strip()
    if not first or IMAGE_MESSAGE in first:
        return None
    first = first.split(". ", 1)[0]
    first = re.sub(r"(?<![\w/.])\d+(\.\d+)?(?![\w/])", "#", first)
    return first if len(first) <= MESSAGE_CHARS else first[:MESSAGE_CHARS - 1].rsplit(" ", 1)[0] + " …"


def safe_image(student_dir, relative):
    """The image's path when it is a regular file inside the student's folder, else None."""
    if not isinstance(relative, str) or not relative:
        return None
    base = os.path.realpath(student_dir)
    path = os.path.realpath(os.path.join(student_dir, relative))
    if not path.startswith(base + os.sep) or os.path.islink(os.path.join(student_dir, relative)):
        return None
    try:
        return path if os.path.isfile(path) and os.path.getsize(path) <= MAX_IMAGE_BYTES else None
    except OSError:
        return None


def histogram_svg(scores, top, not_submitted, width=440, height=160):
    """Bars of how many students scored in each tenth of `top`, and a grey one for those who
    did not hand the lab in."""
    counts = [0] * BINS
    for s in scores:
        counts[min(BINS - 1, int(BINS * s / top)) if top > 0 else 0] += 1
    bars = [("none", not_submitted, "#bbb")] + [
        (f"{round(top * i / BINS)}–{round(top * (i + 1) / BINS)}" if top else "0", c,
         "#2e7d32" if i == BINS - 1 else "#4a7fc1") for i, c in enumerate(counts)]
    most = max([c for _, c, _ in bars] + [1])
    left, bottom, gap = 8, 34, 4
    bar_w = (width - left - 8) / len(bars)
    plot = height - bottom - 16
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" role="img" '
             f'aria-label="score histogram" font-family="sans-serif">',
             f'<line x1="{left}" y1="{height - bottom}" x2="{width - 6}" y2="{height - bottom}" stroke="#888"/>']
    for i, (label, count, colour) in enumerate(bars):
        h = plot * count / most
        x = left + i * bar_w + gap / 2
        y = height - bottom - h
        middle = x + (bar_w - gap) / 2
        parts.append(f'<rect x="{x:.1f}" y="{y:.1f}" width="{bar_w - gap:.1f}" height="{h:.1f}" fill="{colour}">'
                     f'<title>{esc(label)}: {count}</title></rect>')
        if count:
            parts.append(f'<text x="{middle:.1f}" y="{y - 3:.1f}" font-size="11" text-anchor="middle">{count}</text>')
        parts.append(f'<text x="{middle:.1f}" y="{height - bottom + 13}" font-size="9" text-anchor="middle" '
                     f'fill="#444">{esc(label)}</text>')
    parts.append(f'<text x="{left}" y="{height - 5}" font-size="10" fill="#666">students per tenth of the '
                 f'{top:g} points (green: the top tenth; grey: did not hand it in)</text></svg>')
    return "".join(parts)


class TestStats:
    """One test across the class."""

    def __init__(self, lab, name, points):
        self.lab, self.name, self.points = lab, name, points
        self.attempted = 0   # graded students who handed in a file of its lab
        self.failed = 0
        self.did_not_run = 0  # of the failed: no answer (compile error, hang, crash)
        self.mistakes = collections.Counter()  # likely mistakes named, per failure
        self.messages = collections.Counter()  # first lines of the wrong answers that name none
        self.worst = None  # (differing, student folder, image path, label)
        self.compares_images = False  # its failures show Expected | Yours | Difference

    @property
    def wrong(self):
        return self.failed - self.did_not_run

    def share(self, count):
        return count / self.attempted if self.attempted else 0.0

    def add_failure(self, output):
        self.failed += 1
        named = likely_mistakes(output)
        for m in dict.fromkeys(named):
            self.mistakes[m] += 1
        if not named and DID_NOT_RUN.search(str(output)):
            self.did_not_run += 1
        elif not named and first_line(output):
            self.messages[first_line(output)] += 1

    def likely(self):
        """(the most common likely mistake, its count), or None."""
        return self.mistakes.most_common(1)[0] if self.mistakes else None

    def common_message(self):
        """The most common first line of the wrong answers when half of them share it."""
        if not self.messages:
            return None
        text, count = self.messages.most_common(1)[0]
        return (text, count) if 2 * count >= max(1, self.wrong - sum(self.mistakes.values())) else None


def collect_stats(out, table, lab_names, results):
    """{lab: [TestStats in the grader's order]} and {lab: [scores]} over the graded students
    who handed in a file of that lab (a group's submission once)."""
    stats = {lab: collections.OrderedDict() for lab in lab_names}
    scores = {lab: [] for lab in lab_names}
    seen = set()
    for entry in table:
        folder = entry.get("folder")
        res = results.get(folder) if folder else None
        if not res or folder in seen:
            continue
        seen.add(folder)
        submitted = {lab for lab in lab_names if int(lab[:2]) in entry.get("labs_submitted", [])}
        for lab in submitted:
            scores[lab].append(entry["points"].get(lab, (0, 0))[0])
        for t in res.get("tests", []):
            lab = (t.get("tags") or [""])[0]
            if lab not in stats:
                continue
            s = stats[lab].setdefault(short_name(t), TestStats(lab, short_name(t), t.get("max_score") or 0))
            if lab not in submitted:
                continue
            s.attempted += 1
            if t.get("status") == "passed":
                continue
            s.add_failure(t.get("output", ""))
            s.compares_images = s.compares_images or bool((t.get("extra_data") or {}).get("images"))
            for image in ((t.get("extra_data") or {}).get("images") or []):
                differing = image.get("differing")
                if not isinstance(differing, (int, float)):
                    continue
                path = safe_image(os.path.join(out, "students", folder), image.get("difference"))
                if path and (s.worst is None or differing > s.worst[0]):
                    s.worst = (float(differing), folder, path, str(image.get("label", "")))
    return {lab: list(v.values()) for lab, v in stats.items()}, scores


def copy_worst(out, s, index):
    """The worst Difference image of a test, copied into DIR/class/; its path from DIR."""
    if s.worst is None:
        return None
    name = re.sub(r"[^A-Za-z0-9._-]", "_", f"{s.lab}.{index:02d}.{s.name}") + ".png"
    shutil.copyfile(s.worst[2], os.path.join(out, "class", name))
    return f"class/{name}"


def share_cell(s):
    if not s.attempted:
        return '<span class="muted">no one handed it in</span>'
    wrong, norun = 100 * s.share(s.wrong), 100 * s.share(s.did_not_run)
    bar = (f'<span class="barbox"><span class="bar wrong" style="width:{wrong:.0f}px"></span>'
           f'<span class="bar norun" style="width:{norun:.0f}px"></span></span>')
    detail = f"{s.failed}/{s.attempted}" + (f", {s.did_not_run} did not run" if s.did_not_run else "")
    return f'{bar}{100 * s.share(s.failed):.0f}% <span class="muted">({detail})</span>'


def mistake_cell(s):
    found = s.likely()
    if found:
        text, count = found
        others = len(s.mistakes) - 1
        more = f'; <span class="muted">{others} other mistake{"s" if others > 1 else ""} named</span>' \
            if others > 0 else ""
        return (f'{esc(text)} <span class="muted">({count} of {s.failed} failures, '
                f'{100 * count / s.failed:.0f}%)</span>{more}')
    message = s.common_message()
    if message:
        text, count = message
        return (f'<span class="muted">no likely mistake named; the most common message ({count} of '
                f'{s.failed} failures):</span> {esc(text)}')
    if s.wrong:
        return '<span class="muted">no likely mistake named</span>'
    return '<span class="muted">only code that did not run</span>' if s.failed else ""


def image_cell(out, table, s, index):
    worst = copy_worst(out, s, index)
    if not worst:
        return ""
    who = next((e["id"] for e in table if e.get("folder") == s.worst[1]), s.worst[1])
    return (f'<figure><a href="students/{esc(s.worst[1])}/report.html"><img src="{esc(worst)}" '
            f'alt="the worst Difference of {esc(s.name)}"></a><figcaption>{esc(s.worst[3])}: {esc(who)}, '
            f'{100 * s.worst[0]:.0f}% of pixels differ</figcaption></figure>')


def reteach_list(stats, lab_names):
    ranked = sorted((s for lab in lab_names for s in stats[lab]
                     if s.wrong and s.share(s.wrong) >= RETEACH_SHARE and not s.compares_images),
                    key=lambda s: (-s.share(s.wrong), s.lab, s.name))
    page = ['<div class="reteach"><h2>What to re-teach</h2>']
    if not ranked:
        page.append(f"<p>No test (besides the image comparisons) was answered wrongly by {100 * RETEACH_SHARE:.0f}% "
                    "of the class or more.</p></div>")
        return page
    page.append(f'<p class="legend">The tests that {100 * RETEACH_SHARE:.0f}% of the class or more answered '
                'wrongly, most first: code that did not compile, hung or crashed is not counted here, and the '
                'image comparisons, which show where a view went wrong, are in the tables below.</p><ol>')
    for s in ranked[:RETEACH_MOST]:
        found = s.likely() or s.common_message()
        why = f" — {'likely mistake' if s.likely() else 'most common message'}: {esc(found[0])}" if found else ""
        page.append(f'<li><b><a href="#{esc(s.lab)}">{esc(s.lab)}</a>: {esc(s.name)}</b>, wrong for '
                    f'{100 * s.share(s.wrong):.0f}% of the class ({s.wrong} of {s.attempted}){why}</li>')
    if len(ranked) > RETEACH_MOST:
        page.append(f'<li class="muted">and {len(ranked) - RETEACH_MOST} more tests (in the tables below)</li>')
    page.append("</ol></div>")
    return page


def lab_section(out, table, lab, top, got, stats, not_submitted):
    mean = f"mean {sum(got) / len(got):.1f}, median {sorted(got)[len(got) // 2]:g}" if got else "no one handed it in"
    full = sum(1 for g in got if top and g >= top)
    page = [f'<h2 id="{esc(lab)}">{esc(lab)}</h2><div class="labhead">{histogram_svg(got, top, not_submitted)}'
            f'<p><b>{len(got)}</b> handed it in: {mean} of {top:g} points; <b>{full}</b> with full marks; '
            f'<b>{not_submitted}</b> did not hand it in.</p></div>',
            '<table><tr><th>test</th><th class="num">points</th><th>failed by <span class="legend">(dark: wrong '
            'answers; light: did not run)</span></th><th>most common likely mistake</th><th>worst Difference</th></tr>']
    for index, s in enumerate(stats):
        page.append(f'<tr><td>{esc(s.name)}</td><td class="num">{s.points:g}</td><td class="share">{share_cell(s)}</td>'
                    f'<td>{mistake_cell(s)}</td><td>{image_cell(out, table, s, index)}</td></tr>')
    page.append("</table>")
    return page


def students_section(table, lab_names, lab_max):
    total_max = sum(lab_max.get(lab, 0) for lab in lab_names)
    page = ['<h2 id="students">Students</h2><table><tr><th>student</th><th>name</th>'
            + "".join(f'<th class="num">{esc(lab[:2])}</th>' for lab in lab_names)
            + '<th class="num">total</th><th>status</th></tr>']
    for e in table:
        who = esc(e["id"])
        if e.get("report"):
            who = f'<a href="{esc(e["report"])}">{who}</a>'
        cells = "".join(f'<td class="num">{lab_points(e, lab)}</td>' for lab in lab_names)
        total = "" if e.get("total") is None else f"{e['total']:g} / {total_max:g}"
        notes = f' <span class="muted">{esc("; ".join(e["notes"]))}</span>' if e.get("notes") else ""
        page.append(f'<tr><td>{who}</td><td>{esc(e["name"])}</td>{cells}<td class="num">{total}</td>'
                    f'<td>{esc(e["status"])}{notes}</td></tr>')
    page.append("</table>")
    return page


def lab_points(entry, lab):
    return "" if entry.get("points") is None else f"{entry['points'].get(lab, (0, 0))[0]:g}"


def write(out, table, lab_names, lab_max, results):
    """Writes DIR/class.html and DIR/class/ (made afresh)."""
    images = os.path.join(out, "class")
    if os.path.exists(images):
        shutil.rmtree(images)
    os.makedirs(images)
    stats, scores = collect_stats(out, table, lab_names, results)
    counts = collections.Counter("no submission" if e["status"] == "no submission" else
                                 "grader failed" if e["status"].startswith("grader failed") else "graded"
                                 for e in table)
    failed_note = f', <b>{counts["grader failed"]}</b> the grader failed on (see Students)' \
        if counts["grader failed"] else ""
    links = ", ".join(f'<a href="#{esc(lab)}">{esc(lab)}</a>' for lab in lab_names)
    page = [f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>Class report</title>'
            f'<style>{CSS}</style></head><body>',
            "<h1>Class report</h1>",
            f'<p class="summary"><b>{len(table)}</b> students: <b>{counts["graded"]}</b> graded, '
            f'<b>{counts["no submission"]}</b> with no submission{failed_note}. Labs '
            f'{links}. '
            f'Graded {time.strftime("%Y-%m-%d %H:%M")}. A test\'s share counts the graded students who handed in '
            'a file of its lab. <a href="grades.csv">grades.csv</a>, <a href="#students">every student</a>.</p>']
    page += reteach_list(stats, lab_names)
    for lab in lab_names:
        not_submitted = counts["no submission"] + sum(
            1 for e in table if e.get("points") is not None and e["status"] != "no submission"
            and int(lab[:2]) not in e.get("labs_submitted", []))
        page += lab_section(out, table, lab, lab_max.get(lab, 0), scores[lab], stats[lab], not_submitted)
    page += students_section(table, lab_names, lab_max)
    page.append("</body></html>\n")
    with open(os.path.join(out, "class.html"), "w", encoding="utf-8") as f:
        f.write("\n".join(page))
