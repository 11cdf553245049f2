#!/usr/bin/python3
"""The accuracy-cost driver (issue 17): runs every study's tables with `mdsph batch`, measures
each run's error and cost, marks the Pareto front, draws one figure per study and writes the
report with the recommendations table at its top. The study interface: common.py's docstring.

usage: /usr/bin/python3 viz/accuracy_cost/run.py --mdsph build/mdsph --out OUT [--quick]
           [--only STUDY,...] [--threads N] --report REPORT.md --figures FIGDIR

Writes OUT/<study>/<series>/ (the batch folders: summary.csv, row_NNN/ with history.csv and
run.json), OUT/<study>/<series>.table, OUT/<study>/points.csv, FIGDIR/<study>.png and REPORT.md.
Exit status: 0 when every check passed, 1 when one failed (the report is written either way),
2 for bad arguments or a study module that does not load.
"""
from __future__ import annotations

import argparse
import csv
import datetime
import importlib.util
import math
import os
import platform
import re
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))

import common  # noqa: E402
from common import Point, fmt_num  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402


# ----------------------------------------------------------------------------------------------
# Discovery


def discover(only):
    studies = []
    for path in sorted(HERE.glob("study_*.py")):
        spec = importlib.util.spec_from_file_location(path.stem, path)
        mod = importlib.util.module_from_spec(spec)
        try:
            spec.loader.exec_module(mod)
        except Exception as e:  # a broken study is reported, not skipped silently
            raise SystemExit(f"accuracy_cost: {path.name} does not load: {e}")
        st = getattr(mod, "STUDY", None)
        if not isinstance(st, common.Study):
            raise SystemExit(f"accuracy_cost: {path.name} defines no STUDY = Study(...)")
        if path.stem != "study_" + st.name:
            raise SystemExit(f"accuracy_cost: {path.name} names its study {st.name!r}")
        studies.append(st)
    if only:
        names = {s.name for s in studies}
        missing = [n for n in only if n not in names]
        if missing:
            raise SystemExit(f"accuracy_cost: no study {', '.join(missing)} "
                             f"(there are: {', '.join(sorted(names))})")
        studies = [s for s in studies if s.name in only]
    return studies


# ----------------------------------------------------------------------------------------------
# Running one study


def default_label(table_params: dict) -> str:
    return ", ".join(f"{k}={common.fmt_value(v)}" for k, v in table_params.items())


def run_study(st, args, log):
    """Run the study's tables; return (points, failures: list of str, batches)."""
    out = Path(args.out) / st.name
    out.mkdir(parents=True, exist_ok=True)
    threads = args.threads or st.threads
    points, failures, batches = [], [], []
    for series, fixed, names, rows in st.tables(args.quick):
        table = out / f"{series}.table"
        common.write_table(table, names, rows, f"{st.name} / {series}: written by run.py")
        bdir = out / series
        scene = str(ROOT / st.scene)
        log(f"  {st.name}/{series}: {len(rows)} runs ...")
        res = common.run_batch(args.mdsph, scene, table, bdir, fixed, threads,
                               out / f"{series}.batch.log")
        batches.append((series, res))
        log(f"  {st.name}/{series}: batch exit {res.status} in {res.seconds:.1f} s, "
            f"load {res.load_before[0]:.2f} -> {res.load_after[0]:.2f}")
        if st.baseline:  # the companion runs (the same rows with the baseline's sets)
            clash = sorted(set(st.baseline) & set(names))
            if clash:
                raise SystemExit(f"accuracy_cost: {st.name}: baseline sets {clash} are table "
                                 "columns of series " + series)
            bname = f"{series}-baseline"
            bres = common.run_batch(args.mdsph, scene, table, out / bname,
                                    dict(fixed, **st.baseline), threads,
                                    out / f"{bname}.batch.log")
            batches.append((bname, bres))
            log(f"  {st.name}/{bname}: batch exit {bres.status} in {bres.seconds:.1f} s")
        by_row = {int(r["row"]): r for r in res.summary}
        for k, values in enumerate(rows, start=1):
            tparams = dict(zip(names, values))
            params = dict(fixed)
            params.update(tparams)
            srow = by_row.get(k)
            label = (st.label or default_label)(params if st.label else tparams)
            if srow is None or srow.get("result") != "ok":
                why = srow.get("message", "") if srow else "no summary line"
                failures.append(f"{series} {label}: {srow.get('result') if srow else 'missing'}"
                                f" ({why})")
                continue
            rdir = bdir / srow["folder"]
            try:
                err = float(st.error(rdir, params))
                ext = st.extras(rdir, params) if st.extras else {}
                cost = st.cost(rdir)
                cmd = common.reproducing_command(rdir)
            except Exception as e:
                failures.append(f"{series} {label}: error/cost not computed ({e})")
                continue
            if not math.isfinite(err):
                failures.append(f"{series} {label}: error is {err}")
            points.append(Point(study=st.name, series=series, params=params,
                                table_params=tparams, label=label, row_dir=rdir, error=err,
                                extras=ext, cost=cost, threads=int(cost.get("threads", threads)),
                                load1_before=res.load_before[0], load1_after=res.load_after[0],
                                command=cmd))
    common.pareto(points, st.cost_key)
    return points, failures, batches


def write_points_csv(st, points, path):
    extra_names = sorted({k for p in points for k in p.extras})
    cols = ["study", "series", "setting", "error", "error_unit", "wall_s", "particle_steps",
            "ns_per_particle_step", "threads", "load1_before", "load1_after", "command",
            "cost_key", "cost", "on_front"] + extra_names
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for p in points:
            w.writerow([p.study, p.series, p.label, repr(p.error), st.error_unit,
                        f"{p.wall_s:.4f}", p.particle_steps, f"{p.ns_per_particle_step:.2f}",
                        p.threads, p.load1_before, p.load1_after, p.command, st.cost_key,
                        repr(p.x(st.cost_key)), "yes" if p.on_front else "no"]
                       + [repr(p.extras.get(k, float("nan"))) for k in extra_names])


# ----------------------------------------------------------------------------------------------
# Figures


def spans_decade(vals):
    vals = [v for v in vals if v > 0 and math.isfinite(v)]
    return len(vals) > 1 and max(vals) / min(vals) >= 10.0


def draw(st, points, path, default_pt, rec_pt):
    fig, ax = plt.subplots(figsize=(7.5, 5.2), dpi=120)
    markers = "os^Dv<>pPX*h"
    series = []
    for p in points:
        if p.series not in series:
            series.append(p.series)
    good = [p for p in points if math.isfinite(p.error)]
    xs = [p.x(st.cost_key) for p in good]
    ys = [p.error for p in good]
    if spans_decade(xs) and min(xs) > 0:
        ax.set_xscale("log")
    if spans_decade(ys) and min(ys) > 0:
        ax.set_yscale("log")
    for k, s in enumerate(series):
        sp = [p for p in good if p.series == s]
        ax.scatter([p.x(st.cost_key) for p in sp], [p.error for p in sp],
                   marker=markers[k % len(markers)], s=42, zorder=3, label=s)
        for p in sp:  # even series: label below right of the point, odd: above left
            right = k % 2 == 0
            ax.annotate(p.label, (p.x(st.cost_key), p.error), textcoords="offset points",
                        xytext=(7, -11) if right else (-7, 5), ha="left" if right else "right",
                        fontsize=7.5)
    front = sorted([p for p in good if p.on_front], key=lambda p: p.x(st.cost_key))
    if front:
        ax.plot([p.x(st.cost_key) for p in front], [p.error for p in front], "-", color="0.3",
                lw=1.2, zorder=2, label="Pareto front")
    if math.isfinite(st.tolerance) and st.tolerance > 0:
        ax.axhline(st.tolerance, ls="--", color="tab:red", lw=1,
                   label=f"tolerance {fmt_num(st.tolerance)} {st.error_unit}")
    if default_pt is not None:
        ax.scatter([default_pt.x(st.cost_key)], [default_pt.error], s=190, facecolors="none",
                   edgecolors="tab:green", linewidths=1.6, zorder=4, label="shipped default")
    if rec_pt is not None:
        ax.scatter([rec_pt.x(st.cost_key)], [rec_pt.error], s=300, marker="s",
                   facecolors="none", edgecolors="tab:red", linewidths=1.2, zorder=4,
                   label="recommended")
    for axis, vals in ((ax.xaxis, xs), (ax.yaxis, ys)):
        # A log axis spanning less than two decades gets labels at 1, 2 and 5 of each decade.
        if axis.get_scale() == "log" and max(vals) / min(vals) < 100:
            axis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
            axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
            axis.set_minor_formatter(ticker.NullFormatter())
    ax.set_xlabel(st.cost_label)
    ax.set_ylabel(f"{st.error_name} [{st.error_unit}]")
    ax.set_title(st.title, fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


# ----------------------------------------------------------------------------------------------
# Report


def find_default(st, points):
    if not st.default:
        return None
    hits = [p for p in points if common.matches(p.params, st.default)]
    return hits[0] if hits else None


def scene_defaults(mdsph, scene, names):
    """The values the scene itself gives the parameters `names` when nothing is --set: parsed
    from `mdsph plan SCENE` ("  name = value unit   [source]   ..."), typed like the table
    values (bool, int, float, str). None for a name plan does not list."""
    plan = subprocess.run([mdsph, "plan", scene], capture_output=True, text=True)
    found = {}
    for line in plan.stdout.splitlines():
        m = re.match(r"^  (\w+) = (.*?)   \[", line)
        if not m or m.group(1) not in names:
            continue
        text = m.group(2).strip()
        if text.startswith('"'):
            found[m.group(1)] = text.strip('"')
        elif text in ("true", "false"):
            found[m.group(1)] = text == "true"
        else:
            num = text.split()[0]
            try:
                found[m.group(1)] = int(num)
            except ValueError:
                try:
                    found[m.group(1)] = float(num)
                except ValueError:
                    found[m.group(1)] = num
    return {n: found.get(n) for n in names}


def default_status(st, points, dpt, rec):
    """(text for the recommendations table, on_front or None, note or "")."""
    setting = ", ".join(f"{k}={common.fmt_value(v)}" for k, v in st.default.items())
    note = st.default_note or ""
    if not st.default:
        return "no shipped default for this knob" + (" (note below)" if note else ""), None, note
    if dpt is None:
        return f"{setting}: not among the points", None, note
    cost = f"{fmt_num(dpt.error)} {st.error_unit} at {fmt_num(dpt.x(st.cost_key))} {st.cost_unit}"
    if dpt.on_front:
        txt = f"{setting} ({cost}): on the front"
        if rec is not None and dpt is not rec:
            txt += ", not the cheapest within the tolerance" + (
                " (note below)" if note else " (the study gives no note)")
        else:
            note = ""
    else:
        txt = f"{setting} ({cost}): **off the front**" + (
            " (note below)" if note else
            ": NO EXPLANATION GIVEN (the study module must give default_note)")
    return txt, dpt.on_front, note


def generic_summary(st, points, dpt, rec):
    good = [p for p in points if math.isfinite(p.error)]
    if not good:
        return "No point was measured."
    front = [p for p in good if p.on_front]
    lo = min(good, key=lambda p: p.error)
    hi = max(good, key=lambda p: p.error)
    cheap = min(good, key=lambda p: p.x(st.cost_key))
    dear = max(good, key=lambda p: p.x(st.cost_key))
    s = (f"{len(front)} of {len(good)} points are on the Pareto front. The error runs from "
         f"{fmt_num(lo.error)} {st.error_unit} ({lo.series}, {lo.label}) to {fmt_num(hi.error)} "
         f"({hi.series}, {hi.label}); the cost from {fmt_num(cheap.x(st.cost_key))} "
         f"({cheap.series}, {cheap.label}) to {fmt_num(dear.x(st.cost_key))} "
         f"({dear.series}, {dear.label}) {st.cost_unit}. ")
    if st.recommend_series is not None:
        s += (f"The recommendation is taken from the series {', '.join(st.recommend_series)} "
              f"only: {st.recommend_note} ")
    cheapest = common.recommendation(points, st.tolerance, st.cost_key, st.recommend_series)
    if cheapest is not None:
        s += (f"The cheapest setting within the tolerance {fmt_num(st.tolerance)} "
              f"{st.error_unit} is {cheapest.series}, {cheapest.label} "
              f"({fmt_num(cheapest.error)} at {fmt_num(cheapest.x(st.cost_key))} "
              f"{st.cost_unit}). ")
        if rec is not None and rec is not cheapest:
            s += (f"The shipped default ({rec.series}, {rec.label}: {fmt_num(rec.error)} at "
                  f"{fmt_num(rec.x(st.cost_key))} {st.cost_unit}) meets the tolerance too and "
                  f"costs within {100 * common.COST_NOISE:.0f} % of it, the timing noise of "
                  "one run: it is the recommendation. ")
    else:
        s += f"No point meets the tolerance {fmt_num(st.tolerance)} {st.error_unit}. "
    # Front points that beat a more accurate point only by a cost difference within the noise.
    narrow = []
    for p in front:
        for q in good:
            if q is not p and q.error < p.error and \
                    q.x(st.cost_key) <= (1.0 + common.COST_NOISE) * p.x(st.cost_key):
                narrow.append(f"{p.series}, {p.label} (cheaper than {q.series}, {q.label} by "
                              f"{100 * (1 - p.x(st.cost_key) / q.x(st.cost_key)):.0f} %)")
                break
    if narrow:
        s += ("On the front only by a cost difference under 20 %, within the timing noise of "
              "this machine: " + "; ".join(narrow) + ". ")
    return s


def md_escape(s: str) -> str:
    return s.replace("|", "\\|")


def study_section(st, points, failures, checks, batches, figrel, dpt, rec, quick):
    L = []
    L.append(f"## {st.title}")
    L.append("")
    L.append(f"Study `{st.name}` (`viz/accuracy_cost/study_{st.name}.py`), scene `{st.scene}`. "
             f"Error: {st.error_name} [{st.error_unit}]. Reference: {st.reference}")
    L.append("")
    L.append(f"Cost axis: {st.cost_label}. Tolerance for the recommendation: "
             f"{fmt_num(st.tolerance)} {st.error_unit}."
             + (f" {st.tolerance_note}" if st.tolerance_note else ""))
    L.append("")
    L.append(f"![{st.name}]({figrel})")
    L.append("")
    extra_names = sorted({k for p in points for k in p.extras})
    head = ["series", "setting", f"error [{st.error_unit}]"]
    head += [f"{k} [{st.extra_units.get(k, '')}]" for k in extra_names]
    head += [st.cost_label, "wall [s]", "ns/particle-step", "threads", "load1 before→after",
             "front"]
    L.append("| " + " | ".join(head) + " |")
    L.append("|" + "---|" * len(head))
    for p in points:
        mark = "**yes**" if p.on_front else "no"
        if p is dpt:
            mark += " (default)"
        if p is rec:
            mark += " (recommended)"
        row = [p.series, md_escape(p.label), fmt_num(p.error)]
        row += [fmt_num(p.extras.get(k)) for k in extra_names]
        row += [fmt_num(p.x(st.cost_key)), f"{p.wall_s:.2f}", f"{p.ns_per_particle_step:.0f}",
                str(p.threads), f"{p.load1_before:.2f}→{p.load1_after:.2f}", mark]
        L.append("| " + " | ".join(row) + " |")
    L.append("")
    if failures:
        L.append("Runs that produced no point:")
        L.append("")
        for f in failures:
            L.append(f"- {md_escape(f)}")
        L.append("")
    L.append("Checks:")
    L.append("")
    for desc, ok in checks:
        L.append(f"- {'PASS' if ok else '**FAIL**'}: {desc}")
    L.append("")
    L.append("What this shows (generated from the numbers above): "
             + generic_summary(st, points, dpt, rec).strip()
             + (" " + st.describe(points, st).strip() if st.describe else ""))
    L.append("")
    L.append("Reproducing each point (OUT_DIR: any new folder; the batch that ran them: "
             + "; ".join(f"`{s}`: {r.seconds:.1f} s" for s, r in batches) + "):")
    L.append("")
    L.append("```sh")
    for p in points:
        L.append(f"# {p.series}, {p.label}")
        L.append(p.command)
    L.append("```")
    L.append("")
    return L


def machine_header(args, mdsph_version, load_start, load_end, t_total, studies):
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    nproc = os.cpu_count()
    threads = args.threads or ", ".join(sorted({str(s.threads) for s in studies}))
    mode = "quick (`--quick`: small sizes, for CI)" if args.quick else "full"
    return [
        f"- Generated {now} by `tests/validation/accuracy_cost.sh{' --quick' if args.quick else ''}`"
        f" ({mode}); {t_total:.0f} s in all.",
        f"- Machine: {nproc} cores (`nproc`), CPU \"{cpu}\", {platform.system()} "
        f"{platform.release()}; load average (1/5/15 min) {load_start[0]:.2f}/{load_start[1]:.2f}/"
        f"{load_start[2]:.2f} at the start, {load_end[0]:.2f}/{load_end[1]:.2f}/{load_end[2]:.2f} "
        f"at the end.",
        f"- `{mdsph_version}`; threads per run: {threads}; one run at a time (`mdsph batch --jobs 1`).",
        "- Timing: the machine is shared and its load varies; each point ran once, with the "
        "same thread count, and the 1-minute load average before and after its batch is in each "
        "table. Wall times are run.json `wall_seconds` (setup and output included); "
        "differences under ~20 % between points are within the noise of such a machine.",
    ]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mdsph", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", default="")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--report", required=True)
    ap.add_argument("--figures", required=True)
    args = ap.parse_args(argv)
    if not os.access(args.mdsph, os.X_OK):
        print(f"accuracy_cost: {args.mdsph} is not an executable", file=sys.stderr)
        return 2
    args.mdsph = str(Path(args.mdsph).resolve())
    only = [s for s in args.only.split(",") if s]
    studies = discover(only)
    if not studies:
        print("accuracy_cost: no study found", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    figdir = Path(args.figures)
    figdir.mkdir(parents=True, exist_ok=True)
    report = Path(args.report)
    report.parent.mkdir(parents=True, exist_ok=True)

    def log(msg):
        print(msg, flush=True)

    version = subprocess.run([args.mdsph, "--version"], capture_output=True, text=True)
    mdsph_version = (version.stdout or version.stderr).strip() or "mdsph (version unknown)"
    load_start = common.loadavg()
    t0 = time.monotonic()
    rec_lines, sections, all_ok, check_log, notes = [], [], True, [], []
    tally = {"studies": 0, "default_is_rec": 0, "explained": 0}
    for st in studies:
        ts = time.monotonic()
        log(f"accuracy_cost: study {st.name} ({st.title})")
        points, failures, batches = run_study(st, args, log)
        expected = sum(len(t[3]) for t in st.tables(args.quick))
        checks = [(f"every run produced a point ({len(points)} of {expected}"
                   + (f"; failed: {'; '.join(failures)}" if failures else "") + ")",
                   not failures and len(points) == expected)]
        try:
            checks += list(st.checks(points))
        except Exception as e:
            checks.append((f"the study's checks ran (they raised {type(e).__name__}: {e})",
                           False))
        dpt = find_default(st, points)
        rec = common.recommendation(points, st.tolerance, st.cost_key, st.recommend_series,
                                    prefer=dpt)
        if st.default:
            checks.append((f"the shipped default ({', '.join(f'{k}={common.fmt_value(v)}' for k, v in st.default.items())}) is among the points", dpt is not None))
            # The study's idea of the default is the scene's own (mdsph plan), so that a changed
            # scene default cannot leave the recommendations table comparing against a stale one.
            declared = scene_defaults(args.mdsph, st.scene, list(st.default))
            stale = [f"{k}: study {common.fmt_value(v)}, scene {declared[k]}"
                     for k, v in st.default.items()
                     if declared[k] is None or not common.same_value(declared[k], v)]
            checks.append((f"the study's default is the scene's own (mdsph plan {st.scene})"
                           + (f": differs: {'; '.join(stale)}" if stale else ""), not stale))
        dtxt, on_front, dnote = default_status(st, points, dpt, rec)
        if dnote:
            notes.append(f"- {st.title}: the default {dtxt.split(' (')[0]}: {dnote}")
        if dpt is not None and (not on_front or dpt is not rec):
            checks.append((("the default is off the front" if not on_front else
                             "the default is not the recommendation")
                           + " and the study explains why (default_note)", bool(st.default_note)))
        if st.assert_default and args.quick:
            checks.append(("the recommendation is the shipped default (assert_default)",
                           rec is not None and rec is dpt))
        figpath = figdir / f"{st.name}.png"
        draw(st, points, figpath, dpt, rec)
        write_points_csv(st, points, out / st.name / "points.csv")
        figrel = os.path.relpath(figpath, report.parent)
        sections += study_section(st, points, failures, checks, batches, figrel, dpt, rec,
                                  args.quick)
        ok = all(c for _, c in checks)
        all_ok &= ok
        for d, c in checks:
            check_log.append(f"{'PASS' if c else 'FAIL'} {st.name}: {d}")
        if rec is not None:
            rtxt = (f"{rec.series}, {md_escape(rec.label)} | {fmt_num(rec.error)} | "
                    f"{fmt_num(rec.x(st.cost_key))} {st.cost_unit}")
        else:
            rtxt = "no point meets it | — | —"
        rec_lines.append(f"| [{st.title}](#{anchor(st.title)}) | {st.error_name} ≤ "
                         f"{fmt_num(st.tolerance)} {st.error_unit} | {rtxt} | "
                         f"{md_escape(dtxt)} |")
        # The other end of the trade-off: the most accurate setting measured, and its price.
        pool = [p for p in points if st.recommend_series is None or p.series in st.recommend_series]
        best = min(pool, key=lambda p: (p.error, p.x(st.cost_key))) if pool else None
        if best is not None and best is not rec:
            rec_lines.append(f"| ″ | the smallest error measured | {best.series}, "
                             f"{md_escape(best.label)} | {fmt_num(best.error)} | "
                             f"{fmt_num(best.x(st.cost_key))} {st.cost_unit} | ″ |")
        tally["studies"] += 1
        tally["default_is_rec"] += int(dpt is not None and dpt is rec)
        tally["explained"] += int(dpt is not None and dpt is not rec and bool(st.default_note))
        log(f"accuracy_cost: study {st.name}: {len(points)} points, "
            f"{'all checks pass' if ok else 'A CHECK FAILED'} ({time.monotonic() - ts:.0f} s)")
    t_total = time.monotonic() - t0
    load_end = common.loadavg()

    L = ["# What accuracy costs in time", ""]
    L.append("Generated by `tests/validation/accuracy_cost.sh` (driver `viz/accuracy_cost/run.py`,"
             " one module `viz/accuracy_cost/study_*.py` per study); do not edit by hand: rerun "
             "it. Every number below comes from runs made in the invocation that wrote this file.")
    L.append("")
    L += machine_header(args, mdsph_version, load_start, load_end, t_total, studies)
    L.append("")
    L.append("## Recommendations")
    L.append("")
    L.append("For each study: the cheapest setting on the Pareto front whose error meets the "
             "tolerance (where the shipped default meets it too at a cost within "
             f"{100 * common.COST_NOISE:.0f} % of that, the timing noise of one run on this "
             "machine, the default), the most accurate setting measured (″: the same study) where it is "
             "another, and the shipped scene default checked against the front. The default "
             "column is read from the scene itself (`mdsph plan`), so it cannot go stale.")
    L.append("")
    L.append(f"Shipped defaults: {tally['default_is_rec']} of {tally['studies']} are the "
             f"recommendation; {tally['explained']} differ from it and say why (the notes under "
             "the table); "
             f"{tally['studies'] - tally['default_is_rec'] - tally['explained']} differ without "
             "a note.")
    L.append("")
    L.append("| study | for this accuracy | use | error | at this cost | shipped default |")
    L.append("|---|---|---|---|---|---|")
    L += rec_lines
    L.append("")
    if notes:
        L.append("Why the defaults are what they are (each study's `default_note`):")
        L.append("")
        L += notes
        L.append("")
    L.append(f"Checks: {'all pass' if all_ok else '**some FAIL** (see the sections)'}.")
    L.append("")
    L.append("A point is on the Pareto front when no other point of its study has both a lower "
             "cost and a lower error. Each section lists the `mdsph run` command of every point.")
    L.append("")
    L += sections
    report.write_text("\n".join(L) + "\n")
    for line in check_log:
        log(line)
    log(f"accuracy_cost: report {report}, figures {figdir}, points {out}/*/points.csv; "
        f"{t_total:.0f} s; {'all checks pass' if all_ok else 'CHECKS FAILED'}")
    return 0 if all_ok else 1


def anchor(title: str) -> str:
    """GitHub's heading anchor."""
    s = "".join(c for c in title.lower() if c.isalnum() or c in " -_")
    return s.replace(" ", "-")


if __name__ == "__main__":
    sys.exit(main())
