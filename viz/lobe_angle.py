#!/usr/bin/python3
"""Angular profile of the von Mises stress under the indenter (the 45° lobes of the paper's Fig. 5).

usage: /usr/bin/python3 viz/lobe_angle.py RUN_DIR [--time T] [--slab 2.0] [--r 4 14] [--radius 20]
           [--mode section|cross|axisymmetric]

Takes the VTU nearest to time T (ps; default the last) of RUN_DIR/particles.pvd, the particles of
the x–y mid-section (|z − z_mid| < slab Å), and the indenter tip (x_mid, indenter_y − R) from
RUN_DIR/history.csv at that time. For particles at distance r1 ≤ r ≤ r2 below the tip, it bins
the angle θ from the downward vertical (|θ|, both sides folded, 10° bins) and prints the mean
von Mises stress per bin and the angle of the largest mean. Prints only; no plot.
--mode cross: the x-y section and the z-y section through the axis together (x and z are
equivalent on the (010) surface, where the {111} slip traces in both sections run at +-45°), twice
the particles; --mode axisymmetric: every particle, the polar angle from the downward indenter
axis (distance from the axis in x-z against the depth below the tip).
"""
import argparse
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--time", type=float, default=None, help="ps (default: last file)")
    ap.add_argument("--slab", type=float, default=2.0, help="half thickness of the section (Å)")
    ap.add_argument("--r", type=float, nargs=2, default=[4.0, 14.0], help="ring r1 r2 (Å)")
    ap.add_argument("--radius", type=float, default=20.0, help="indenter radius R (Å)")
    ap.add_argument("--mode", choices=["section", "cross", "axisymmetric"], default="section",
                    help="x-y section; x-y and z-y sections; all particles (polar angle)")
    a = ap.parse_args()
    pvd = ET.parse(os.path.join(a.run, "particles.pvd")).getroot()
    files = [(float(d.get("timestep")), d.get("file")) for d in pvd.iter("DataSet")]
    if not files:
        print("no VTU files in", a.run, file=sys.stderr)
        return 1
    t, name = files[-1] if a.time is None else min(files, key=lambda f: abs(f[0] - a.time))
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(os.path.join(a.run, name))
    r.Update()
    g = r.GetOutput()
    x = vtk_to_numpy(g.GetPoints().GetData())
    vm = vtk_to_numpy(g.GetPointData().GetArray("von_mises"))
    rows = list(csv.DictReader(open(os.path.join(a.run, "history.csv"))))
    row = min(rows, key=lambda q: abs(float(q["time[ps]"]) - t))
    tip_y = float(row["indenter_y[A]"]) - a.radius
    xm = 0.5 * (x[:, 0].min() + x[:, 0].max())
    zm = 0.5 * (x[:, 2].min() + x[:, 2].max())
    bins = [[0.0, 0] for _ in range(9)]
    for p, v in zip(x, vm):
        if a.mode == "axisymmetric":
            dx = math.hypot(p[0] - xm, p[2] - zm)
        elif abs(p[2] - zm) < a.slab:
            dx = p[0] - xm
        elif a.mode == "cross" and abs(p[0] - xm) < a.slab:
            dx = p[2] - zm
        else:
            continue
        dy = p[1] - tip_y
        rr = math.hypot(dx, dy)
        if dy >= 0 or not (a.r[0] <= rr <= a.r[1]):
            continue
        k = min(int(math.degrees(math.atan2(abs(dx), -dy)) // 10), 8)
        bins[k][0] += v
        bins[k][1] += 1
    print(f"{name}: t = {t:g} ps, tip at x = {xm:.2f}, y = {tip_y:.2f} Å, depth "
          f"{float(row['indenter_depth[A]']):.2f} Å; ring {a.r[0]:g}-{a.r[1]:g} Å"
          + {"axisymmetric": ", all particles (polar angle)",
             "section": f", section |z - z_mid| < {a.slab:g} Å",
             "cross": f", sections |z - z_mid| and |x - x_mid| < {a.slab:g} Å"}[a.mode])
    print("angle from vertical (deg)  particles  mean von Mises (GPa)")
    best = None
    for k, (s, n) in enumerate(bins):
        mean = s / n if n else float("nan")
        print(f"  {10 * k:3d}-{10 * k + 10:3d}              {n:5d}      {mean:8.2f}")
        if n and (best is None or mean > best[1]):
            best = (k, mean)
    if best:
        print(f"largest mean von Mises at {10 * best[0]}-{10 * best[0] + 10} deg from the vertical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
