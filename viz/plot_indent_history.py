#!/usr/bin/python3
"""Control-volume stress and indenter force histories of a nanoindentation run (paper Fig. 6).

usage: /usr/bin/python3 viz/plot_indent_history.py RUN_DIR OUT_PREFIX
           [--compare OTHER_RUN_DIR] [--label A] [--other-label B]

Reads RUN_DIR/history.csv (columns time[ps], indenter_depth[A], indenter_force[eV/A],
cv_md_yy[GPa], cv_sph_yy[GPa]; a column is found by its name without the [unit]) and writes
  OUT_PREFIX_stress.png  sigma_yy of the MD control volume (just above the MD/SPH interface) and
                         of the SPH one (just below) against time, the indentation depth in a
                         second panel; compressive stress is negative;
  OUT_PREFIX_force.png   indenter force (eV/Å, and nN on the right axis; 1 eV/Å = 1.602 nN)
                         against depth, rows with depth > -0.5 Å only.
With --compare, OTHER_RUN_DIR's curves (e.g. the full-MD run, whose cv_sph columns hold the MD
atoms of the same region) are overlaid dashed in both plots. Prints a short summary per run:
max depth, max force, final cv_md_yy and cv_sph_yy. Headless (Agg).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NN_PER_EV_A = 1.602176634  # 1 eV/Å in nN
NEEDED = ["time", "indenter_depth", "indenter_force", "cv_md_yy", "cv_sph_yy"]


def load(run):
    """{column name without unit: [floats]} from RUN/history.csv."""
    path = os.path.join(run, "history.csv")
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise SystemExit(f"cannot read {path}: {e}")
    if not rows:
        raise SystemExit(f"{path}: no data rows")
    cols = {}
    for key in rows[0]:
        cols[key.split("[")[0].strip()] = [float(r[key]) for r in rows]
    missing = [c for c in NEEDED if c not in cols]
    if missing:
        raise SystemExit(f"{path}: missing column(s) {', '.join(missing)}")
    return cols


def summary(label, h):
    d, f = h["indenter_depth"], h["indenter_force"]
    k = max(range(len(f)), key=lambda i: f[i])
    print(f"{label}: {len(d)} rows to t = {h['time'][-1]:g} ps; max depth {max(d):.3f} Å; "
          f"max force {f[k]:.3f} eV/Å = {f[k] * NN_PER_EV_A:.3f} nN (at depth {d[k]:.3f} Å); "
          f"final cv_md_yy {h['cv_md_yy'][-1]:.3f} GPa, cv_sph_yy {h['cv_sph_yy'][-1]:.3f} GPa")


def contact_time(h):
    """First time at which the depth reaches 0 (None if it never does)."""
    for t, d in zip(h["time"], h["indenter_depth"]):
        if d >= -1e-6:
            return t
    return None


def plot_stress(runs, png):
    fig, (ax, axd) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.6),
                                  gridspec_kw=dict(height_ratios=[2.2, 1]))
    for n, (label, h, ls) in enumerate(runs):
        pre = f"{label}: " if len(runs) > 1 else ""
        ax.plot(h["time"], h["cv_md_yy"], ls, color="C0", label=pre + "MD control volume σ_yy")
        ax.plot(h["time"], h["cv_sph_yy"], ls, color="C3", label=pre + "SPH control volume σ_yy")
        axd.plot(h["time"], h["indenter_depth"], ls, color="k", label=label)
        tc = contact_time(h)
        if tc is not None and n == 0:
            for a in (ax, axd):
                a.axvline(tc, color="0.6", lw=0.8, ls=":")
            ax.annotate("depth 0", (tc, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(3, -12), textcoords="offset points", fontsize=8, color="0.4")
    ax.axhline(0, color="0.3", lw=0.6)
    ax.set_ylabel("σ_yy (GPa)   (compression < 0)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    axd.axhline(0, color="0.3", lw=0.6)
    axd.set_xlabel("time (ps)")
    axd.set_ylabel("depth (Å)")
    if len(runs) > 1:
        axd.legend(fontsize=8)
    axd.grid(alpha=0.3)
    title = "control volumes under the indenter: MD above, SPH below the interface"
    if len(runs) == 1:
        title += f"\n{runs[0][0]}"
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote", png)


def plot_force(runs, png):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for label, h, ls in runs:
        keep = [i for i, d in enumerate(h["indenter_depth"]) if d > -0.5]
        ax.plot([h["indenter_depth"][i] for i in keep], [h["indenter_force"][i] for i in keep], ls,
                label=label)
    ax.set_xlabel("depth (Å)")
    ax.set_ylabel("indenter force (eV/Å)")
    sec = ax.secondary_yaxis("right", functions=(lambda f: f * NN_PER_EV_A, lambda n: n / NN_PER_EV_A))
    sec.set_ylabel("indenter force (nN)")
    ax.axhline(0, color="0.3", lw=0.6)
    ax.axvline(0, color="0.3", lw=0.6)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote", png)


def main():
    ap = argparse.ArgumentParser(description="nanoindentation history plots")
    ap.add_argument("run", help="run output folder (history.csv)")
    ap.add_argument("prefix", help="output prefix: PREFIX_stress.png, PREFIX_force.png")
    ap.add_argument("--compare", metavar="OTHER_RUN_DIR", help="second run to overlay")
    ap.add_argument("--label", help="legend label of RUN_DIR (default: its folder name)")
    ap.add_argument("--other-label", help="legend label of OTHER_RUN_DIR (default: its folder name)")
    a = ap.parse_args()
    name = lambda d: os.path.basename(os.path.normpath(d)) or d  # noqa: E731
    runs = [(a.label or name(a.run), load(a.run), "-")]
    if a.compare:
        runs.append((a.other_label or name(a.compare), load(a.compare), "--"))
        if runs[1][0] == runs[0][0]:
            runs[1] = (runs[1][0] + " (compare)", runs[1][1], "--")
    for label, h, _ in runs:
        summary(label, h)
    plot_stress(runs, a.prefix + "_stress.png")
    plot_force(runs, a.prefix + "_force.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
