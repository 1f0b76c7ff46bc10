#!/usr/bin/env python3
"""Regenerates the before/after table of docs/command-limits.md.

Runs every shipped scenario twice with the given rcmsim binary, with the command limits enforced
(the default) and with --param control.limits=report (the unlimited controller), and prints
the Markdown rows: the largest velocity / acceleration / jerk ratios, the safety net's steps,
RCM max, path RMS and the insertion's duration (after: with its ratio to before).

Usage: tools/limits_table.py BUILD/rcmsim [SCENARIO_DIR]   (about 10 s on 2 cores)
"""
import json
import os
import subprocess
import sys
import tempfile


def run(binary, scenario, out, extra):
    subprocess.run([binary, "run", scenario, "--quiet", "--no-plots", "--out", out] + extra,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def cells(m):
    c, i = m["command"], m["insertion"]
    ratios = "%.3g / %.3g / %.3g" % (c["max_velocity_ratio"], c["max_acceleration_ratio"],
                                     c["max_jerk_ratio"])
    rcm = i["rcm_error_m"]["max"] if i["rcm_error_m"] else None
    path = i["path_error_m"]["rms"] if i["path_error_m"] else None
    fmt = lambda x: "-" if x is None else "%.3g" % x
    return ratios, c["limited_steps"], fmt(rcm), fmt(path), i["duration_s"], m["end_reason"]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    binary = sys.argv[1]
    folder = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "scenarios")
    print("| scenario | mode | v / a / j ratio | net steps | RCM max (m) | path RMS (m) | insertion (s) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp:
        for name in sorted(f for f in os.listdir(folder) if f.endswith(".yaml")):
            sc = os.path.join(folder, name)
            before = run(binary, sc, os.path.join(tmp, name + ".before"), ["--param", "control.limits=report"])
            after = run(binary, sc, os.path.join(tmp, name + ".after"), [])
            b, a = cells(before), cells(after)
            b_dur = "%.2f" % b[4] if b[5] == "path_end" else "aborted (%s)" % (before["abort_reason"] or b[5])
            ratio = " (%.3fx)" % (a[4] / b[4]) if b[5] == "path_end" and b[4] else ""
            print("| %s | before | %s | - | %s | %s | %s |" % (name[:-5], b[0], b[2], b[3], b_dur))
            print("| | after | %s | %d | %s | %s | %.2f%s |" % (a[0], a[1], a[2], a[3], a[4], ratio))


if __name__ == "__main__":
    main()
