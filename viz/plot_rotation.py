#!/usr/bin/python3
"""Rotating-cylinder runs (scenes/rotating_cylinder.lua, paper Figs. 1-2): angular-momentum drift,
equivalent stress against time, ring angular velocity and particle snapshots.

usage: /usr/bin/python3 viz/plot_rotation.py OUT_DIR FIG_DIR [--cases c1,c2,...]

OUT_DIR holds one folder per run (as written by tests/validation/rotating_cylinder.sh: free_*
and driven_* cases), each with history.csv and the particles_*.vtu series. Writes to FIG_DIR:
  rotation_lz_drift.png      |Lz(t) - Lz(0)| / |Lz(0)| of the free cylinders against revolutions
                             (log scale; exact zeros drawn at 1e-17);
  rotation_von_mises.png     mean and max von Mises stress (GPa) of the ring against revolutions
                             for the driven runs (Fig. 2 analogue);
  rotation_ring_omega.png    the ring's angular velocity L_ring / I_ring over the driver's omega
                             against revolutions (driven runs; 1 = the ring follows the core);
  rotation_snapshots.png     x-y positions coloured by von Mises at the start, half-way and the
                             end of each driven run, core particles grey (Fig. 1 analogue).
Prints a markdown table per run: max |dLz|/Lz, final ring angular velocity / omega, final mean
and max von Mises, whether the run reached its end. Headless (Agg); needs python3-vtk9.
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from vtk import vtkXMLUnstructuredGridReader  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def history(run):
    path = os.path.join(run, "history.csv")
    with open(path) as f:
        rows = list(csv.reader(f))
    cols = {}
    for k, name in enumerate(rows[0]):
        cols[re.sub(r"\[.*\]$", "", name)] = np.array([float(r[k]) for r in rows[1:]])
    return cols


def read_vtu(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    out = r.GetOutput()
    pd = out.GetPointData()
    data = {"x": vtk_to_numpy(out.GetPoints().GetData())}
    for name in ("velocity", "mass", "group", "von_mises"):
        data[name] = vtk_to_numpy(pd.GetArray(name))
    return data


def vtus(run):
    return sorted(glob.glob(os.path.join(run, "particles_*.vtu")))


def spin(d, mask):
    x, v, m = d["x"], d["velocity"], d["mass"]
    lz = np.sum(m[mask] * (x[mask, 0] * v[mask, 1] - x[mask, 1] * v[mask, 0]))
    inertia = np.sum(m[mask] * (x[mask, 0] ** 2 + x[mask, 1] ** 2))
    return lz / inertia


def core_mask(d, driven):
    # Groups are bits in creation order: the driven scene creates "core" first (bit 1).
    g = d["group"].astype(np.int64)
    return (g & 1) != 0 if driven else np.zeros(len(g), dtype=bool)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("out_dir")
    ap.add_argument("fig_dir")
    ap.add_argument("--cases", default="")
    a = ap.parse_args()
    runs = sorted(d for d in glob.glob(os.path.join(a.out_dir, "*")) if os.path.isdir(d))
    if a.cases:
        wanted = a.cases.split(",")
        runs = [r for r in runs if os.path.basename(r) in wanted]
    runs = [r for r in runs if os.path.exists(os.path.join(r, "history.csv"))]
    if not runs:
        sys.exit(f"plot_rotation: no runs with history.csv under {a.out_dir}")
    os.makedirs(a.fig_dir, exist_ok=True)

    table = []
    fig_lz, ax_lz = plt.subplots(figsize=(7, 4.5))
    fig_vm, ax_vm = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    fig_om, ax_om = plt.subplots(figsize=(7, 4.5))
    snaps = []
    for run in runs:
        name = os.path.basename(run)
        driven = name.startswith("driven")
        h = history(run)
        files = vtus(run)
        if not files:
            continue
        first = read_vtu(files[0])
        core = core_mask(first, driven)
        omega = spin(first, ~core) if not driven else spin(first, core)
        rev = h["time"] * omega / (2 * math.pi)
        drift = np.abs(h["Lz"] - h["Lz"][0]) / abs(h["Lz"][0])
        log = open(os.path.join(os.path.dirname(run), name + ".log")).read() if os.path.exists(
            os.path.join(os.path.dirname(run), name + ".log")) else ""
        finished = "numerical failure" not in log
        last = read_vtu(files[-1])
        ring_omega = spin(last, ~core_mask(last, driven)) / omega
        table.append((name, drift.max(), ring_omega, h["ring_vm"][-1], h["ring_vm_max"][-1],
                      rev[-1], finished))
        if not driven:
            ax_lz.semilogy(rev, np.maximum(drift, 1e-17), label=name)
        else:
            ax_vm[0].plot(rev, h["ring_vm"], label=name)
            ax_vm[1].plot(rev, h["ring_vm_max"], label=name)
            t_om, w_om = [], []
            for f in files:
                d = read_vtu(f)
                step = int(re.search(r"_(\d+)\.vtu$", f).group(1))
                t_om.append(step)
                w_om.append(spin(d, ~core_mask(d, True)) / omega)
            dt = h["time"][1] / h["step"][1] if len(h["step"]) > 1 and h["step"][1] > 0 else 0
            ax_om.plot(np.array(t_om) * dt * omega / (2 * math.pi), w_om, "o-", ms=3, label=name)
            snaps.append((name, [files[0], files[len(files) // 2], files[-1]], dt, omega))

    ax_lz.set_xlabel("revolutions")
    ax_lz.set_ylabel("|Lz(t) - Lz(0)| / |Lz(0)|")
    ax_lz.set_title("free spinning cylinder: angular momentum drift")
    ax_lz.legend(fontsize=8)
    fig_lz.tight_layout()
    fig_lz.savefig(os.path.join(a.fig_dir, "rotation_lz_drift.png"), dpi=120)
    ax_vm[0].set_ylabel("mean von Mises of the ring (GPa)")
    ax_vm[1].set_ylabel("max von Mises of the ring (GPa)")
    ax_vm[1].set_xlabel("revolutions of the driver")
    ax_vm[0].set_title("driven cylinder: equivalent stress (Fig. 2 analogue)")
    ax_vm[0].legend(fontsize=8)
    fig_vm.tight_layout()
    fig_vm.savefig(os.path.join(a.fig_dir, "rotation_von_mises.png"), dpi=120)
    ax_om.axhline(1.0, color="k", lw=0.5)
    ax_om.set_xlabel("revolutions of the driver")
    ax_om.set_ylabel("ring angular velocity / driver omega")
    ax_om.set_title("does the ring follow the driver?")
    ax_om.legend(fontsize=8)
    fig_om.tight_layout()
    fig_om.savefig(os.path.join(a.fig_dir, "rotation_ring_omega.png"), dpi=120)

    if snaps:
        fig, axes = plt.subplots(len(snaps), 3, figsize=(10, 3.3 * len(snaps)), squeeze=False)
        for row, (name, files, dt, omega) in enumerate(snaps):
            for col, f in enumerate(files):
                d = read_vtu(f)
                core = core_mask(d, True)
                ax = axes[row][col]
                ax.scatter(d["x"][core, 0], d["x"][core, 1], s=4, c="0.7")
                sc = ax.scatter(d["x"][~core, 0], d["x"][~core, 1], s=4, c=d["von_mises"][~core],
                                cmap="viridis", vmin=0, vmax=max(0.05, np.percentile(
                                    d["von_mises"][~core], 99)))
                step = int(re.search(r"_(\d+)\.vtu$", f).group(1))
                ax.set_title(f"{name}: {step * dt * omega / (2 * math.pi):.2f} rev", fontsize=8)
                ax.set_aspect("equal")
                ax.set_xticks([])
                ax.set_yticks([])
                fig.colorbar(sc, ax=ax, label="von Mises (GPa)", shrink=0.8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.fig_dir, "rotation_snapshots.png"), dpi=110)

    print("| run | max dLz/Lz | ring omega / driver omega (end) | mean vM (GPa, end) |"
          " max vM (GPa, end) | revolutions | completed |")
    print("|---|---|---|---|---|---|---|")
    for name, drift, w, vm, vmax, rev, done in table:
        print(f"| {name} | {drift:.2e} | {w:.4f} | {vm:.4f} | {vmax:.4f} | {rev:.2f} |"
              f" {'yes' if done else 'no (exit 3)'} |")


if __name__ == "__main__":
    main()
