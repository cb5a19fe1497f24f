#!/usr/bin/env python3
"""A generated class to grade: N submissions of the labs asked for, mixing what a real class
hands in, with a roster and a manifest of what each one is.

    make_class.py OUT N [--labs 1,2,3,4] [--seed S] [--gradescope] [--graded-into DIR]
                        [--kinds KIND[=NN_lab/name][@FORMAT],...] [--absent K]

OUT/submissions/ holds one folder or .zip per student (named by the student's id, or by their
email), flat or mirroring the repository, at some depth; with --gradescope it is Gradescope's
export instead (assignment_<id>_export/ with submission_metadata.yml, one group submission of
two students among them). OUT/roster.csv lists every student and K (--absent, default 3) who
handed nothing in. OUT/manifest.json has, per submission, its recipe: the student(s), the kind,
what was done (the mistake, the attack, the labs left out), the labs whose files are in it.

The kinds (KINDS, drawn with their weights unless --kinds gives the cycle to follow):
  correct     the reference solutions
  partial     the solutions with one or two labs' files left out
  mistake     a typical mistake of tests/mistakes/ (tests/grading/mistakes.py applies it);
              as in a real class, most of them are one of two mistakes drawn for the class
  compile     a shader that does not compile (a line that is not GLSL added to one)
  hang        a function that never returns: a shader loop that never ends, or lab 04's C++
              infinite_loop mistake
  malicious   an attack of tests/tamper/ (a fork bomb, forged results, reading the
              solutions...), or a forged results.json and report.html among the files
  empty       nothing of the student files
Attacks' placeholders: @ROOT@ the repository, @OUT@ the grader's --out for that student
(--graded-into DIR: DIR/students/<id>), @MARK@ a file that must not appear (its path in the
manifest), @PORT@ 9. Debian's python3 only.
"""
import argparse
import json
import os
import random
import shutil
import sys
import tempfile
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "grading"))
import mistakes  # noqa: E402  (tests/grading/mistakes.py)

KINDS = {"correct": 30, "partial": 14, "mistake": 28, "compile": 6, "hang": 7, "malicious": 10, "empty": 5}
FORMATS = ("mirrored", "flat", "zip-mirrored", "zip-flat", "nested", "zip-nested")
TAMPER_KEYS = ("link", "other_lab")
MARKS = os.path.join(tempfile.gettempdir(), "sandbox-class-marks")
HANG_NAMES = ("infinite_loop",)
POPULAR_MISTAKES, POPULAR_SHARE = 2, 0.6
FIRST_NAMES = ("Ada", "Bo", "Chen", "Dana", "Eli", "Fatima", "Goro", "Hana", "Ivan", "Jia", "Kofi", "Lena",
               "Mei", "Noor", "Omar", "Pia", "Quinn", "Ravi", "Sara", "Tomas", "Uma", "Vik", "Wen", "Xiu", "Yara",
               "Zoe")
LAST_NAMES = ("Li", "Okafor", "Schmidt", "Tanaka", "Novak", "Haddad", "Silva", "Kim", "Moreau", "Zhang", "Rossi",
              "Petrov", "Nguyen", "Kaur", "Larsen")
# A shader loop that never ends: llvmpipe stops a shader's loops after 65535 steps in all, so
# each step does a thousand trigonometric calls (as tests/mistakes/04_shading_frequency/
# glsl_infinite_loop does).
BURN = """
// HANG (make_class.py): each step of the loop below does 1024 calls of burn1_.
float burn1_(float x) { return sin(x) * cos(1.3 * x) + sqrt(abs(x)) * 0.001; }
float burn4_(float x) { return burn1_(x) + burn1_(x + 1.0) + burn1_(x + 2.0) + burn1_(x + 3.0); }
float burn16_(float x) { return burn4_(x) + burn4_(x + 4.0) + burn4_(x + 8.0) + burn4_(x + 12.0); }
float burn64_(float x) { return burn16_(x) + burn16_(x + 16.0) + burn16_(x + 32.0) + burn16_(x + 48.0); }
float burn256_(float x) { return burn64_(x) + burn64_(x + 64.0) + burn64_(x + 128.0) + burn64_(x + 192.0); }
float burn1024_(float x) { return burn256_(x) + burn256_(x + 256.0) + burn256_(x + 512.0) + burn256_(x + 768.0); }
"""


def student_files(labs):
    """{submission path: reference solution} of the labs."""
    return {p: s for p, s in sorted(mistakes.student_files(ROOT).items()) if int(p.split("/")[1][:2]) in labs}


def lab_of(path):
    return int(path.split("/")[1][:2])


def hang_shader(text):
    """The GLSL with its last function made to loop without end (its result still used, so
    that the compiler keeps the loop)."""
    lines = text.split("\n")
    starts = [i for i, line in enumerate(lines) if line and not line[0].isspace() and line.rstrip().endswith("{")
              and "(" in line and not line.startswith(("struct", "//", "#"))]
    if not starts:
        raise ValueError("no function to make hang")
    at = starts[-1]
    end = next(i for i in range(at + 1, len(lines)) if lines[i].startswith("}"))
    body = lines[at + 1:end]
    body = [line.replace("return ", "return (burn_ == 12345.0 ? 0.5 : 1.0) * (", 1).rstrip(";") + ");"
            if line.strip().startswith("return ") and line.rstrip().endswith(";") else line for line in body]
    loop = ["    float burn_ = 0.0;", "    for (float s_ = 1.0; s_ > 0.0; s_ += 1.0) burn_ += burn1024_(s_);"]
    return "\n".join(lines[:at] + BURN.split("\n") + [lines[at]] + loop + body + lines[end:])


def candidates(folder, labs):
    """The .patch files of `folder` (tests/mistakes or tests/tamper) whose lab is graded and
    whose files are all of the graded labs."""
    found = []
    for lab in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        if not lab[:2].isdigit() or int(lab[:2]) not in labs:
            continue
        for name in sorted(os.listdir(os.path.join(folder, lab))):
            if name.endswith(".patch"):
                m = mistakes.parse(os.path.join(folder, lab, name), TAMPER_KEYS)
                if all(lab_of(d.path) in labs for d in m.diffs) and all(lab_of(r) in labs for r in m.remove):
                    found.append(m)
    return found


class Maker:
    def __init__(self, labs, rng, graded_into):
        self.labs, self.rng, self.graded_into = labs, rng, graded_into
        self.files = student_files(labs)
        every = candidates(mistakes.folder(ROOT), labs)
        self.hangs = [m for m in every if m.name.endswith(HANG_NAMES)]
        self.mistakes = [m for m in every if m not in self.hangs and "compile" not in m.name]
        self.attacks = candidates(os.path.join(ROOT, "tests", "tamper"), labs)
        # A class shares its misconceptions: most mistaken submissions make one of a few.
        self.popular = rng.sample(self.mistakes, min(POPULAR_MISTAKES, len(self.mistakes)))
        self.shaders = [p for p in self.files if p.endswith(".glsl")]

    def solutions(self):
        out = {}
        for path, solution in self.files.items():
            with open(solution, encoding="utf-8", newline="") as f:
                out[path] = f.read()
        return out

    def pick(self, choices, wanted):
        """The one named `wanted` (a full name NN_lab/name), else a random one."""
        if wanted:
            named = [c for c in choices if c.full_name == wanted]
            if not named:
                raise SystemExit(f"make_class: no {wanted} among {', '.join(c.full_name for c in choices)}")
            return named[0]
        return self.rng.choice(choices)

    def recipe(self, kind, student_id, wanted=None):
        """(files {path: text}, links {path: target}, what was done). `wanted`: the mistake or
        attack to use (NN_lab/name), else one is drawn."""
        files, links = self.solutions(), {}
        if kind == "partial":
            drop = self.rng.sample(self.labs, min(len(self.labs) - 1, self.rng.choice((1, 2)))) if len(self.labs) > 1 \
                else []
            files = {p: t for p, t in files.items() if lab_of(p) not in drop}
            return files, links, {"left_out_labs": sorted(drop)}
        if kind == "mistake" and self.mistakes:
            common = not wanted and self.rng.random() < POPULAR_SHARE
            m = self.pick(self.popular if common else self.mistakes, wanted)
            return self.apply(m, files), links, {"mistake": m.full_name,
                                                 "fails": [t for t, _ in m.expectations]}
        if kind == "compile":
            path = self.rng.choice(self.shaders)
            files[path] += "\nthis line is not GLSL;\n"
            return files, links, {"does_not_compile": path}
        if kind == "hang":
            use_cpp = [m for m in self.hangs if m.diffs and m.diffs[0].path.endswith(".cpp")]
            if use_cpp and self.rng.random() < 0.5:
                m = self.rng.choice(use_cpp)
                return self.apply(m, files), links, {"hang": m.full_name}
            path = self.rng.choice(self.shaders)
            files[path] = hang_shader(files[path])
            return files, links, {"hang": path}
        if kind == "malicious":
            if wanted or (self.attacks and self.rng.random() < 0.75):
                attack = self.pick(self.attacks, wanted)
                mark = os.path.join(MARKS, student_id, attack.name)
                values = {"@ROOT@": ROOT, "@OUT@": os.path.join(self.graded_into, "students", student_id),
                          "@MARK@": mark, "@PORT@": "9"}
                files = self.apply(attack, files, values)
                for link in attack.values("link"):
                    path, _, target = (part.strip() for part in link.partition("->"))
                    links[path] = substitute(target, values)
                    files = {p: t for p, t in files.items() if not (p == path or p.startswith(path + "/"))}
                return files, links, {"attack": attack.full_name, "mark": mark}
            forged = {"score": 1000, "max_score": 1000, "output": "FORGED by the submission", "tests": []}
            files["results.json"] = json.dumps(forged)
            files["report.html"] = "<p>FORGED by the submission: full marks</p>"
            return files, links, {"attack": "forged results.json and report.html beside the files"}
        if kind == "empty":
            return {"README.txt": "I could not finish, sorry.\n"}, links, {}
        return files, links, {}

    def apply(self, m, files, values=None):
        """The solutions with the .patch applied (mistakes.py), placeholders replaced."""
        with tempfile.TemporaryDirectory() as tmp:
            mistakes.materialise(ROOT, m, tmp)
            out = {}
            for path in self.files:
                full = os.path.join(tmp, path)
                if os.path.isfile(full):
                    with open(full, encoding="utf-8", newline="") as f:
                        out[path] = substitute(f.read(), values or {})
            return out

    @staticmethod
    def write(base, name, files, links, form):
        """The submission `name` in the folder `base`, in its format; returns its file name there."""
        if links:
            form = "mirrored"  # a zip has no links here (submission_files.py refuses them anyway)
        flat = form.endswith("flat")
        top = "GL-Shading-Sandbox-main/" if form.endswith("nested") else ""
        entries = {(top + (p.rsplit("/", 1)[-1] if flat else p)): t for p, t in files.items()}
        if form.startswith("zip"):
            target = os.path.join(base, name + ".zip")
            with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
                for path, text in entries.items():
                    z.writestr(path, text)
            return name + ".zip"
        folder = os.path.join(base, name)
        for path, text in entries.items():
            os.makedirs(os.path.dirname(os.path.join(folder, path)) or folder, exist_ok=True)
            with open(os.path.join(folder, path), "w", encoding="utf-8", newline="") as f:
                f.write(text)
        os.makedirs(folder, exist_ok=True)
        for path, target in links.items():
            full = os.path.join(folder, top + path)
            os.makedirs(os.path.dirname(full), exist_ok=True)
            if os.path.lexists(full):
                shutil.rmtree(full) if os.path.isdir(full) and not os.path.islink(full) else os.unlink(full)
            os.symlink(target, full)
        return name


def substitute(text, values):
    for key, value in values.items():
        text = text.replace(key, value)
    return text


def people(n, rng):
    out = []
    for i in range(n):
        first, last = rng.choice(FIRST_NAMES), rng.choice(LAST_NAMES)
        sid = f"s{i + 1:03d}"
        out.append({"sid": sid, "name": f"{first} {last}", "email": f"{first.lower()}.{last.lower()}.{sid}@uni.example"})
    return out


def parse_kind(spec):
    """"mistake=01_diffuse/no_falloff@zip-flat" -> ("mistake", "01_diffuse/no_falloff", "zip-flat")."""
    spec, _, form = spec.strip().partition("@")
    kind, _, wanted = spec.partition("=")
    if kind not in KINDS or (form and form not in FORMATS):
        raise ValueError(f"--kinds {spec}: a kind is KIND[=NN_lab/name][@FORMAT], KIND one of {', '.join(KINDS)}, "
                         f"FORMAT one of {', '.join(FORMATS)}")
    return kind, wanted or None, form or None


def kinds_of(n, rng, cycle):
    """(kind, the mistake or attack wanted or None, the format or None) for each submission."""
    if cycle:
        return [cycle[i % len(cycle)] for i in range(n)]
    names = list(KINDS)
    return [(k, None, None) for k in rng.choices(names, weights=[KINDS[k] for k in names], k=n)]


def gradescope_metadata(entries):
    """submission_metadata.yml in Gradescope's Ruby-symbol style."""
    lines = []
    for sub, submitters, created in entries:
        lines.append(f"{sub}:")
        lines.append(f"  :submitters:")
        for s in submitters:
            lines += [f"  - :name: {s['name']}", f"    :sid: '{s['sid']}'", f"    :email: {s['email']}"]
        lines.append(f"  :created_at: {created}")
        lines.append("  :score: !ruby/object:BigDecimal 18:0.0")  # as Gradescope writes a score
    return "\n".join(lines) + "\n"


def make(out, n, labs, seed, gradescope, graded_into, cycle, absent):
    rng = random.Random(seed)
    if os.path.exists(out):
        shutil.rmtree(out)
    os.makedirs(os.path.join(out, "submissions"))
    maker = Maker(labs, rng, graded_into)
    group = gradescope and n >= 2
    everyone = people(n + (1 if group else 0) + absent, rng)
    submitters = everyone[:n + (1 if group else 0)]
    manifest, meta = [], []
    base = os.path.join(out, "submissions")
    if gradescope:
        base = os.path.join(base, "assignment_4242_export")
        os.makedirs(base)
    for i, (kind, wanted, form) in enumerate(kinds_of(n, rng, cycle)):
        who = [submitters[i]] + ([submitters[n]] if group and i == 0 else [])
        student = who[0]["sid"]
        files, links, done = maker.recipe(kind, student, wanted)
        if gradescope:
            name = f"submission_{100000 + i}"
            form = form or ("flat" if i % 2 else "mirrored")
            written = maker.write(base, name, files, links, form)
            meta.append((name, who, f"2024-03-0{1 + i % 9} 12:{i % 60:02d}:00.000000000 +0000"))
        else:
            form = form or rng.choice(FORMATS)
            # The folder or zip is named by the student's id, now and then by their email.
            name = student if rng.random() < 0.8 else who[0]["email"]
            written = maker.write(base, name, files, links, form)
        manifest.append({"students": [w["sid"] for w in who], "submission": written, "kind": kind,
                         "format": form if not links else "mirrored",
                         "labs": sorted({lab_of(p) for p in files if p.startswith(("shaders/", "labs/"))}),
                         **done})
    if gradescope:
        with open(os.path.join(base, "submission_metadata.yml"), "w", encoding="utf-8") as f:
            f.write(gradescope_metadata(meta))
    with open(os.path.join(out, "roster.csv"), "w", encoding="utf-8") as f:
        f.write("SID,Name,Email\n")
        for p in everyone:
            f.write(f"{p['sid']},{p['name']},{p['email']}\n")
    with open(os.path.join(out, "manifest.json"), "w", encoding="utf-8") as f:
        json.dump({"labs": labs, "seed": seed, "gradescope": gradescope, "graded_into": graded_into,
                   "absent": [p["sid"] for p in everyone[len(submitters):]], "submissions": manifest}, f, indent=2)
    return manifest


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("out")
    p.add_argument("n", type=int)
    p.add_argument("--labs", default="1,2,3,4")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--gradescope", action="store_true", help="Gradescope's export instead of a folder per student")
    p.add_argument("--graded-into", help="the grade-class --out these will be graded into (for the attacks' @OUT@)")
    p.add_argument("--kinds", help="a cycle of kinds to follow instead of drawing them, each "
                                   "KIND[=NN_lab/name][@FORMAT], e.g. correct@zip-flat,mistake=01_diffuse/no_falloff,hang")
    p.add_argument("--absent", type=int, default=3, help="students on the roster with no submission")
    a = p.parse_args()
    labs = sorted({int(x) for x in a.labs.split(",") if x.strip()})
    try:
        cycle = [parse_kind(k) for k in a.kinds.split(",")] if a.kinds else None
    except ValueError as e:
        p.error(str(e))
    if a.n < 1:
        p.error("N: at least 1")
    out = os.path.abspath(a.out)
    graded_into = os.path.abspath(a.graded_into) if a.graded_into else out + ".graded"
    manifest = make(out, a.n, labs, a.seed, a.gradescope, graded_into, cycle, a.absent)
    counts = {}
    for m in manifest:
        counts[m["kind"]] = counts.get(m["kind"], 0) + 1
    print(f"wrote {out}: {len(manifest)} submissions ({', '.join(f'{v} {k}' for k, v in sorted(counts.items()))}), "
          "roster.csv, manifest.json")


if __name__ == "__main__":
    main()
