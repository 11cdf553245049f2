#!/usr/bin/env python3
"""Elastic branch of nanoindentation runs: least-squares fit of P = C d^1.5 (Hertz form) over a
depth window, for one or more run folders (each with history.csv), printed as a table with the
ratio of each C to the first run's.

usage: /usr/bin/python3 viz/indent_elastic_fit.py REF_RUN [RUN ...] [--dmin 0.5] [--dmax 3]
Columns: C (eV/Å^2.5), C / C_ref - 1, the force maximum (eV/Å) and its depth (Å).
"""
import argparse
import csv
import os
import sys


def read(run):
    path = os.path.join(run, "history.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or "indenter_depth[A]" not in rows[0]:
        sys.exit(f"{path}: no indenter_depth[A] column (not a nanoindentation run?)")
    d = [float(r["indenter_depth[A]"]) for r in rows]
    p = [float(r["indenter_force[eV/A]"]) for r in rows]
    return d, p


def fit(d, p, dmin, dmax):
    # P = C d^1.5, least squares in C: C = sum(P d^1.5) / sum(d^3)
    pairs = [(x, y) for x, y in zip(d, p) if dmin <= x <= dmax]
    if len(pairs) < 3:
        sys.exit(f"fewer than 3 history rows with {dmin} <= depth <= {dmax} Å")
    return sum(y * x**1.5 for x, y in pairs) / sum(x**3 for x, _ in pairs), len(pairs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="run folders; the first is the reference")
    ap.add_argument("--dmin", type=float, default=0.5, help="depth window start (Å)")
    ap.add_argument("--dmax", type=float, default=3.0, help="depth window end (Å)")
    a = ap.parse_args()
    if not 0 <= a.dmin < a.dmax:
        ap.error(f"need 0 <= --dmin < --dmax (Å), got {a.dmin}, {a.dmax}")
    ref = None
    print(f"elastic branch P = C d^1.5 over {a.dmin} <= d <= {a.dmax} Å")
    print(f"{'run':<28} {'C[eV/A^2.5]':>12} {'vs ref':>8} {'Pmax[eV/A]':>11} {'at d[A]':>8}")
    for run in a.runs:
        d, p = read(run)
        c, _ = fit(d, p, a.dmin, a.dmax)
        ref = c if ref is None else ref
        k = max(range(len(p)), key=lambda i: p[i])
        print(f"{os.path.basename(os.path.normpath(run)):<28} {c:12.3f} {100 * (c / ref - 1):+7.1f}% "
              f"{p[k]:11.1f} {d[k]:8.2f}")


if __name__ == "__main__":
    main()
