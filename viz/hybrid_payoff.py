#!/usr/bin/python3
"""Hybrid pay-off report: accuracy and cost of nanoindentation runs against a reference run.

usage: /usr/bin/python3 viz/hybrid_payoff.py RUN_DIR [RUN_DIR ...] [--labels L ...] [--reference md]
           [--out docs/hybrid-payoff.md] [--plot docs/figures/hybrid_payoff.png]
           [--dmin 0.5] [--dmax 3] [--drop 0.05] [--drop-dmin 0.5] [--depths 1 2 3]
           [--goal-case graded_mts] [--goal-cost 0.2] [--goal-dc 5] [--command "..."]

Each RUN_DIR is the output of `mdsph run scenes/nanoindent.lua` (history.csv); its run log (the
standard error) is RUN_DIR.log next to it, as tests/validation/hybrid_payoff.sh writes it (also
RUN_DIR.cmd, the mdsph command, and RUN_DIR.loadavg, /proc/loadavg before and after, both
optional). Labels default to the folder names; --reference names the label of the reference
(full MD). Per run:
  C           P = C d^1.5, least squares in C over dmin <= d <= dmax (d = indenter_depth [Å],
              P = indenter_force [eV/Å]; viz/indent_elastic_fit.py's fit), and dC = C / C_ref - 1;
  first drop  the first load drop: scanning the rows with d >= drop-dmin, the first row whose force
              is below (1 - drop) times the running maximum; reported are the force and depth of
              that maximum (the load at which the force starts to fall);
  CV stresses cv_md_* and cv_sph_* (GPa; sigma_yy and von Mises) interpolated at the --depths
              (first crossing) and at the first drop's row;
  cost        loop time (s), steps, ms per step, s per simulated ps and the particles, from the log,
              with the ratios to the reference (wall time, per step); the per-engine timing table.
Writes the markdown report section to --out (standard output without it) and the force-depth PNG
(fits dashed) to --plot, and prints whether the goal "goal-case wall time <= goal-cost x the
reference's with |dC| <= goal-dc %" is met and by how much it is missed. When the two runs
simulated different times (SIZE=scale times the md case over a few steps) the cost ratio is per
simulated ps, which is the per-step ratio at the same time step.
"""
import argparse
import csv
import datetime
import os
import re
import shlex
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from indent_elastic_fit import fit  # noqa: E402  (P = C d^1.5 least squares)

NN_PER_EV_A = 1.602176634  # 1 eV/Å in nN


def read_history(run):
    """{column name without its [unit]: [floats]} of RUN/history.csv."""
    path = os.path.join(run, "history.csv")
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"cannot read {path}: {e.strerror}")
    if not rows:
        sys.exit(f"{path}: no data rows")
    h = {k.split("[")[0]: [float(r[k]) for r in rows] for k in rows[0]}
    need = ["time", "indenter_depth", "indenter_force", "cv_md_yy", "cv_md_vm", "cv_sph_yy", "cv_sph_vm"]
    missing = [c for c in need if c not in h]
    if missing:
        sys.exit(f"{path}: missing column(s) {', '.join(missing)} (not a nanoindent.lua run?)")
    return h


def read_log(path):
    """Particles, threads, dt, steps, loop time and the per-engine rows of an mdsph run log."""
    info = {"particles": None, "threads": None, "dt": None, "steps": None, "loop": None, "engines": []}
    if not os.path.isfile(path):
        return info
    with open(path, errors="replace") as f:
        text = f.read()
    m = re.search(r"(\d+) particles, \d+ steps of ([0-9.eE+-]+) ps, (\d+) threads", text)
    if m:
        info.update(particles=int(m[1]), dt=float(m[2]), threads=int(m[3]))
    m = re.search(r"^loop time ([0-9.]+) s, .*\(steps (\d+)\.\.(\d+)", text, re.M)
    if m:
        info.update(loop=float(m[1]), steps=int(m[3]) - int(m[2]) + 1)
    table = text.split("per-engine timing", 1)[-1].split("loop time", 1)[0]
    for m in re.finditer(r"^(\w+)\s+(\d+)\s+([0-9.]+)\s+([0-9.]+)\s+([0-9.]+)%$", table, re.M):
        info["engines"].append((m[1], int(m[2]), float(m[3]), float(m[4]), float(m[5])))
    return info


def first_drop(d, p, rel, dmin):
    """(peak row, detecting row) of the first load drop, or None: the first row j with d >= dmin
    whose force is below (1 - rel) times the running maximum of the rows d >= dmin before it."""
    peak = None
    for j in range(len(p)):
        if d[j] < dmin:
            continue
        if peak is None or p[j] > p[peak]:
            peak = j
        elif p[j] < (1 - rel) * p[peak]:
            return peak, j
    return None


def at_depth(d, y, target):
    """y linearly interpolated where the depth first reaches target (None if it never does)."""
    for i in range(1, len(d)):
        if d[i - 1] < target <= d[i]:
            w = (target - d[i - 1]) / (d[i] - d[i - 1])
            return y[i - 1] + w * (y[i] - y[i - 1])
    return None


def fmt(x, spec=".2f"):
    """A table cell: x formatted, or a dash for a missing value."""
    return "—" if x is None else format(x, spec)


def analyse(run, label, a):
    """Everything the report needs from one run folder and its log."""
    h = read_history(run)
    d, p = h["indenter_depth"], h["indenter_force"]
    r = {"label": label, "run": run, "h": h, "log": read_log(os.path.normpath(run) + ".log")}
    n = sum(a.dmin <= x <= a.dmax for x in d)
    r["C"] = fit(d, p, a.dmin, a.dmax)[0] if n >= 3 else None  # fit() exits below 3 rows
    r["drop"] = first_drop(d, p, a.drop, a.drop_dmin)
    r["cv"] = {t: {k: at_depth(d, h[k], t) for k in ("cv_md_yy", "cv_sph_yy", "cv_md_vm", "cv_sph_vm")}
               for t in a.depths}
    log = r["log"]
    steps, dt, loop = log["steps"], log["dt"], log["loop"]
    r["ms_step"] = 1000 * loop / steps if loop is not None and steps else None
    r["sim_ps"] = steps * dt if steps and dt else h["time"][-1]
    r["s_ps"] = loop / r["sim_ps"] if loop is not None and r["sim_ps"] > 0 else None
    for ext in ("cmd", "loadavg"):  # optional side files of hybrid_payoff.sh
        path = os.path.normpath(run) + "." + ext
        r[ext] = []
        if os.path.isfile(path):
            with open(path) as f:
                r[ext] = [ln for ln in f.read().split("\n") if ln.strip()]
    return r


def ratio(x, y):
    """x / y, or None when either is missing (or y is 0)."""
    return x / y if x is not None and y else None


def goal(runs, a):
    """The goal verdict as one line of text."""
    g, ref = runs.get(a.goal_case), runs.get(a.reference)
    what = (f"goal: {a.goal_case} wall time <= {a.goal_cost:g} x {a.reference}'s with "
            f"|dC| <= {a.goal_dc:g} %")
    if g is None or ref is None:
        return f"{what}: not evaluated (no {a.goal_case if g is None else a.reference} run)"
    same_time = abs(g["sim_ps"] - ref["sim_ps"]) <= 1e-6 * ref["sim_ps"]
    cost = ratio(g["log"]["loop"], ref["log"]["loop"]) if same_time else ratio(g["s_ps"], ref["s_ps"])
    basis = "wall time" if same_time else "wall time per simulated ps"
    dc = 100 * (g["C"] / ref["C"] - 1) if g["C"] is not None and ref["C"] else None
    parts, met = [], True
    if cost is None:
        parts.append("cost not evaluated (no loop time in a log)")
        met = False
    else:
        ok = cost <= a.goal_cost
        met &= ok
        parts.append(f"{basis} ratio {cost:.3f} " + ("<=" if ok else ">") + f" {a.goal_cost:g}" +
                     ("" if ok else f" (missed by a factor {cost / a.goal_cost:.2f})"))
    if dc is None:
        parts.append(f"dC not evaluated (a run does not cover {a.dmin:g} <= d <= {a.dmax:g} Å)")
        met = False
    else:
        ok = abs(dc) <= a.goal_dc
        met &= ok
        parts.append(f"|dC| = {abs(dc):.2f} % " + ("<=" if ok else ">") + f" {a.goal_dc:g} %" +
                     ("" if ok else f" (missed by {abs(dc) - a.goal_dc:.2f} points)"))
    verdict = "MET" if met else ("NOT MET" if cost is not None and dc is not None else "NOT DECIDED")
    return f"{what}: {verdict}: " + "; ".join(parts)


def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            model = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), model)
    except OSError:
        pass
    with open("/proc/loadavg") as f:
        load = " ".join(f.read().split()[:3])
    return model, len(os.sched_getaffinity(0)), load


def report(rows, runs, a, verdict, plot_rel):
    ref = runs.get(a.reference)
    cref = ref["C"] if ref else None
    model, ncpu, load = machine()
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    threads = sorted({r["log"]["threads"] for r in rows if r["log"]["threads"]})
    L = ["## Hybrid pay-off: accuracy and cost against full MD", "",
         f"{now}; {model}, nproc {ncpu}; load average {load} (at report time; per run below); "
         f"threads: {', '.join(map(str, threads)) or '—'}.", ""]
    if a.command:
        L += [f"Regenerate: `{a.command}`", ""]
    L += [f"Report: `{shlex.join(['/usr/bin/python3'] + sys.argv)}`", "", f"**{verdict}**", "",
          f"C: P = C d^1.5 over {a.dmin:g} <= d <= {a.dmax:g} Å; dC = C / C_{a.reference} - 1. First "
          f"drop: the force maximum before the first row (d >= {a.drop_dmin:g} Å) that falls "
          f"{100 * a.drop:g} % below the running maximum; σ_yy and von Mises of the MD and SPH "
          f"control volumes (GPa, tension positive) at that row. Wall: loop time from the log.", "",
          "| case | C (eV/Å^2.5) | dC | first drop P (eV/Å) | (nN) | at d (Å) | σ_yy MD / SPH at drop "
          "| vM MD / SPH at drop | wall (s) | × ref wall | × ref per step |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        h, drop = r["h"], r["drop"]
        dc = 100 * (r["C"] / cref - 1) if r["C"] is not None and cref else None
        k = drop[0] if drop else None
        cv = (lambda c: h[c][k] if k is not None else None)
        L.append(f"| {r['label']} | {fmt(r['C'], '.3f')} | {fmt(dc, '+.2f')}{' %' if dc is not None else ''} "
                 f"| {fmt(h['indenter_force'][k] if drop else None, '.1f')} "
                 f"| {fmt(h['indenter_force'][k] * NN_PER_EV_A if drop else None, '.1f')} "
                 f"| {fmt(h['indenter_depth'][k] if drop else None)} "
                 f"| {fmt(cv('cv_md_yy'))} / {fmt(cv('cv_sph_yy'))} | {fmt(cv('cv_md_vm'))} / {fmt(cv('cv_sph_vm'))} "
                 f"| {fmt(r['log']['loop'], '.1f')} | {fmt(ratio(r['log']['loop'], ref and ref['log']['loop']), '.3f')} "
                 f"| {fmt(ratio(r['ms_step'], ref and ref['ms_step']), '.3f')} |")
    nodrop = [r["label"] for r in rows if not r["drop"]]
    if nodrop:
        L += ["", f"No load drop within the run: {', '.join(nodrop)} (run longer: DURATION)."]
    L += ["", "Runs:", "", "| case | particles | threads | steps | simulated ps | loop (s) | ms/step "
          "| s per ps | max depth (Å) | load avg before → after |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lg, la = r["log"], [x.split()[0] for x in r["loadavg"]]
        L.append(f"| {r['label']} | {fmt(lg['particles'], 'd')} | {fmt(lg['threads'], 'd')} | {fmt(lg['steps'], 'd')} "
                 f"| {r['sim_ps']:g} | {fmt(lg['loop'], '.1f')} | {fmt(r['ms_step'])} | {fmt(r['s_ps'])} "
                 f"| {max(r['h']['indenter_depth']):.2f} | {' → '.join(la) or '—'} |")
    L += ["", "Control-volume stresses (GPa) where the depth first reaches d (interpolated):", "",
          "| case | d (Å) | σ_yy MD | σ_yy SPH | vM MD | vM SPH |", "|---|---|---|---|---|---|"]
    for r in rows:
        for t, v in r["cv"].items():
            L.append(f"| {r['label']} | {t:g} | {fmt(v['cv_md_yy'])} | {fmt(v['cv_sph_yy'])} "
                     f"| {fmt(v['cv_md_vm'])} | {fmt(v['cv_sph_vm'])} |")
    # Per-engine cost side by side, in ms per step (engines listed twice, e.g. Probe, summed).
    names = []
    for r in rows:
        for e in r["log"]["engines"]:
            if e[0] not in names:
                names.append(e[0])
    L += ["", "Per-engine cost (ms per step; engines of the same name summed):", "",
          "| engine | " + " | ".join(r["label"] for r in rows) + " |", "|---|" + "---|" * len(rows)]
    for name in names:
        cells = []
        for r in rows:
            s = [e[2] for e in r["log"]["engines"] if e[0] == name]
            cells.append(fmt(1000 * sum(s) / r["log"]["steps"], ".3f") if s and r["log"]["steps"] else "—")
        L.append(f"| {name} | " + " | ".join(cells) + " |")
    L += ["", "<details><summary>per-engine timing tables of the run logs, and the mdsph commands</summary>", ""]
    for r in rows:
        L += [f"**{r['label']}**" + (f": `{r['cmd'][0].strip()}`" if r["cmd"] else ""), "",
              "| engine | calls | seconds | ms/call | share |", "|---|---|---|---|---|"]
        L += [f"| {n} | {c} | {s:.3f} | {m:.4f} | {sh:.1f} % |" for n, c, s, m, sh in r["log"]["engines"]]
        L.append("")
    L += ["</details>", ""]
    if plot_rel:
        L += [f"![force against depth, fits P = C d^1.5 dashed]({plot_rel})", ""]
    return "\n".join(L)


def plot(rows, a, png):
    fig, ax = plt.subplots(figsize=(6.8, 4.4))
    for n, r in enumerate(rows):
        d, p, col = r["h"]["indenter_depth"], r["h"]["indenter_force"], f"C{n}"
        keep = [i for i, x in enumerate(d) if x > -0.5]
        ax.plot([d[i] for i in keep], [p[i] for i in keep], color=col, lw=1.2, label=r["label"])
        if r["C"] is not None:
            top = min(max(d), 2 * a.dmax)
            xs = [top * i / 100 for i in range(101)]
            ax.plot(xs, [r["C"] * x**1.5 for x in xs], "--", color=col, lw=0.9,
                    label=f"{r['label']}: C = {r['C']:.2f} eV/Å^2.5")
        if r["drop"]:
            k = r["drop"][0]
            ax.plot(d[k], p[k], "v", color=col, ms=7)
    ax.axvspan(a.dmin, a.dmax, color="0.9", zorder=0, label="fit window")
    ax.set_xlabel("depth (Å)")
    ax.set_ylabel("indenter force (eV/Å)")
    sec = ax.secondary_yaxis("right", functions=(lambda f: f * NN_PER_EV_A, lambda x: x / NN_PER_EV_A))
    sec.set_ylabel("indenter force (nN)")
    ax.set_title("nanoindentation: force against depth (▼ first load drop)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)
    print("wrote", png)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="run folders (history.csv; the log is RUN_DIR.log)")
    ap.add_argument("--labels", nargs="+", help="one label per run (default: the folder names)")
    ap.add_argument("--reference", default="md", help="label of the reference run (full MD)")
    ap.add_argument("--out", help="markdown report (default: standard output)")
    ap.add_argument("--plot", help="force-depth PNG")
    ap.add_argument("--dmin", type=float, default=0.5, help="fit window start (Å)")
    ap.add_argument("--dmax", type=float, default=3.0, help="fit window end (Å)")
    ap.add_argument("--drop", type=float, default=0.05, help="relative force drop of the first load drop")
    ap.add_argument("--drop-dmin", type=float, default=0.5, help="depth from which drops are sought (Å)")
    ap.add_argument("--depths", type=float, nargs="+", default=[1.0, 2.0, 3.0], help="CV stress depths (Å)")
    ap.add_argument("--goal-case", default="graded_mts", help="the case the goal is about")
    ap.add_argument("--goal-cost", type=float, default=0.2, help="goal: largest cost ratio to the reference")
    ap.add_argument("--goal-dc", type=float, default=5.0, help="goal: largest |dC| (%%)")
    ap.add_argument("--command", help="the command that regenerates the runs and the report")
    a = ap.parse_args()
    if not 0 <= a.dmin < a.dmax:
        ap.error(f"need 0 <= --dmin < --dmax (Å), got {a.dmin}, {a.dmax}")
    if not 0 < a.drop < 1:
        ap.error(f"--drop is a fraction in (0, 1), got {a.drop}")
    labels = a.labels or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs) or len(set(labels)) != len(labels):
        ap.error("--labels: one distinct label per run")
    rows = [analyse(run, label, a) for run, label in zip(a.runs, labels)]
    runs = {r["label"]: r for r in rows}
    if a.reference not in runs:
        print(f"note: no reference run '{a.reference}': no dC and no cost ratios", file=sys.stderr)
    verdict = goal(runs, a)
    plot_rel = None
    if a.plot:
        plot(rows, a, a.plot)
        base = os.path.dirname(os.path.abspath(a.out)) if a.out else os.getcwd()
        plot_rel = os.path.relpath(os.path.abspath(a.plot), base)
    text = report(rows, runs, a, verdict, plot_rel)
    # Paths inside the repository are written relative to its root (the report lives in docs/).
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    text = text.replace(root + os.sep, "")
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
        print("wrote", a.out)
    else:
        print(text)
    print(verdict)
    return 0


if __name__ == "__main__":
    sys.exit(main())
