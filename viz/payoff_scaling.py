#!/usr/bin/python3
"""Cost against size: full MD and the adaptive hybrid (tests/validation/hybrid_payoff.sh SIZE=sweep).

usage: /usr/bin/python3 viz/payoff_scaling.py RUN_DIR [RUN_DIR ...] [--out payoff-scaling.md]
           [--plot payoff_scaling.png] [--command "..."] [--goal-ratio 0.1] [--goal-exponent 0.3]

Each RUN_DIR is named s<cells>_<case>_r<round> (case md or adaptive) and has its run log
RUN_DIR.log (and RUN_DIR.loadavg, /proc/loadavg before and after) beside it. Per size and case the
cost is the best round's loop time per step (ms; and ns per simulated ps = ms per step / dt, the
same at the scene's dt = 1 fs); the size is full MD's atom count (atom-equivalents, proportional
to the slab volume). Writes a markdown section (--out, standard output without it): per size the
particles of each model, ms per step, the ratio adaptive / full MD, the engine that costs the
hybrid most; the growth exponents p of cost ~ size^p fitted by least squares on log axes; and
whether the goals hold: ratio <= goal-ratio at the largest size, the hybrid's exponent <=
goal-exponent. --plot draws both costs against size on log axes with the fits.
"""
import argparse
import datetime
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_log(run):
    path = run + ".log"
    with open(path) as f:
        text = f.read()
    m = re.search(r": (\d+) particles, (\d+) steps of ([0-9.eE+-]+) ps, (\d+) threads", text)
    loop = re.search(r"^loop time ([0-9.]+) s, .*\(steps 1\.\.(\d+);", text, re.M)
    if not m or not loop:
        sys.exit(f"{path}: no particle count or loop time (did the run finish?)")
    engines = {}
    table = text.split("per-engine timing", 1)[1] if "per-engine timing" in text else ""
    for line in table.splitlines():
        e = re.match(r"^(\w+)\s+\d+\s+([0-9.]+)\s+[0-9.]+\s+[0-9.]+%", line)
        if e:
            engines[e.group(1)] = engines.get(e.group(1), 0.0) + float(e.group(2))
    load = ""
    if os.path.exists(run + ".loadavg"):
        with open(run + ".loadavg") as f:
            load = " / ".join(l.split()[0] for l in f.read().splitlines() if l.strip())
    steps = int(loop.group(2))
    return {"particles": int(m.group(1)), "dt": float(m.group(3)), "threads": int(m.group(4)),
            "seconds": float(loop.group(1)), "steps": steps,
            "ms_per_step": 1e3 * float(loop.group(1)) / steps, "engines": engines, "load": load,
            "atoms": atoms_of(text)}


def atoms_of(text):
    m = re.search(r"MD region: .*: (\d+) atoms", text)
    return int(m.group(1)) if m else None


def fit(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    n = len(xs)
    mx, my = sum(lx) / n, sum(ly) / n
    sxx = sum((a - mx) ** 2 for a in lx)
    p = sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx if sxx > 0 else float("nan")
    return p, math.exp(my - p * mx)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out")
    ap.add_argument("--plot")
    ap.add_argument("--command", default="")
    ap.add_argument("--goal-ratio", type=float, default=0.1)
    ap.add_argument("--goal-exponent", type=float, default=0.3)
    a = ap.parse_args()
    best = {}  # (cells, case) -> run record with the smallest ms per step
    for run in a.runs:
        name = os.path.basename(run.rstrip("/"))
        m = re.match(r"s(\d+)_(md|adaptive)_r(\d+)$", name)
        if not m:
            sys.exit(f"{run}: the folder name must be s<cells>_<md|adaptive>_r<round>")
        r = read_log(run)
        r["rounds"] = [r["ms_per_step"]]
        key = (int(m.group(1)), m.group(2))
        if key in best:
            r["rounds"] = best[key]["rounds"] + r["rounds"]
            if best[key]["ms_per_step"] <= r["ms_per_step"]:
                best[key]["rounds"] = r["rounds"]
                continue
        best[key] = r
    sizes = sorted({c for c, _ in best})
    rows = []
    for c in sizes:
        if (c, "md") not in best or (c, "adaptive") not in best:
            sys.exit(f"size {c} x {c}: both md and adaptive runs are needed")
        md, ad = best[(c, "md")], best[(c, "adaptive")]
        top = max(ad["engines"].items(), key=lambda kv: kv[1]) if ad["engines"] else ("?", 0.0)
        rows.append((c, md, ad, ad["ms_per_step"] / md["ms_per_step"], top))
    n = [r[1]["particles"] for r in rows]
    p_md, k_md = fit(n, [r[1]["ms_per_step"] for r in rows]) if len(rows) > 1 else (float("nan"), 0)
    p_ad, k_ad = fit(n, [r[2]["ms_per_step"] for r in rows]) if len(rows) > 1 else (float("nan"), 0)
    out = []
    w = out.append
    w("## Cost against size: full MD and the adaptive hybrid\n")
    w(f"Made {datetime.date.today().isoformat()} by `{a.command}`; {rows[0][1]['threads']} thread(s) "
      "per run, each model timed over its first steps (before contact), the two alternating; "
      "the best round counts (all rounds in the last column). Sizes are full MD's atoms "
      "(atom-equivalents).\n")
    w("| cells | atom-equivalents | full MD ms/step | adaptive particles (atoms) | adaptive ms/step "
      "| adaptive / full MD | hybrid's largest engine | rounds md; adaptive (ms/step) | load before / after |")
    w("|---|---|---|---|---|---|---|---|---|")
    for c, md, ad, ratio, top in rows:
        share = 100 * top[1] / ad["seconds"] if ad["seconds"] > 0 else 0
        atoms = f" ({ad['atoms']})" if ad["atoms"] else ""
        w(f"| {c} x {c} | {md['particles']} | {md['ms_per_step']:.2f} | {ad['particles']}{atoms} | "
          f"{ad['ms_per_step']:.2f} | {ratio:.3f} | {top[0]} {share:.0f} % | "
          f"{', '.join(f'{x:.2f}' for x in md['rounds'])}; {', '.join(f'{x:.2f}' for x in ad['rounds'])} | "
          f"{md['load']}; {ad['load']} |")
    w("")
    if len(rows) > 1:
        w(f"Growth exponents of cost ~ size^p (least squares on log axes): full MD p = {p_md:.2f}, "
          f"adaptive hybrid p = {p_ad:.2f}.\n")
        ok_r = rows[-1][3] <= a.goal_ratio
        ok_p = p_ad <= a.goal_exponent
        w(f"- At the largest size ({rows[-1][1]['particles']} atom-equivalents) the hybrid costs "
          f"{rows[-1][3]:.3f} of full MD per step: goal <= {a.goal_ratio} {'met' if ok_r else 'NOT met'}.")
        w(f"- The hybrid's cost grows as size^{p_ad:.2f}: goal <= size^{a.goal_exponent} "
          f"{'met' if ok_p else 'NOT met'}.\n")
    text = "\n".join(out) + "\n"
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    sys.stdout.write(text)
    if a.plot and len(rows) > 1:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        ax.loglog(n, [r[1]["ms_per_step"] for r in rows], "o", color="C0", label="full MD")
        ax.loglog(n, [r[2]["ms_per_step"] for r in rows], "s", color="C3", label="adaptive hybrid")
        xs = [min(n) * (max(n) / min(n)) ** (t / 50) for t in range(51)]
        ax.loglog(xs, [k_md * x ** p_md for x in xs], "--", color="C0", label=f"fit: size^{p_md:.2f}")
        ax.loglog(xs, [k_ad * x ** p_ad for x in xs], "--", color="C3", label=f"fit: size^{p_ad:.2f}")
        ax.set_xlabel("size (full MD atoms)")
        ax.set_ylabel("cost (ms per step)")
        ax.set_title("Nanoindentation: cost against size")
        ax.legend(fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)


if __name__ == "__main__":
    main()
