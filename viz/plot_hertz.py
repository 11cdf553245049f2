#!/usr/bin/python3
"""Force-depth curve of a Hertz run against P = (4/3) M R^(1/2) d^(3/2) (docs/physics.md §11.4).

usage: /usr/bin/python3 viz/plot_hertz.py RUN_DIR OUT.png [--E 1.94173] [--nu 0.361] [--R 100]
           [--cubic C11 C12 C44] [--spacing 2.5576] [--fit 0.5 2.0] [--check 0.05]

Reads RUN_DIR/history.csv: indenter_force[eV/A] and the approach d. Where the run has the
column axis_y[A] (scenes/hertz.lua's probe of the top-layer particles next to the axis), d is the
drop of that surface plus spacing^2 / (4 R) (those particles sit spacing / sqrt(2) off the axis,
where the sphere's surface is that much higher); otherwise d is indenter_depth[A] (the sphere's
own depth, which includes its soft wall's penetration into the particles). M: the isotropic
E* = E / (1 - nu^2) (E in eV/Å³, default saitoh2010), or with --cubic (GPa, crystal axes = box
axes, the surface normal y) the cubic crystal's indentation modulus of viz/indentation_modulus.py.
Prints the ratio P / P_Hertz at whole depths and the least-squares C of P = C d^1.5 over --fit
against Hertz's (4/3) M sqrt(R); with --check TOL exits 1 when |C / C_Hertz - 1| > TOL. Writes the
plot. Headless (Agg).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

GPA = 160.21766208  # GPa per eV/Å³


def column(rows, name):
    for key in rows[0]:
        if key == name or key.startswith(name + "["):
            return [float(r[key]) for r in rows]
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("png")
    ap.add_argument("--E", type=float, default=1.94173, help="Young's modulus (eV/Å³)")
    ap.add_argument("--nu", type=float, default=0.361)
    ap.add_argument("--cubic", type=float, nargs=3, metavar=("C11", "C12", "C44"),
                    help="cubic elastic constants (GPa): M is the crystal's indentation modulus on (010)")
    ap.add_argument("--R", type=float, default=100.0, help="indenter radius (Å)")
    ap.add_argument("--spacing", type=float, default=2.5576, help="finest particle spacing (Å)")
    ap.add_argument("--fit", type=float, nargs=2, default=[0.5, 2.0], metavar=("D0", "D1"),
                    help="depth range (Å) of the fit of C")
    ap.add_argument("--check", type=float, help="exit 1 when |C / C_Hertz - 1| exceeds this")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(a.run, "history.csv"))))
    P = column(rows, "indenter_force")
    y = column(rows, "axis_y")
    if y is not None:
        d = [y[0] - v + a.spacing**2 / (4 * a.R) for v in y]
        d_name = "surface approach at the axis"
    else:
        d = column(rows, "indenter_depth")
        d_name = "indenter depth"
    if a.cubic:
        import numpy as np  # noqa: F401  (indentation_modulus needs it)
        from indentation_modulus import cubic_tensor, indentation_modulus
        M = indentation_modulus(cubic_tensor(*a.cubic), [0.0, 1.0, 0.0])[0] / GPA
        what = f"cubic C11 {a.cubic[0]:g}, C12 {a.cubic[1]:g}, C44 {a.cubic[2]:g} GPa on (010)"
    else:
        M = a.E / (1 - a.nu**2)
        what = f"isotropic E = {a.E * GPA:.1f} GPa, nu = {a.nu:g}"
    # P counts only where the sphere touches (P > 0) and the surface has moved down (d > 0).
    c_hertz = 4.0 / 3.0 * M * a.R**0.5
    hertz = lambda x: c_hertz * max(x, 0.0) ** 1.5
    print(f"{what}: M = {M * GPA:.2f} GPa; R = {a.R:g} Å; d = {d_name}")
    print("depth[A]  P_mdsph[eV/A]  P_hertz[eV/A]  ratio  a/spacing")
    for target in [0.25, 0.5, 1, 1.5, 2, 3, 4, 5, 6, 8, 10]:
        k = min(range(len(d)), key=lambda i: abs(d[i] - target))
        if abs(d[k] - target) < 0.05 and hertz(d[k]) > 0:
            print(f"{d[k]:7.2f}  {P[k]:13.2f}  {hertz(d[k]):13.2f}  {P[k] / hertz(d[k]):5.3f}"
                  f"  {(a.R * d[k]) ** 0.5 / a.spacing:9.1f}")
    sel = [(x, f) for x, f in zip(d, P) if a.fit[0] <= x <= a.fit[1] and f > 0]
    status = 0
    if len(sel) >= 3:
        C = sum(f * x**1.5 for x, f in sel) / sum(x**3 for x, _ in sel)
        rel = C / c_hertz - 1
        print(f"fit over {a.fit[0]:g}-{a.fit[1]:g} Å ({len(sel)} rows): C = {C:.4f} eV/Å^2.5 against "
              f"Hertz (4/3) M sqrt(R) = {c_hertz:.4f}: {100 * rel:+.2f} %")
        if a.check is not None:
            ok = abs(rel) <= a.check
            print(f"{'PASS' if ok else 'FAIL'}: |C / C_Hertz - 1| = {abs(rel):.4f} "
                  f"{'<=' if ok else '>'} {a.check:g}")
            status = 0 if ok else 1
    else:
        print(f"fewer than 3 rows with {a.fit[0]:g} <= d <= {a.fit[1]:g} Å: no fit")
        status = 1 if a.check is not None else 0
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(d, P, label=f"mdsph ({d_name})")
    xs = [x * max(d) / 200 for x in range(201)]
    ax.plot(xs, [hertz(x) for x in xs], "k--", label=f"Hertz (4/3) M √R d^1.5, M = {M * GPA:.0f} GPa")
    ax.axvspan(a.fit[0], a.fit[1], color="0.9", zorder=0, label="fit range")
    ax.set_xlabel("depth d (Å)")
    ax.set_ylabel("indenter force P (eV/Å)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print("wrote", a.png)
    return status


if __name__ == "__main__":
    sys.exit(main())
