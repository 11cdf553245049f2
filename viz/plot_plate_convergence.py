#!/usr/bin/python3
"""Plot the cantilever-plate period error against resolution (docs/results.md).

usage: /usr/bin/python3 viz/plot_plate_convergence.py OUT.png TABLE.csv [TABLE.csv ...]

Each TABLE.csv is what tests/validation/plate_convergence.sh writes (its first line, a comment,
names the formulation and is used as the legend label). Several tables of the same formulation
with one row each are fine: rows are merged by label and sorted by resolution. Headless (Agg).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        label = f.readline().lstrip("# ").split(";")[0].strip()
        if "total" not in label:  # the hourglass coefficient only applies to TLSPH
            label = label.split(", hourglass")[0]
        label = label.replace("formulation: ", "")
        for old, new in [("standard", "updated Lagrangian, standard"), ("corrected", "updated Lagrangian, corrected"), ("total", "total Lagrangian")]:
            label = label.replace(old, new, 1) if label.startswith(old) else label
        rows = list(csv.DictReader(f))
    return label, [(int(r["particles_across"]), float(r["error_pct"]), float(r["wall_s"])) for r in rows]


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, tables = argv[1], argv[2:]
    series = {}
    for t in tables:
        label, rows = read(t)
        series.setdefault(label, []).extend(rows)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for label, rows in sorted(series.items()):
        rows.sort()
        ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-", label=label)
    ax.axhspan(-3, 3, color="0.85", label="±3 % (target)")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("particles across the thickness t = 20 Å")
    ax.set_ylabel("period error vs Euler–Bernoulli (%)")
    ax.set_title("Cantilever plate L = 200 Å, t = 20 Å, plane strain, saitoh2010 elastic")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
