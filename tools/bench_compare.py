#!/usr/bin/env python3
"""Paired benchmark comparison: an old rcmsim_bench against a new one, in alternating rounds.

Machines drift (frequency scaling, neighbours on a shared host), so two benchmark runs made
minutes apart do not compare. This runs the two binaries in turn, old then new then new then
old (ABBA, so that a drift within a round cancels), for --rounds rounds, and reports for every
benchmark and counter the median of each binary and the median of the per-round ratios
new/old with their range. Quote the ratio, not the absolute times.

    tools/bench_compare.py --old-rev HEAD~1 --new build/rcmsim_bench \\
        --filter 'BM_HeadlessRun/csv:0|BM_ControllerStep_Analytic$' --rounds 5

--old-rev REV builds rcmsim_bench of that revision in a git worktree under --work (Release,
no tests), once; --old BIN takes a binary already built. The new side is --new BIN (default
build/rcmsim_bench). Exit 0 when every run succeeded, 1 on a failed run or build, 2 on a bad
command line. docs/performance.md quotes its output.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys


def build_revision(rev, work):
    src = os.path.join(work, "src")
    build = os.path.join(work, "build")
    binary = os.path.join(build, "rcmsim_bench")
    if not os.path.isdir(src):
        subprocess.run(["git", "worktree", "add", "--detach", src, rev], check=True)
    else:
        subprocess.run(["git", "-C", src, "checkout", "--detach", rev], check=True)
    subprocess.run(["cmake", "-S", src, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                    "-DRCMSIM_BUILD_TESTS=OFF", "-DRCMSIM_PYTHON=OFF"], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build, "--target", "rcmsim_bench", "-j",
                    str(os.cpu_count() or 2)], check=True, stdout=subprocess.DEVNULL)
    return binary


def run_once(binary, bench_filter, min_time):
    cmd = [binary, "--benchmark_filter=" + bench_filter, "--benchmark_format=json"]
    if min_time:
        cmd.append("--benchmark_min_time=%g" % min_time)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s exited %d: %s" % (binary, r.returncode, r.stderr.strip()[-400:]))
    out = {}
    for b in json.loads(r.stdout)["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        figures = {"real_time_" + b.get("time_unit", "ns"): float(b["real_time"])}
        for key, value in b.items():
            if key in ("real_time", "cpu_time", "iterations", "repetitions", "repetition_index",
                       "threads", "family_index", "per_family_instance_index"):
                continue
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                figures[key] = float(value)
        out[b["name"]] = figures
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    side = p.add_mutually_exclusive_group(required=True)
    side.add_argument("--old", help="the old rcmsim_bench binary")
    side.add_argument("--old-rev", help="a git revision whose rcmsim_bench is built and used")
    p.add_argument("--new", default="build/rcmsim_bench", help="the new binary (default %(default)s)")
    p.add_argument("--filter", default="BM_HeadlessRun/csv:0|BM_ControllerStep_Analytic$",
                   help="--benchmark_filter regex (default %(default)s)")
    p.add_argument("--rounds", type=int, default=5, help="ABBA rounds (default %(default)s)")
    p.add_argument("--min-time", type=float, default=0.0,
                   help="--benchmark_min_time per run in s (default: the benchmark's own)")
    p.add_argument("--work", default="/tmp/rcmsim_bench_compare",
                   help="worktree and build folder for --old-rev (default %(default)s)")
    a = p.parse_args()
    if a.rounds < 1:
        p.error("--rounds must be >= 1")
    try:
        old = build_revision(a.old_rev, a.work) if a.old_rev else a.old
        for b in (old, a.new):
            if not os.access(b, os.X_OK):
                print("bench_compare: %s is not an executable" % b, file=sys.stderr)
                return 1
        runs = {"old": [], "new": []}
        for k in range(a.rounds):
            for which in (("old", "new", "new", "old") if k % 2 == 0 else ("new", "old", "old", "new")):
                runs[which].append(run_once(old if which == "old" else a.new, a.filter, a.min_time))
                print("round %d/%d: %s done" % (k + 1, a.rounds, which), file=sys.stderr)
    except (subprocess.CalledProcessError, RuntimeError) as e:
        print("bench_compare: %s" % e, file=sys.stderr)
        return 1
    print("old: %s\nnew: %s\n%d ABBA rounds (%d runs of each)\n" %
          (a.old_rev or a.old, a.new, a.rounds, len(runs["old"])))
    print("| benchmark | figure | old median | new median | new/old median (range) |")
    print("| --- | --- | --- | --- | --- |")
    names = sorted(set(runs["old"][0]) & set(runs["new"][0]))
    for name in names:
        for fig in sorted(runs["old"][0][name]):
            o = [r[name][fig] for r in runs["old"] if name in r and fig in r[name]]
            n = [r[name][fig] for r in runs["new"] if name in r and fig in r[name]]
            if not o or not n:
                continue
            ratios = [y / x for x, y in zip(o, n) if x != 0]  # run i of old against run i of new
            ratio = "%.3f (%.3f-%.3f)" % (statistics.median(ratios), min(ratios), max(ratios)) if ratios else "-"
            print("| %s | %s | %.4g | %.4g | %s |" % (name, fig, statistics.median(o), statistics.median(n), ratio))
    return 0


if __name__ == "__main__":
    sys.exit(main())
