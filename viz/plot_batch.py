#!/usr/bin/python3
"""One history column against another for every finished row of an `mdsph batch` sweep.

usage: /usr/bin/python3 viz/plot_batch.py BATCH_DIR OUT.png [--x indenter_depth]
           [--y indenter_force] [--label radius] [--min-x X]

Reads BATCH_DIR/summary.csv (written by mdsph batch) for the rows whose result is ok, and each
row's BATCH_DIR/row_NNN/history.csv. Columns are found by their name without the [unit] (the
unit goes into the axis label). Each curve is labelled with the row's table values (or only the
columns named by --label, comma-separated). --min-x drops points with x below it (default: the
force-depth plot starts at depth -0.5 Å, before contact nothing happens). Prints one line per
row: its label, the number of points, the largest y and the x where it is reached. Headless (Agg).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def columns(path):
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise SystemExit(f"cannot read {path}: {e}")
    if not rows:
        raise SystemExit(f"{path}: no data rows")
    cols, units = {}, {}
    for key in rows[0]:
        name = key.split("[")[0].strip()
        cols[name] = [float(r[key]) for r in rows]
        units[name] = key[len(name):].strip("[]")
    return cols, units


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("batch_dir")
    ap.add_argument("out_png")
    ap.add_argument("--x", default="indenter_depth")
    ap.add_argument("--y", default="indenter_force")
    ap.add_argument("--label", default=None, help="table columns for the legend, comma-separated")
    ap.add_argument("--min-x", type=float, default=-0.5)
    a = ap.parse_args()

    summary = os.path.join(a.batch_dir, "summary.csv")
    try:
        with open(summary) as f:
            reader = csv.DictReader(f)
            rows = list(reader)
    except OSError as e:
        raise SystemExit(f"cannot read {summary}: {e}")
    # The table's own columns come before `result`; collected columns after it are not labels.
    fields = reader.fieldnames
    table_cols = fields[2:fields.index("result")]
    wanted = a.label.split(",") if a.label else table_cols
    for w in wanted:
        if w not in table_cols:
            raise SystemExit(f"--label {w}: not a table column of {summary} ({', '.join(table_cols)})")
    done = [r for r in rows if r["result"] == "ok"]
    if not done:
        raise SystemExit(f"{summary}: no row finished (result ok)")

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    unit_x = unit_y = ""
    for r in done:
        h, units = columns(os.path.join(a.batch_dir, r["folder"], "history.csv"))
        for c in (a.x, a.y):
            if c not in h:
                raise SystemExit(f"{r['folder']}/history.csv has no column {c} ({', '.join(h)})")
        pts = [(x, y) for x, y in zip(h[a.x], h[a.y]) if x >= a.min_x]
        if not pts:
            raise SystemExit(f"{r['folder']}: no point with {a.x} >= {a.min_x}")
        xs, ys = zip(*pts)
        label = ", ".join(f"{w} = {r[w]}" for w in wanted)
        ax.plot(xs, ys, label=label)
        k = max(range(len(ys)), key=lambda i: ys[i])
        print(f"{r['folder']} ({label}): {len(xs)} points; max {a.y} {ys[k]:.4g} at {a.x} {xs[k]:.4g}")
        unit_x, unit_y = units[a.x], units[a.y]
    ax.set_xlabel(f"{a.x} ({unit_x})" if unit_x else a.x)
    ax.set_ylabel(f"{a.y} ({unit_y})" if unit_y else a.y)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(os.path.basename(os.path.normpath(a.batch_dir)), fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out_png, dpi=120)
    print(f"wrote {a.out_png}")


if __name__ == "__main__":
    sys.exit(main())
