#!/usr/bin/python3
"""Particle-scale (non-affine) displacements in a band of a run, over time: the check that the
SPH side of a nanoindentation stays a continuum.

usage: /usr/bin/python3 viz/nonaffine.py RUN_DIR [--y 9 20] [--every 1]

For every particle whose initial y lies in the band, the non-affine displacement is its
displacement since the first VTU minus the mean displacement of its initial neighbours within
3 Å (the 12 nearest in fcc Al); periodic in x and z (the period is inferred from the first file:
extent plus one lattice gap). For a smooth displacement field this is second order in the
spacing (full MD: ~1e-3 Å); a zero-energy mode of the discretisation shows up as a large value
whose y component alternates from one (010) layer to the next. Prints, per VTU file: time (ps),
rms and max of the non-affine displacement (Å), and the layer alternation: the mean over layers
of |mean y component of the layer| (Å), with the sign pattern of the lowest four layers.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def load(run, name):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(os.path.join(run, name))
    r.Update()
    g = r.GetOutput()
    ids = vtk_to_numpy(g.GetPointData().GetArray("id"))
    order = np.argsort(ids)
    return vtk_to_numpy(g.GetPoints().GetData())[order]


def period(values):
    u = np.unique(np.round(values, 6))
    gaps = np.diff(u)
    return u[-1] - u[0] + (gaps[gaps > 1e-3].min() if len(u) > 1 else 0.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="run folder with particles.pvd")
    ap.add_argument("--y", type=float, nargs=2, default=[9.0, 20.0], metavar=("Y0", "Y1"),
                    help="band of initial y (Å), default between the fixed layers and the interface")
    ap.add_argument("--every", type=int, default=1, help="use every N-th VTU file")
    a = ap.parse_args()
    pvd = os.path.join(a.run, "particles.pvd")
    if not os.path.exists(pvd):
        sys.exit(f"no {pvd}")
    files = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(pvd).getroot().iter("DataSet")]
    x0 = load(a.run, files[0][1])
    lx, lz = period(x0[:, 0]), period(x0[:, 2])
    band = np.where((x0[:, 1] > a.y[0]) & (x0[:, 1] < a.y[1]))[0]
    if len(band) == 0:
        sys.exit(f"no particles with {a.y[0]} < y < {a.y[1]} Å in the first file")

    def wrap(d):
        d[..., 0] -= lx * np.round(d[..., 0] / lx)
        d[..., 2] -= lz * np.round(d[..., 2] / lz)
        return d

    neighbours = []
    for i in band:
        r = np.linalg.norm(wrap(x0 - x0[i]), axis=1)
        neighbours.append(np.where((r > 0.1) & (r < 3.0))[0])
    ys = np.round(x0[band, 1], 3)
    layers = np.unique(ys)
    print(f"{a.run}: {len(band)} particles with {a.y[0]:g} < y0 < {a.y[1]:g} Å, {len(layers)} layers, "
          f"period {lx:.3f} x {lz:.3f} Å")
    print(f"{'t[ps]':>7} {'rms[A]':>8} {'max[A]':>8} {'layer alternation[A]':>21}  signs (lowest layers)")
    for t, name in files[:: max(a.every, 1)]:
        d = wrap(load(a.run, name) - x0)
        na = np.array([d[i] - d[n].mean(axis=0) for i, n in zip(band, neighbours)])
        norm = np.linalg.norm(na, axis=1)
        per_layer = np.array([na[ys == y, 1].mean() for y in layers])
        signs = "".join("+" if v > 0 else "-" for v in per_layer[:4])
        print(f"{t:7.2f} {np.sqrt((norm**2).mean()):8.4f} {norm.max():8.4f} "
              f"{np.abs(per_layer).mean():21.4f}  {signs}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
