#!/usr/bin/env python3
"""sigma_yy along the indentation axis of scenes/nanoindent.lua runs, one curve per run, on one plot.

usage: /usr/bin/python3 viz/plot_axis_stress.py --step N [--halfwidth 6] [--out axis.png]
           LABEL=RUN_DIR [LABEL=RUN_DIR ...]

For each run, RUN_DIR/particles_NNNNNN.vtu at step N (VTKWriter; its `stress` array, GPa, tension
positive, the time average of the file) and RUN_DIR/particles_000000.vtu (the reference
positions, matched by `id`). The particles within halfwidth Å of the axis in x and z (the axis is
the middle of the slab, as the scene's control volumes) are grouped by their (010) layer at step 0
(layer spacing a0 / 2 = 2.03 Å); each curve is the layer's mean sigma_yy against the layer's
initial depth below the surface (Å). The MD and SPH particles of a hybrid are drawn with one
line, SPH layers with open markers, and a dotted line marks each hybrid's MD-SPH interface.
Prints the table (depth, sigma_yy per run). Needs python3-vtk9 and matplotlib
(/usr/bin/python3 on Debian 12).
"""
import argparse
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

A0 = 4.05996  # LJ aluminium lattice constant (Å), the scene's lj_aluminium.a0
DL = A0 / 2   # (010) layer spacing (Å)


def read(path):
    if not os.path.isfile(path):
        sys.exit(f"no file {path} (run with vtk_every dividing the step)")
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    o = r.GetOutput()
    pd = o.GetPointData()
    for name in ("id", "kind", "stress"):
        if pd.GetArray(name) is None:
            sys.exit(f"{path}: no '{name}' array")
    ids = vtk_to_numpy(pd.GetArray("id"))
    order = np.argsort(ids)
    x = vtk_to_numpy(o.GetPoints().GetData())[order]
    return x, vtk_to_numpy(pd.GetArray("kind"))[order], vtk_to_numpy(pd.GetArray("stress"))[order]


def profile(run, step, halfwidth):
    x0, kind, _ = read(os.path.join(run, "particles_000000.vtu"))
    _, _, s = read(os.path.join(run, f"particles_{step:06d}.vtu"))
    cx = 0.5 * (x0[:, 0].min() + x0[:, 0].max())
    cz = 0.5 * (x0[:, 2].min() + x0[:, 2].max())
    axis = (np.abs(x0[:, 0] - cx) < halfwidth) & (np.abs(x0[:, 2] - cz) < halfwidth)
    layer = np.rint(x0[:, 1] / DL).astype(int)
    top = layer.max()
    rows = []
    for L in range(top, layer.min() - 1, -1):
        m = axis & (layer == L)
        if m.any():
            rows.append(((top - L) * DL, float(s[m, 1].mean()), bool((kind[m] == 1).all())))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--step", type=int, required=True, help="step of the VTU files")
    ap.add_argument("--halfwidth", type=float, default=6.0, help="half width of the axis column (Å)")
    ap.add_argument("--out", default="axis_stress.png", help="PNG to write")
    ap.add_argument("runs", nargs="+", help="LABEL=RUN_DIR")
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    table = {}
    for spec in a.runs:
        label, _, run = spec.partition("=")
        if not run:
            sys.exit(f"'{spec}': expected LABEL=RUN_DIR")
        rows = profile(run, a.step, a.halfwidth)
        table[label] = {round(d, 3): v for d, v, _ in rows}
        d = [r[0] for r in rows]
        v = [r[1] for r in rows]
        line, = ax.plot(d, v, "-", label=label)
        sph = [r for r in rows if r[2]]
        ax.plot([r[0] for r in rows if not r[2]], [r[1] for r in rows if not r[2]], "o",
                color=line.get_color(), ms=3)
        if sph:
            ax.plot([r[0] for r in sph], [r[1] for r in sph], "o", mfc="none",
                    color=line.get_color(), ms=4)
            ax.axvline(sph[0][0] - 0.5 * DL, color=line.get_color(), ls=":", lw=0.8)
    ax.set_xlabel("initial depth below the surface (Å)")
    ax.set_ylabel("σ_yy on the axis (GPa, tension positive)")
    ax.set_title(f"σ_yy along the indentation axis, step {a.step} (open: SPH particles)")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    labels = list(table)
    depths = sorted({d for t in table.values() for d in t})
    print("depth [Å] " + " ".join(f"{lab:>16s}" for lab in labels))
    for d in depths:
        print(f"{d:9.2f} " + " ".join(f"{table[lab][d]:16.3f}" if d in table[lab] else " " * 16
                                       for lab in labels))
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
