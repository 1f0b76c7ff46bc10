#!/usr/bin/env python3
"""Writes scenarios/paper_replication_path.csv: the reference path of the paper replication.

In the trocar frame (m; z < 0 inside the body): from the incision point straight along -z for
ENTRY metres (the tool's approach direction, so the tip never has to move sideways at the
pivot), then a smooth 3D loop p(t) = E0 + RC (sin t a + (1 - cos t) b1) + H sin^2(t) b2,
t in [0, 1.75 pi], with a = (0, 0, -1), b1 = x, b2 = a x b1 = -y. Its tangent at t = 0 is a,
so the loop leaves the entry without a corner. Sampled every STEP metres of parameter length.
The whole path stays inside a sphere of radius 30 mm centred 30 mm below the incision point.
"""
import math
import sys

ENTRY, RC, H, STEP = 0.030, 0.006, 0.004, 0.00025


def main(out):
    a, b1, b2 = (0.0, 0.0, -1.0), (1.0, 0.0, 0.0), (0.0, -1.0, 0.0)
    pts = []
    n_entry = round(ENTRY / STEP)
    for i in range(n_entry + 1):
        pts.append((0.0, 0.0, 0.0 - ENTRY * i / n_entry + 0.0))
    e0 = pts[-1]
    t_end = 1.75 * math.pi
    n_loop = round(RC * t_end / STEP)
    for i in range(1, n_loop + 1):
        t = t_end * i / n_loop
        c = (math.sin(t), 1.0 - math.cos(t), math.sin(t) ** 2)
        pts.append(tuple(e0[k] + RC * (c[0] * a[k] + c[1] * b1[k]) + H * c[2] * b2[k] for k in range(3)))
    with open(out, "w") as f:
        f.write("# paper replication path (trocar frame, m), written by tools/make_replication_path.py\n")
        f.write("x_m,y_m,z_m\n")
        for p in pts:
            f.write("%.9f,%.9f,%.9f\n" % p)
    length = sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1))
    print("%s: %d points, %.4f m" % (out, len(pts), length))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/paper_replication_path.csv")
