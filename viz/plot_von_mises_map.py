#!/usr/bin/python3
"""Von Mises stress maps of the x-y mid-section of a nanoindentation run (the paper's Fig. 5).

usage: /usr/bin/python3 viz/plot_von_mises_map.py RUN_DIR OUT.png [--times 10 20 ...] [--slab 2.0]
           [--vmax GPa] [--z0 Å] [--cmap viridis] [--radius Å] [--no-indenter] [--no-wrap]

Reads RUN_DIR/particles.pvd (xml.etree) and, for each requested time in ps (default: up to 4
snapshots evenly spread over the series, always including the last), the nearest VTU file
(python3-vtk9). Keeps the particles of the slab |z - z0| < slab Å, where z0 is the middle of the
z range of the particles of the first file of the series (undeformed, so every panel shows the
same atomic planes; --z0 overrides it), and draws them in the x-y plane coloured by von_mises
(GPa): MD atoms (kind 0) as circles, SPH particles (kind 1) as squares, the MD/SPH interface as a
dashed line, one panel per time, one shared colour bar. The colour scale runs from 0 to --vmax,
by default the 99th percentile of von_mises over every plotted particle. When RUN_DIR/history.csv
has indenter_y[A] and indenter_depth[A], the indenter outline is drawn too (radius from the first
history row and the initial surface, centred on the middle of the periodic x cell; --radius
overrides, --no-indenter leaves it out). x and z are taken as periodic (as in
scenes/nanoindent.lua): when the first file has evenly spaced x (z) planes, every particle is
mapped into one period, so one that crossed the boundary is drawn beside its neighbours
(--no-wrap turns this off). Headless (Agg).
"""
import argparse
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

MAX_DEFAULT_PANELS = 4


def read_pvd(run):
    """[(time_ps, vtu_path)] in file order."""
    pvd = os.path.join(run, "particles.pvd")
    sets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    out = [(float(ds.get("timestep")), os.path.join(run, ds.get("file"))) for ds in sets]
    if not out:
        raise SystemExit(f"{pvd}: no data sets")
    return out


def von_mises_from_stress(arr):
    """Von Mises stress from a 6-component stress array, ordered by its component names."""
    names = [arr.GetComponentName(i) or "" for i in range(arr.GetNumberOfComponents())]
    s = vtk_to_numpy(arr).reshape(-1, 6)
    default = ["XX", "YY", "ZZ", "XY", "YZ", "XZ"]
    if all(n.upper() in default for n in names):
        col = {n.upper(): i for i, n in enumerate(names)}
    else:
        col = {n: i for i, n in enumerate(default)}
    c = {k: s[:, col[k]] for k in default}
    return np.sqrt(0.5 * ((c["XX"] - c["YY"]) ** 2 + (c["YY"] - c["ZZ"]) ** 2 + (c["ZZ"] - c["XX"]) ** 2)
                   + 3.0 * (c["XY"] ** 2 + c["YZ"] ** 2 + c["XZ"] ** 2))


def read_vtu(path):
    """(positions (N, 3) in Å, kind (N,), von_mises (N,) in GPa)."""
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetPoints() is None:
        raise SystemExit(f"{path}: no points (cannot read the file?)")
    pos = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    pd = grid.GetPointData()
    kind = pd.GetArray("kind")
    kind = vtk_to_numpy(kind).astype(int) if kind is not None else np.zeros(len(pos), int)
    vm = pd.GetArray("von_mises")
    if vm is not None:
        vm = vtk_to_numpy(vm).astype(float)
    elif pd.GetArray("stress") is not None and pd.GetArray("stress").GetNumberOfComponents() == 6:
        vm = von_mises_from_stress(pd.GetArray("stress"))
    else:
        raise SystemExit(f"{path}: neither a von_mises nor a 6-component stress array")
    return pos, kind, vm


def default_indices(n):
    """Up to MAX_DEFAULT_PANELS indices spread evenly over n files, ending at the last one."""
    if n <= MAX_DEFAULT_PANELS:
        return list(range(n))
    m = MAX_DEFAULT_PANELS
    return sorted({int(round(k * (n - 1) / m)) for k in range(1, m + 1)})


def lattice_period(coord):
    """(lowest plane, period, spacing) of a periodic lattice direction with evenly spaced planes
    (the period is the range plus one spacing), or None when they are not evenly spaced."""
    u = np.unique(np.round(coord, 3))
    if len(u) >= 3:
        gaps = np.diff(u)
        if gaps.max() < 1.02 * gaps.min():
            spacing = float(np.median(gaps))
            return float(u[0]), float(u[-1] - u[0]) + spacing, spacing
    return None


def wrap(coord, lattice):
    """Map a periodic coordinate into [lowest plane - spacing/2, that + period), so a particle
    that crossed the boundary by a rounding error is drawn next to its neighbours."""
    if lattice is None:
        return coord
    lo, period, spacing = lattice
    start = lo - 0.5 * spacing
    return start + np.mod(coord - start, period)


def column(rows, name):
    """Values of the history column whose name without the [unit] is `name` (None if absent)."""
    if not rows:
        return None
    for key in rows[0]:
        if key.split("[")[0] == name:
            return np.array([float(r[key]) for r in rows])
    return None


def indenter_track(run, surface0, radius):
    """(time, centre y, radius) from history.csv, or None."""
    path = os.path.join(run, "history.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    t, yc, depth = column(rows, "time"), column(rows, "indenter_y"), column(rows, "indenter_depth")
    if t is None or yc is None or depth is None:
        return None
    if radius is None:
        radius = yc[0] - surface0 + depth[0]  # depth = surface - (y_c - R)
    if not radius > 0:
        return None
    return t, yc, radius


def marker_area(ax, spacing):
    """Scatter marker area (pt²) that makes a marker about 0.9 lattice spacing wide."""
    ax.figure.canvas.draw()
    bbox = ax.get_window_extent()
    x0, x1 = ax.get_xlim()
    px_per_A = bbox.width / abs(x1 - x0)
    pt = 0.9 * spacing * px_per_A * 72.0 / ax.figure.dpi
    return max(pt, 0.5) ** 2


def typical_spacing(xy):
    """Median nearest-neighbour distance of (a sample of) the projected points."""
    if len(xy) < 2:
        return 2.0
    rng = np.random.default_rng(0)
    sample = xy if len(xy) <= 400 else xy[rng.choice(len(xy), 400, replace=False)]
    nn = []
    for chunk in np.array_split(sample, max(1, len(sample) // 50)):  # bounded memory
        d = np.sqrt(((chunk[:, None, :] - xy[None, :, :]) ** 2).sum(-1))
        d[d < 1e-9] = np.inf
        nn.append(d.min(axis=1))
    nn = np.concatenate(nn)
    nn = nn[np.isfinite(nn)]
    return float(np.median(nn)) if len(nn) else 2.0


def main():
    ap = argparse.ArgumentParser(description="von Mises maps of the x-y mid-section")
    ap.add_argument("run", help="run output folder (particles.pvd, history.csv)")
    ap.add_argument("png", help="output image")
    ap.add_argument("--times", type=float, nargs="+", help="times in ps (nearest file each)")
    ap.add_argument("--slab", type=float, default=2.0, help="half thickness of the section (Å)")
    ap.add_argument("--vmax", type=float, help="top of the colour scale (GPa; default: 99th percentile)")
    ap.add_argument("--z0", type=float, help="z of the section (Å; default: middle of the initial z range)")
    ap.add_argument("--cmap", default="viridis")
    ap.add_argument("--radius", type=float, help="indenter radius for the outline (Å)")
    ap.add_argument("--no-indenter", action="store_true", help="do not draw the indenter outline")
    ap.add_argument("--no-wrap", action="store_true", help="do not map x and z into one period")
    ap.add_argument("--label", help="what ran (e.g. the scheme), a third title line")
    a = ap.parse_args()

    series = read_pvd(a.run)
    times = np.array([t for t, _ in series])
    if a.times:
        picks = []
        for t in a.times:
            i = int(np.argmin(np.abs(times - t)))
            if i not in picks:
                picks.append(i)
    else:
        picks = default_indices(len(series))

    first_pos, _, _ = read_vtu(series[0][1])
    z0 = a.z0 if a.z0 is not None else 0.5 * (first_pos[:, 2].min() + first_pos[:, 2].max())
    x_lattice, z_lattice = lattice_period(first_pos[:, 0]), lattice_period(first_pos[:, 2])
    if a.no_wrap:
        x_lattice = z_lattice = None
    x_axis = (x_lattice[0] + 0.5 * x_lattice[1]) if x_lattice else 0.5 * (
        first_pos[:, 0].min() + first_pos[:, 0].max())
    surface0 = float(first_pos[:, 1].max())
    track = None if a.no_indenter else indenter_track(a.run, surface0, a.radius)

    panels = []
    for i in picks:
        t, path = series[i]
        pos, kind, vm = read_vtu(path)
        pos[:, 0] = wrap(pos[:, 0], x_lattice)
        pos[:, 2] = wrap(pos[:, 2], z_lattice)
        sel = np.abs(pos[:, 2] - z0) < a.slab
        if not sel.any():
            raise SystemExit(f"{path}: no particle with |z - {z0:.3f}| < {a.slab} Å")
        panels.append(dict(t=t, path=path, x=pos[sel, 0], y=pos[sel, 1], kind=kind[sel], vm=vm[sel]))
        print(f"t = {t:8.3f} ps  {os.path.basename(path)}: {sel.sum()} particles in the slab, "
              f"von Mises max {vm[sel].max():.3f} GPa (MD {vm[sel & (kind == 0)].max(initial=0):.3f}, "
              f"SPH {vm[sel & (kind == 1)].max(initial=0):.3f})")

    all_vm = np.concatenate([p["vm"] for p in panels])
    vmax = a.vmax if a.vmax is not None else float(np.percentile(all_vm, 99))
    if not vmax > 0:
        vmax = max(float(all_vm.max()), 1e-6)
    print(f"section z0 = {z0:.3f} Å, |z - z0| < {a.slab} Å; colour scale 0 .. {vmax:.3f} GPa"
          + ("" if a.vmax is not None else " (99th percentile)"))

    xs = np.concatenate([p["x"] for p in panels])
    ys = np.concatenate([p["y"] for p in panels])
    xlim = (xs.min() - 1.5, xs.max() + 1.5)
    ylim = (ys.min() - 1.5, ys.max() + (6.0 if track else 1.5))
    n = len(panels)
    ncols = min(n, 4)
    nrows = int(math.ceil(n / ncols))
    panel_w = 3.6
    panel_h = panel_w * (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])
    fig, axes = plt.subplots(nrows, ncols, figsize=(panel_w * ncols + 1.4, panel_h * nrows + 1.3),
                             squeeze=False, sharex=True, sharey=True)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax in axes.flat[:n]:
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal")
    fig.subplots_adjust(left=0.07, right=0.86, bottom=0.1, top=0.86, wspace=0.08, hspace=0.18)
    spacing = typical_spacing(np.column_stack([panels[0]["x"], panels[0]["y"]]))
    area = marker_area(axes.flat[0], spacing)

    norm = plt.Normalize(vmin=0.0, vmax=vmax)
    has_sph = any((p["kind"] == 1).any() for p in panels)
    for ax, p in zip(axes.flat, panels):
        for k, marker in [(1, "s"), (0, "o")]:
            m = p["kind"] == k
            if m.any():
                ax.scatter(p["x"][m], p["y"][m], c=p["vm"][m], s=area, marker=marker,
                           cmap=a.cmap, norm=norm, linewidths=0)
        md, sph = p["kind"] == 0, p["kind"] == 1
        if md.any() and sph.any():
            y_if = 0.5 * (p["y"][sph].max() + p["y"][md].min())
            ax.axhline(y_if, color="k", ls="--", lw=0.8)
        if track:
            tt, yc, radius = track
            centre = float(np.interp(p["t"], tt, yc))
            ang = np.linspace(0, 2 * np.pi, 361)
            ax.plot(x_axis + radius * np.cos(ang), centre + radius * np.sin(ang), color="0.35", lw=1.0)
        ax.set_title(f"t = {p['t']:g} ps", fontsize=10)
    for c in range(ncols):  # x label on the lowest panel of each column (the last row may be short)
        lowest = max(r for r in range(nrows) if r * ncols + c < n)
        ax = axes[lowest, c]
        ax.xaxis.set_tick_params(labelbottom=True)
        ax.set_xlabel("x (Å)")
    for ax in axes[:, 0]:
        ax.set_ylabel("y (Å)")

    cax = fig.add_axes([0.88, 0.1, 0.018, 0.76])
    cb = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=a.cmap), cax=cax,
                      extend="max" if all_vm.max() > vmax * (1 + 1e-6) else "neither")
    cb.set_label("von Mises stress (GPa)")
    what = "○ MD atoms, □ SPH particles, dashed line: MD/SPH interface" if has_sph else "○ MD atoms"
    if track:
        what += ", grey: indenter"
    title = f"von Mises stress, x–y section |z − {z0:.2f} Å| < {a.slab:g} Å\n{what}"
    if a.label:
        title += f"\n{a.label}"
    fig.suptitle(title, fontsize=10)
    handles = [Line2D([], [], marker="o", ls="", color="0.4", label="MD atom")]
    if has_sph:
        handles.append(Line2D([], [], marker="s", ls="", color="0.4", label="SPH particle"))
    fig.legend(handles=handles, loc="upper right", fontsize=8, frameon=False)
    fig.savefig(a.png, dpi=130)
    print("wrote", a.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
