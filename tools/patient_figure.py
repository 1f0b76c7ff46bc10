#!/usr/bin/env python3
"""Draws docs/img/clearance_task.png: abdomen_close.yaml's clearance over time, with the
clearance task and without it (control.clearance.gain 0), from the runs' timeseries.csv.

Usage: tools/patient_figure.py --rcmsim BUILD/rcmsim [--out docs/img/clearance_task.png]
Needs gnuplot. About 5 s.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def series(binary, tmp, name, extra):
    out = os.path.join(tmp, name)
    # exit 4: an expect threshold missed (the run without the task misses clearance_min)
    code = subprocess.run([binary, "run", os.path.join(ROOT, "scenarios/abdomen_close.yaml"), "--quiet",
                           "--no-plots", "--out", out] + extra, stderr=subprocess.DEVNULL).returncode
    if code not in (0, 4):
        sys.exit("patient_figure: the run %s ended with exit %d" % (name, code))
    rows = []
    with open(os.path.join(out, "timeseries.csv")) as f:
        r = csv.DictReader(f)
        for i, row in enumerate(r):
            if i % 20 == 0 and row["clearance_m"]:
                rows.append((float(row["t_s"]), 1e3 * float(row["clearance_m"])))
    path = os.path.join(tmp, name + ".dat")
    with open(path, "w") as f:
        f.writelines("%.3f %.4f\n" % p for p in rows)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rcmsim", required=True)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs/img/clearance_task.png"))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        on = series(a.rcmsim, tmp, "on", [])
        off = series(a.rcmsim, tmp, "off", ["--param", "control.clearance.gain=0"])
        script = f"""set terminal pngcairo size 1000,420 font ",10"
set output "{a.out}"
set grid lc rgb "#dddddd"
set key bottom left
set xlabel "time [s]"
set ylabel "clearance [mm]"
set title "abdomen_close.yaml: the arm's smallest distance to the abdomen" noenhanced
set arrow 1 from graph 0, first 50 to graph 1, first 50 nohead dt 2 lc rgb "#888888"
set label 1 "control.clearance.distance" at graph 0.02, first 51.5 tc rgb "#666666"
plot "{on}" using 1:2 with lines lw 2 lc rgb "#e0560d" title "clearance task on (gain 2 1/s)", \\
     "{off}" using 1:2 with lines lw 2 lc rgb "#1f4fd8" title "task off"
"""
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    print("patient_figure: wrote", a.out)


if __name__ == "__main__":
    sys.exit(main())
