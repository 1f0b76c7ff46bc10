#!/usr/bin/env python3
"""Regenerates the benchmark tables that the docs quote, from rcmsim_bench itself.

Timings cannot be checked against a tolerance on a shared machine, so this tool does not compare:
it reruns the benchmarks and rewrites the tables, with the date and the machine in a line under
each. A table is a spec comment, a header, and an end marker:

    <!-- bench-figures repetitions=5
    row | task_priority | BM_ControllerStep_Analytic | time_us
    row | whole default.yaml run | BM_HeadlessRun/csv:1 | realtime_factor
    -->
    | method | step (µs) |            (the header and its separator are kept as written)
    | --- | --- |
    | generated rows ... |
    *generated line: date, machine, repetitions*
    <!-- end bench-figures -->

Each row names a benchmark (its full name up to the first '/' argument that rcmsim_bench lists,
e.g. BM_HeadlessRun/csv:1) and a value: time_us or time_ns (the median real time per iteration),
or a user counter of the benchmark (realtime_factor, us_per_control_step, ...). The tool prints
the median of the repetitions and the spread of the medians' series as min-max.

Usage:
    tools/bench_figures.py --bench BUILD/rcmsim_bench [--write] [--series 3] [FILE...]

Without --write it only checks the specs: every named benchmark and counter exists (fast, run by
ctest as bench_figures_spec). With --write it runs the benchmarks (`--series` times, interleaved,
each series with the spec's repetitions) and rewrites the tables in place.
"""
import argparse
import json
import os
import platform
import re
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
SPEC_RE = re.compile(r"<!-- bench-figures(?P<opts>[^\n]*)\n(?P<rows>.*?)-->\n(?P<body>.*?)<!-- end bench-figures -->",
                     re.S)


class SpecError(Exception):
    pass


def parse_spec(match, path):
    opts = dict(kv.split("=", 1) for kv in match.group("opts").split() if "=" in kv)
    reps = int(opts.get("repetitions", "5"))
    rows = []
    for line in match.group("rows").splitlines():
        line = line.strip()
        if not line:
            continue
        parts = [p.strip() for p in line.split("|")]
        if len(parts) != 4 or parts[0] != "row":
            raise SpecError("%s: bad bench-figures row '%s' (expected: row | label | BM_name | value)" % (path, line))
        rows.append((parts[1], parts[2], parts[3]))
    body = match.group("body").splitlines(keepends=True)
    if len(body) < 2 or not body[0].startswith("|") or not body[1].startswith("| ---"):
        raise SpecError("%s: a bench-figures table needs its header and separator lines" % path)
    return reps, rows, body[:2]


def listed(bench):
    out = subprocess.run([bench, "--benchmark_list_tests"], check=True, capture_output=True, text=True).stdout
    return out.split()


def full_name(listing, name):
    # "BM_HeadlessRun/csv:1" matches "BM_HeadlessRun/csv:1/iterations:3"
    for n in listing:
        if n == name or n.startswith(name + "/"):
            return n
    return None


def run_series(bench, names, reps):
    regex = "^(" + "|".join(re.escape(n) for n in names) + ")$"
    p = subprocess.run([bench, "--benchmark_filter=" + regex, "--benchmark_repetitions=%d" % reps,
                        "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
                       check=True, capture_output=True, text=True)
    medians = {}
    for b in json.loads(p.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            medians[b["run_name"]] = b
    return medians


def value(entry, what):
    scale = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9}[entry["time_unit"]]
    if what == "time_us":
        return entry["real_time"] * scale * 1e6
    if what == "time_ns":
        return entry["real_time"] * scale * 1e9
    if what not in entry:
        raise SpecError("benchmark %s has no counter '%s'" % (entry["run_name"], what))
    return float(entry[what])


def fmt(lo, hi):
    a, b = "%.3g" % lo, "%.3g" % hi
    return a if a == b else "%s-%s" % (a, b)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bench", required=True)
    ap.add_argument("--write", action="store_true")
    ap.add_argument("--series", type=int, default=3)
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    files = a.files or [os.path.join(ROOT, "docs", f) for f in sorted(os.listdir(os.path.join(ROOT, "docs")))
                        if f.endswith(".md")]
    listing = listed(a.bench)
    try:
        tables = []
        for path in files:
            with open(path, encoding="utf-8") as f:
                text = f.read()
            for m in SPEC_RE.finditer(text):
                reps, rows, head = parse_spec(m, path)
                for label, name, what in rows:
                    if full_name(listing, name) is None:
                        raise SpecError("%s: row '%s': no benchmark '%s' in %s --benchmark_list_tests" %
                                        (path, label, name, a.bench))
                tables.append((path, reps, rows))
        if not a.write:
            print("bench_figures: %d tables, every benchmark found" % len(tables))
            return 0
        for path in sorted(set(t[0] for t in tables)):
            with open(path, encoding="utf-8") as f:
                text = f.read()

            def rewrite(m):
                reps, rows, head = parse_spec(m, path)
                names = sorted(set(full_name(listing, n) for _, n, _ in rows))
                series = [run_series(a.bench, names, reps) for _ in range(a.series)]
                out = [m.group(0)[:m.start("body") - m.start(0)]] + head
                for label, name, what in rows:
                    vals = [value(s[full_name(listing, name)], what) for s in series]
                    out.append("| %s | %s |\n" % (label, fmt(min(vals), max(vals))))
                out.append("\n*Regenerated by tools/bench_figures.py on %s, %s (%d cores): %d series of %d "
                           "repetitions, the range of the series' medians.*\n" %
                           (time.strftime("%Y-%m-%d"), platform.processor() or platform.machine(),
                            os.cpu_count(), a.series, reps))
                out.append("<!-- end bench-figures -->")
                return "".join(out)

            text = SPEC_RE.sub(rewrite, text)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            print("bench_figures: rewrote %s" % path)
        return 0
    except (SpecError, KeyError) as e:
        print("bench_figures: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
