#!/usr/bin/python3
"""Force-depth curve of a Hertz run against P = (4/3) E* R^(1/2) d^(3/2) (docs/physics.md §11.4).

usage: /usr/bin/python3 viz/plot_hertz.py RUN_DIR OUT.png [--E 1.94173] [--nu 0.361] [--R 100]

Reads RUN_DIR/history.csv (columns indenter_depth[A], indenter_force[eV/A]); E in eV/Å³
(default saitoh2010), R in Å (the scene's radius). Prints the ratio table at whole-Ångström
depths and writes the plot. Headless (Agg).
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("png")
    ap.add_argument("--E", type=float, default=1.94173, help="Young's modulus (eV/Å³)")
    ap.add_argument("--nu", type=float, default=0.361)
    ap.add_argument("--R", type=float, default=100.0, help="indenter radius (Å)")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.run + "/history.csv")))
    d = [float(r["indenter_depth[A]"]) for r in rows]
    P = [float(r["indenter_force[eV/A]"]) for r in rows]
    Es = a.E / (1 - a.nu**2)
    hertz = lambda x: 4.0 / 3.0 * Es * a.R**0.5 * max(x, 0.0) ** 1.5
    print("depth[A]  P_mdsph[eV/A]  P_hertz[eV/A]  ratio")
    for target in [0.5, 1, 1.5, 2, 3, 4, 5, 6, 8, 10]:
        k = min(range(len(d)), key=lambda i: abs(d[i] - target))
        if abs(d[k] - target) < 0.1 and hertz(d[k]) > 0:
            print(f"{d[k]:7.2f}  {P[k]:13.2f}  {hertz(d[k]):13.2f}  {P[k] / hertz(d[k]):5.2f}")
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(d, P, label="mdsph")
    xs = [x * max(d) / 200 for x in range(201)]
    ax.plot(xs, [hertz(x) for x in xs], "k--", label="Hertz (4/3) E* √R d^1.5")
    ax.set_xlabel("depth d (Å)")
    ax.set_ylabel("indenter force P (eV/Å)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print("wrote", a.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
