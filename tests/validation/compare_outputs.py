#!/usr/bin/python3
"""Numeric difference between two mdsph output folders (history.csv and the VTU files).

    /usr/bin/python3 tests/validation/compare_outputs.py OLD_DIR NEW_DIR [TOL]

For each file present in both: history.csv, the largest difference of each column relative to
that column's largest magnitude; each VTU file, the largest difference of the point positions (Å)
and of each point array relative to its largest magnitude. Points are matched by the `id` array
when the files have one (a run that reorders particles still compares), else by position in the
file. A column or array whose values all stay within 1e-6 (in its unit) of zero is rounding
noise around an exact zero (a momentum, a shear stress zero by symmetry) and is not compared; so
is a history column within 1e-12 of the largest column of its unit (Ly beside Lz).
Prints the worst relative difference and the file and column it comes from, and exits 1
when it exceeds TOL (default 1e-9), or when the files have different shapes or columns.
"""
import csv
import os
import sys

import numpy as np


def read_history(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return header, np.array([[float(v) for v in r] for r in data], dtype=float)


def read_vtu(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    arrays = {"points": vtk_to_numpy(grid.GetPoints().GetData()).astype(float)}
    pd = grid.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        arrays[pd.GetArrayName(k)] = vtk_to_numpy(pd.GetArray(k)).astype(float)
    return arrays


FLOOR = 1e-6  # a column or array no larger than this (in its unit) is rounding noise: a zero


def rel(a, b, unit_scale=0.0):
    """Largest |a - b| relative to the larger magnitude of a and b; 0 for a noise column, one
    within FLOOR of zero or within 1e-12 of the largest column of the same unit (Ly beside Lz)."""
    if not a.size:
        return 0.0
    scale = max(float(np.max(np.abs(a))), float(np.max(np.abs(b))))
    if scale <= max(FLOOR, 1e-12 * unit_scale):
        return 0.0
    return float(np.max(np.abs(a - b)) / scale)


def unit_of(column):
    return column[column.index("[") :] if "[" in column else ""


def main():
    old, new = sys.argv[1], sys.argv[2]
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-9
    worst, where, problems = 0.0, "", []
    for name in sorted(set(os.listdir(old)) & set(os.listdir(new))):
        a_path, b_path = os.path.join(old, name), os.path.join(new, name)
        if name.endswith(".csv"):
            ha, a = read_history(a_path)
            hb, b = read_history(b_path)
            if ha != hb or a.shape != b.shape:
                problems.append(f"{name}: columns or rows differ")
                continue
            units = {}
            for c, col in enumerate(ha):
                m = float(np.max(np.abs(a[:, c]))) if a.size else 0.0
                units[unit_of(col)] = max(units.get(unit_of(col), 0.0), m)
            for c, col in enumerate(ha):
                d = rel(a[:, c], b[:, c], units[unit_of(col)])
                if d > worst:
                    worst, where = d, f"{name}:{col}"
        elif name.endswith(".vtu"):
            a, b = read_vtu(a_path), read_vtu(b_path)
            if set(a) != set(b) or a["points"].shape != b["points"].shape:
                problems.append(f"{name}: arrays or point counts differ")
                continue
            if "id" in a:
                oa, ob = np.argsort(a["id"], kind="stable"), np.argsort(b["id"], kind="stable")
                a = {k: v[oa] for k, v in a.items()}
                b = {k: v[ob] for k, v in b.items()}
            for k in a:
                d = rel(a[k], b[k])
                if d > worst:
                    worst, where = d, f"{name}:{k}"
            dx = float(np.max(np.abs(a["points"] - b["points"])))
            print(f"{name}: largest position difference {dx:.3e} Å")
    for p in problems:
        print("DIFFERENT:", p)
    print(f"largest relative difference {worst:.3e} ({where or 'none'})")
    sys.exit(1 if problems or worst > tol else 0)


if __name__ == "__main__":
    main()
