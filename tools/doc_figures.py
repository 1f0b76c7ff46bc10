#!/usr/bin/env python3
"""Regenerates, or checks, the measured figures that the docs and the scenarios quote.

Two kinds of figures are kept by this tool, so that none can drift from what the binary does:

1. Tables in docs/*.md between a spec comment and an end marker:

       <!-- figures columns=label,rcm_max:um,path_rms+path_max,force_max,end
       row | none | scenarios/default.yaml --param control.lambda=5
       static | paper | 0.026 mm | ...
       -->
       | header | ... |          (the header and its separator line are kept as written)
       | --- | ... |
       | generated rows ... |
       <!-- end figures -->

   Each `row` runs `rcmsim run SCENARIO ARGS --no-plots` (paths from the repository's root)
   and fills the columns from its metrics.json; a `static` row is copied as written (a
   published figure, not ours). Column names are listed in COLUMNS below; `NAME:UNIT` scales a
   length to mm or um and appends the unit, and `A+B` joins two columns with " / ".

2. In scenarios/*.yaml, each `expect` key whose comment says `measured V` is checked against
   the scenario's own run (the band itself is the scenario's, and `rcmsim test` checks it).

Usage:
    tools/doc_figures.py --rcmsim BUILD/rcmsim [--write] [FILE...]

Without --write it checks: every generated number must equal the quoted one within 2 % (the
quoted numbers carry 2 to 3 digits), and every other cell must be equal. It prints each
mismatch and exits 1 if there is one; exit 2 for a malformed spec. With --write it rewrites
the tables and the `measured` values in place. About 15 s on 2 cores.
"""
import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
REL_TOL = 0.02


def stat(section, name, key):
    def get(m):
        s = m.get(section) or {}
        v = s.get(name)
        return None if not v else v.get(key)
    return get


def ins(name, key):
    return stat("insertion", name, key)


LENGTHS = {
    "rcm_max": ins("rcm_error_m", "max"), "rcm_rms": ins("rcm_error_m", "rms"),
    "rcm_std": ins("rcm_error_m", "std"), "rcm_mean": ins("rcm_error_m", "mean"),
    "path_max": ins("path_error_m", "max"), "path_rms": ins("path_error_m", "rms"),
    "path_std": ins("path_error_m", "std"), "path_mean": ins("path_error_m", "mean"),
    "displacement_max": ins("trocar_displacement_m", "max"),
    "rcm_trocar_max": ins("rcm_error_trocar_m", "max"), "rcm_trocar_rms": ins("rcm_error_trocar_m", "rms"),
    "estimate_max": ins("incision_estimate_error_m", "max"),
    "clearance_min": lambda m: (m.get("clearance") or {}).get("min_m"),
}


def end_text(m):
    if m["end_reason"] == "path_end":
        return "path end"
    if m["end_reason"] == "duration":
        return "duration"
    reason = m.get("abort_reason") or "abort"
    return "aborted (%s)" % reason.split(":")[0]


def fmt3(x):
    return "-" if x is None else "%.3g" % x


def fmt_s(x):
    return "-" if x is None else "%.2f" % x


OTHERS = {
    "force_max": lambda m: fmt3(ins("trocar_force_n", "max")(m)),
    "force_rms": lambda m: fmt3(ins("trocar_force_n", "rms")(m)),
    "insertion_s": lambda m: fmt_s(m["insertion"].get("duration_s")),
    "approach_s": lambda m: fmt_s(m["approach"].get("duration_s")),
    "progress": lambda m: "%.3g" % m["insertion"]["path_progress"],
    "ratios": lambda m: "%.3g / %.3g / %.3g" % (m["command"]["max_velocity_ratio"],
                                              m["command"]["max_acceleration_ratio"],
                                              m["command"]["max_jerk_ratio"]),
    "net_steps": lambda m: "%d" % m["command"]["limited_steps"],
    "jerk_ratio": lambda m: "%.2f" % m["command"]["max_jerk_ratio"],
    "admissible": lambda m: "yes" if m["command"]["admissible"] else "no",
    "end": end_text,
    "clearance_part": lambda m: ("%s (%s)" % (m["clearance"]["link"], m["clearance"]["body"])
                                 if m.get("clearance") else "-"),
}
SCALE = {"m": (1.0, ""), "mm": (1e3, " mm"), "um": (1e6, " µm")}


class SpecError(Exception):
    pass


def cell(column, label, m):
    parts = []
    for part in column.split("+"):
        name, _, unit = part.partition(":")
        if name == "label":
            parts.append(label)
        elif name in LENGTHS:
            if unit not in ("", "m", "mm", "um"):
                raise SpecError("column %s: unit must be m, mm or um" % part)
            v = LENGTHS[name](m)
            factor, suffix = SCALE[unit or "m"]
            parts.append("-" if v is None else fmt3(v * factor) + suffix)
        elif name in OTHERS:
            text = OTHERS[name](m)
            parts.append(text + (" " + unit if unit and text != "-" else ""))
        else:
            raise SpecError("unknown column '%s' (known: label, %s)" %
                            (name, ", ".join(sorted(list(LENGTHS) + list(OTHERS)))))
    return " / ".join(parts)


def run_scenario(binary, args, tmp, index):
    out = os.path.join(tmp, "run%d" % index)
    argv = shlex.split(args)
    if not argv:
        raise SpecError("a row needs a scenario")
    scenario = os.path.join(ROOT, argv[0])
    cmd = [binary, "run", scenario] + argv[1:] + ["--quiet", "--no-plots", "--out", out]
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    path = os.path.join(out, "metrics.json")
    if p.returncode in (1, 2) or not os.path.exists(path):
        raise SpecError("%s: exit %d: %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))
    with open(path) as f:
        return json.load(f)


BLOCK = re.compile(r"(<!-- figures columns=(\S+)\n(.*?)-->\n)(.*?)(<!-- end figures -->)", re.S)


def parse_rows(spec):
    rows = []
    for line in spec.splitlines():
        line = line.strip()
        if not line:
            continue
        kind, _, rest = line.partition("|")
        kind = kind.strip()
        if kind == "row":
            label, _, args = rest.partition("|")
            rows.append(("row", label.strip(), args.strip()))
        elif kind == "static":
            rows.append(("static", rest.strip(), None))
        else:
            raise SpecError("spec line must start with 'row |' or 'static |': %s" % line)
    return rows


def collect_runs(texts):
    runs = set()
    for text in texts.values():
        for b in BLOCK.finditer(text):
            for kind, _, args in parse_rows(b.group(3)):
                if kind == "row":
                    runs.add(args)
    return runs


def render_block(match, metrics):
    columns = match.group(2).split(",")
    body = match.group(4).splitlines()
    header = [l for l in body[:2] if l.startswith("|")]
    if len(header) != 2:
        raise SpecError("a figures table needs its header and separator lines")
    lines = list(header)
    for kind, label, args in parse_rows(match.group(3)):
        if kind == "static":
            lines.append("| " + label + " |")
        else:
            lines.append("| " + " | ".join(cell(c, label, metrics[args]) for c in columns) + " |")
    return match.group(1) + "\n".join(lines) + "\n" + match.group(5)


NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def same_text(a, b):
    """Equal, but numbers only within REL_TOL."""
    na, nb = NUMBER.findall(a), NUMBER.findall(b)
    if NUMBER.sub("#", a) != NUMBER.sub("#", b) or len(na) != len(nb):
        return False
    for x, y in zip(na, nb):
        x, y = float(x), float(y)
        if abs(x - y) > REL_TOL * max(abs(x), abs(y)):
            return False
    return True


EXPECT_KEYS = {
    "rcm_error_max": LENGTHS["rcm_max"], "rcm_error_rms": LENGTHS["rcm_rms"],
    "rcm_error_trocar_max": LENGTHS["rcm_trocar_max"],
    "path_error_rms": LENGTHS["path_rms"], "path_error_std": LENGTHS["path_std"],
    "path_error_max": LENGTHS["path_max"],
    "trocar_force_max": ins("trocar_force_n", "max"),
    "clearance_min": LENGTHS["clearance_min"],
}
MEASURED = re.compile(r"^(\s+)(\w+):(\s*\S+\s*#.*?measured )(\S+)(.*)$")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rcmsim", required=True, help="the rcmsim binary")
    ap.add_argument("--write", action="store_true", help="rewrite the figures in place")
    ap.add_argument("files", nargs="*", help="default: docs/*.md and scenarios/*.yaml")
    a = ap.parse_args()
    files = a.files or sorted(
        [os.path.join(ROOT, "docs", f) for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md")] +
        [os.path.join(ROOT, "scenarios", f) for f in os.listdir(os.path.join(ROOT, "scenarios")) if f.endswith(".yaml")])
    texts = {f: open(f, encoding="utf-8").read() for f in files}
    try:
        runs = sorted(collect_runs({f: t for f, t in texts.items() if f.endswith(".md")}))
        runs += [os.path.relpath(f, ROOT) for f in files if f.endswith(".yaml") and "measured " in texts[f]]
        with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(os.cpu_count() or 2) as pool:
            results = list(pool.map(lambda ia: run_scenario(a.rcmsim, ia[1], tmp, ia[0]), enumerate(runs)))
        metrics = dict(zip(runs, results))
        mismatches = 0
        for f, text in texts.items():
            new = text
            if f.endswith(".md"):
                new = BLOCK.sub(lambda b: render_block(b, metrics), text)
            elif os.path.relpath(f, ROOT) in metrics:
                m = metrics[os.path.relpath(f, ROOT)]
                out = []
                for line in text.split("\n"):
                    g = MEASURED.match(line)
                    if g and g.group(2) in EXPECT_KEYS and EXPECT_KEYS[g.group(2)](m) is not None:
                        line = "%s%s:%s%s%s" % (g.group(1), g.group(2), g.group(3),
                                               "%.3g" % EXPECT_KEYS[g.group(2)](m), g.group(5))
                    out.append(line)
                new = "\n".join(out)
            if a.write:
                if new != text:
                    with open(f, "w", encoding="utf-8") as fh:
                        fh.write(new)
                    print("doc_figures: rewrote %s" % os.path.relpath(f, ROOT))
                continue
            old_lines, new_lines = text.split("\n"), new.split("\n")
            for i, (o, n) in enumerate(zip(old_lines, new_lines)):
                if o != n and not same_text(o, n):
                    mismatches += 1
                    print("%s:%d: quoted   %s\n%s:%d: measured %s" %
                          (os.path.relpath(f, ROOT), i + 1, o.strip(), os.path.relpath(f, ROOT), i + 1, n.strip()))
            if len(old_lines) != len(new_lines):
                mismatches += 1
                print("%s: a figures table has %d rows where the spec gives %d" %
                      (os.path.relpath(f, ROOT), len(old_lines), len(new_lines)))
        if not a.write:
            print("doc_figures: %d runs, %d mismatches (tolerance %g %%)" % (len(runs), mismatches, REL_TOL * 100))
        return 1 if mismatches else 0
    except SpecError as e:
        print("doc_figures: error: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
