#!/usr/bin/python3
"""Where the atoms of a nanoindentation have slipped, file by file: the start and growth of the
plastic zone under the indenter (the first dislocations).

usage: /usr/bin/python3 viz/slip_zone.py RUN_DIR [--from STEP] [--to STEP] [--threshold 0.6]
           [--contact-time 4.0] [--speed 0.5]

For every MD atom of RUN_DIR/particles_NNNNNN.vtu (scenes/nanoindent.lua, VTKWriter; `id`,
`kind`), its displacement since particles_000000.vtu minus the mean displacement of its
neighbours within 3.2 Å at step 0 (the 12 nearest in fcc Al; periodic in x and z, the period
inferred from the first file: extent plus half a lattice constant) is its non-affine
displacement: near zero for an elastic field (second order in the spacing), about a Burgers
vector's part (b/√3 = 1.66 Å for a Shockley partial) where a lattice plane has slipped past its
neighbours. Prints per file: the step, the depth d = speed (t − contact_time) (Å; the demo
preset's 2 Å gap at 0.5 Å/ps: 4 ps), the count of atoms above the threshold (Å), their depth
below the surface (min, median, 90th percentile, max; Å) and their distance from the indentation
axis (median, max; Å). Needs python3-vtk9, numpy and scipy.
"""
import argparse
import glob
import os
import sys

import numpy as np
import vtk
from scipy.spatial import cKDTree
from vtk.util.numpy_support import vtk_to_numpy

A0 = 4.05996  # LJ aluminium lattice constant (Å)


def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    o = r.GetOutput()
    pd = o.GetPointData()
    for name in ("id", "kind"):
        if pd.GetArray(name) is None:
            sys.exit(f"{path}: no '{name}' array")
    x = vtk_to_numpy(o.GetPoints().GetData()).astype(float)
    ids = vtk_to_numpy(pd.GetArray("id"))
    kind = vtk_to_numpy(pd.GetArray("kind"))
    order = np.argsort(ids)
    return x[order], kind[order]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--from", dest="first", type=int, default=0, help="first step")
    ap.add_argument("--to", dest="last", type=int, default=10**12, help="last step")
    ap.add_argument("--threshold", type=float, default=0.6, help="non-affine displacement (Å)")
    ap.add_argument("--contact-time", type=float, default=4.0, help="ps (gap / speed)")
    ap.add_argument("--speed", type=float, default=0.5, help="indenter speed (Å/ps)")
    ap.add_argument("--dt", type=float, default=0.001, help="time step (ps)")
    a = ap.parse_args()
    files = sorted(glob.glob(os.path.join(a.run, "particles_[0-9]*.vtu")))
    if not files or not files[0].endswith("_000000.vtu"):
        sys.exit(f"{a.run}: no particles_000000.vtu (run with vtk_every > 0)")
    x0, kind0 = read(files[0])
    md = kind0 == 0
    if not md.any():
        sys.exit(f"{a.run}: no MD atoms")
    lx = x0[:, 0].max() - x0[:, 0].min() + A0 / 2
    lz = x0[:, 2].max() - x0[:, 2].min() + A0 / 2
    xa = x0[md]
    top = xa[:, 1].max()
    cx = 0.5 * (x0[:, 0].max() + x0[:, 0].min())
    cz = 0.5 * (x0[:, 2].max() + x0[:, 2].min())
    wrapped = xa.copy()
    wrapped[:, 0] %= lx
    wrapped[:, 2] %= lz
    wrapped[:, 1] -= wrapped[:, 1].min()
    tree = cKDTree(wrapped, boxsize=[lx, 2 * (wrapped[:, 1].max() + 10), lz])
    pairs = tree.query_pairs(3.2, output_type="ndarray")
    count = np.bincount(pairs.ravel(), minlength=len(xa)).astype(float)
    print(f"{os.path.basename(os.path.normpath(a.run))}: {len(xa)} atoms, threshold {a.threshold} Å")
    print("step  d[A]  slipped  depth_min/median/p90/max[A]  r_median/max[A]")
    for f in files[1:]:
        step = int(f[-10:-4])
        if step < a.first or step > a.last:
            continue
        x, _ = read(f)
        u = x[md] - xa
        u[:, 0] -= np.round(u[:, 0] / lx) * lx
        u[:, 2] -= np.round(u[:, 2] / lz) * lz
        mean = np.zeros_like(u)
        for c in range(3):
            s = np.bincount(pairs[:, 0], weights=u[pairs[:, 1], c], minlength=len(u))
            s += np.bincount(pairs[:, 1], weights=u[pairs[:, 0], c], minlength=len(u))
            mean[:, c] = s / np.maximum(count, 1)
        na = np.linalg.norm(u - mean, axis=1)
        sel = na > a.threshold
        d = a.speed * (step * a.dt - a.contact_time)
        if not sel.any():
            print(f"{step:6d} {d:5.2f} {0:8d}")
            continue
        depth = top - xa[sel, 1]
        r = np.hypot(xa[sel, 0] - cx, xa[sel, 2] - cz)
        print(f"{step:6d} {d:5.2f} {int(sel.sum()):8d}  {depth.min():5.1f} {np.median(depth):5.1f} "
              f"{np.percentile(depth, 90):5.1f} {depth.max():5.1f}   {np.median(r):5.1f} {r.max():5.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
