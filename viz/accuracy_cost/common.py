"""What accuracy costs in time: the shared pieces of the accuracy-cost studies (issue 17).

`tests/validation/accuracy_cost.sh [--quick]` runs `viz/accuracy_cost/run.py`, which finds every
module `viz/accuracy_cost/study_<name>.py`, runs its tables with `mdsph batch`, and writes the
report (docs/accuracy-cost.md, or OUT/accuracy-cost.md in quick mode) with one figure per study.

Writing a study
---------------
A study module defines one object `STUDY = Study(...)`. Its fields:

    name          str: short identifier, also the file stem: study_<name>.py, FIGDIR/<name>.png,
                  OUT/<name>/ (letters, digits, underscores).
    title         str: the section heading in the report.
    scene         str: the scene, relative to the repository root ("scenes/lj_crystal.lua").
    error_name    str: what the error is ("NVE total-energy fluctuation").
    error_unit    str: its unit ("eV/atom"; "1" for a relative error).
    reference     str: the exact or reference answer and where it comes from (one sentence or
                  more; goes into the report as written).
    tables        tables(quick: bool) -> list of (series_name, fixed_sets, param_names, rows):
                    series_name  str, one series of the study (a curve in the figure; also the
                                 batch folder OUT/<name>/<series_name>, so letters, digits, _-.)
                    fixed_sets   dict NAME -> value: `--set NAME=VALUE` for every row
                    param_names  list of the table's columns (scene parameters)
                    rows         list of lists of values, one per run, in param_names order
                  Values are Python bool/int/float/str; bools are written true/false. A
                  parameter is either fixed or a column, never both (mdsph batch refuses it).
    error         error(row_dir: pathlib.Path, params: dict) -> float: the error of one run
                  from its files (row_dir/history.csv, run.json, VTU). `params` holds the
                  fixed sets and the row's values, typed as in `tables`.
    cost          cost(row_dir) -> dict. Default `default_cost`: wall_s (run.json
                  wall_seconds), particle_steps (particles * steps_run), threads. A study
                  may add keys (e.g. "wall_s_per_ps"); `cost_key` names the one plotted.
    checks        checks(points: list[Point]) -> list of (description, passed: bool): the known
                  orderings. The driver adds "every row produced a point" itself.
    default       dict NAME -> value: the shipped scene default of the knob(s) the study varies
                  (e.g. {"dt": 0.001, "shift": True}); the point whose params contain all of
                  these items (floats compared to 1e-9 relative) is "the default". The
                  driver checks that such a point exists (so the tables of both modes must
                  hold the default setting); {} means the knob has no shipped default (say
                  why in default_note).
    tolerance     float: the error the recommendation must meet (in error_unit); the study's
                  docstring or `tolerance_note` says why this value.

Optional fields:

    cost_key      key of the cost dict on the x axis and for the Pareto front (default "wall_s").
    cost_label    axis label and table heading of it (default "wall time [s]").
    cost_unit     its unit in running text (default "s").
    extras        extras(row_dir, params) -> dict NAME -> float: further columns of the points
                  table (e.g. a drift), not plotted. {} by default.
    extra_units   dict NAME -> unit of those columns.
    label         label(params) -> str: the setting a point is annotated with (default: the
                  table columns as "name=value").
    describe      describe(points, study) -> str: the "what this shows" paragraph, generated
                  from the numbers (the driver writes a generic one before it).
    tolerance_note  str: why this tolerance (report text).
    default_note  str: why the shipped default is what it is where it is off the front or is
                  not the recommendation; printed beside it, never left out.
    recommend_series  list of series names the recommendation is taken from (default None:
                  all), with `recommend_note` saying why the others are left out.
    assert_default  bool: quick mode asserts that the recommendation is the shipped default.
    baseline      dict NAME -> value (default {}: none): every row also runs once more with these
                  `--set`s (a companion run whose history the error subtracts, e.g. the same
                  column without its pulse, {"v0": 0.0}); the companions' batch is
                  OUT/<name>/<series>-baseline, and `baseline_dir(row_dir)` is a row's companion.
                  The names must not be table columns. A point's cost is its own run's.
    threads       int: OpenMP threads per run (default 1; run.py --threads overrides).
    quick_seconds float: rough expected wall time of the quick mode (documentation only).

Helpers for `error` and `cost`: run_record(row_dir) (run.json as a dict), param_value(row_dir,
NAME) (a parameter's final value), read_history(row_dir) (history.csv columns by heading and by
bare name), vtu_series(row_dir) and read_vtu(path) (the VTU files and their arrays, rows sorted
by particle id), baseline_dir(row_dir) (a row's companion run, studies with `baseline`),
stddev, slope, monotone.

Table values must not contain white space (mdsph batch splits its table on it).

A Point (one finished run) has: study, series, params (dict), label, row_dir, error, extras,
cost (dict), threads, load1_before / load1_after (the 1-minute load average before and after
its batch), command (the `mdsph run` that reproduces it, output folder as OUT_DIR), on_front.

The Pareto front (`pareto`): a point is on it when no other point of the study has both a lower
cost and a lower error.
"""
from __future__ import annotations

import csv
import json
import math
import os
import shlex
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional


# ----------------------------------------------------------------------------------------------
# The study interface


def default_cost(row_dir: Path) -> dict:
    """wall_s (run.json wall_seconds), particle_steps = particles * steps_run, threads."""
    rec = run_record(row_dir)
    return {
        "wall_s": float(rec["wall_seconds"]),
        "particle_steps": int(rec["particles"]) * int(rec["steps_run"]),
        "threads": int(rec["threads"]),
    }


def cpu_cost(row_dir: Path) -> dict:
    """default_cost and cpu_s (run.json cpu_seconds): the cost of the one-thread SPH studies,
    less sensitive than the wall time to the other jobs of a shared machine."""
    c = default_cost(row_dir)
    c["cpu_s"] = float(run_record(row_dir)["cpu_seconds"])
    return c


# The Study fields of a study that plots CPU time: Study(..., **CPU_COST).
CPU_COST = dict(cost=cpu_cost, cost_key="cpu_s", cost_label="CPU time, 1 thread [s]",
                cost_unit="s CPU")


@dataclass
class Study:
    name: str
    title: str
    scene: str
    error_name: str
    error_unit: str
    reference: str
    tables: Callable[[bool], list]
    error: Callable[[Path, dict], float]
    checks: Callable[[list], list]
    default: dict
    tolerance: float
    cost: Callable[[Path], dict] = default_cost
    cost_key: str = "wall_s"
    cost_label: str = "wall time [s]"
    cost_unit: str = "s"
    extras: Optional[Callable[[Path, dict], dict]] = None
    extra_units: dict = field(default_factory=dict)
    label: Optional[Callable[[dict], str]] = None
    describe: Optional[Callable[[list, "Study"], str]] = None
    tolerance_note: str = ""
    default_note: str = ""
    recommend_series: Optional[list] = None
    recommend_note: str = ""
    assert_default: bool = False
    baseline: dict = field(default_factory=dict)
    threads: int = 1
    quick_seconds: float = 60.0


@dataclass
class Point:
    study: str
    series: str
    params: dict
    table_params: dict
    label: str
    row_dir: Path
    error: float
    extras: dict
    cost: dict
    threads: int
    load1_before: float
    load1_after: float
    command: str
    on_front: bool = False

    def x(self, key: str) -> float:
        return float(self.cost[key])

    @property
    def wall_s(self) -> float:
        return float(self.cost["wall_s"])

    @property
    def particle_steps(self) -> int:
        return int(self.cost.get("particle_steps", 0))

    @property
    def ns_per_particle_step(self) -> float:
        ps = self.particle_steps
        return self.wall_s * 1e9 / ps if ps > 0 else float("nan")


# ----------------------------------------------------------------------------------------------
# Values, tables, batches


def fmt_value(v) -> str:
    """A parameter value as `--set` and the batch table take it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def parse_value(s: str):
    """The inverse of fmt_value for table cells: bool, int, float or str."""
    if s == "true":
        return True
    if s == "false":
        return False
    try:
        return int(s)
    except ValueError:
        pass
    try:
        return float(s)
    except ValueError:
        return s


def same_value(a, b) -> bool:
    if isinstance(a, bool) or isinstance(b, bool):
        return isinstance(a, bool) and isinstance(b, bool) and a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return math.isclose(float(a), float(b), rel_tol=1e-9, abs_tol=0.0) or a == b
    return str(a) == str(b)


def matches(params: dict, wanted: dict) -> bool:
    return all(k in params and same_value(params[k], v) for k, v in wanted.items())


def write_table(path: Path, param_names: list, rows: list, comment: str = "") -> None:
    lines = []
    if comment:
        lines.append("# " + comment)
    lines.append("  ".join(param_names))
    for r in rows:
        if len(r) != len(param_names):
            raise ValueError(f"{path}: row {r} has {len(r)} values for {len(param_names)} columns")
        lines.append("  ".join(fmt_value(v) for v in r))
    path.write_text("\n".join(lines) + "\n")


def loadavg() -> tuple:
    """The 1, 5 and 15 minute load averages (/proc/loadavg)."""
    try:
        parts = Path("/proc/loadavg").read_text().split()
        return float(parts[0]), float(parts[1]), float(parts[2])
    except (OSError, ValueError, IndexError):
        return float("nan"), float("nan"), float("nan")


@dataclass
class BatchResult:
    folder: Path
    command: list
    status: int
    seconds: float
    load_before: tuple
    load_after: tuple
    summary: list  # rows of summary.csv as dicts


def run_batch(mdsph: str, scene: str, table: Path, out: Path, fixed_sets: dict, threads: int,
              log: Path) -> BatchResult:
    """`mdsph batch SCENE --table T --out OUT --set k=v ... --jobs 1 --threads T --overwrite`.

    --overwrite: every row runs again, so every point comes from this invocation."""
    cmd = [mdsph, "batch", scene, "--table", str(table), "--out", str(out), "--jobs", "1",
           "--threads", str(threads), "--overwrite"]
    for k, v in fixed_sets.items():
        cmd += ["--set", f"{k}={fmt_value(v)}"]
    env = dict(os.environ)
    env.setdefault("OMP_WAIT_POLICY", "passive")
    before = loadavg()
    t0 = time.monotonic()
    with open(log, "w") as f:
        status = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, env=env)
    seconds = time.monotonic() - t0
    after = loadavg()
    summary = read_summary(out)
    return BatchResult(out, cmd, status, seconds, before, after, summary)


def read_summary(batch_dir: Path) -> list:
    p = Path(batch_dir) / "summary.csv"
    if not p.exists():
        return []
    with open(p, newline="") as f:
        return list(csv.DictReader(f))


def run_record(row_dir: Path) -> dict:
    with open(Path(row_dir) / "run.json") as f:
        return json.load(f)


def baseline_dir(row_dir: Path) -> Path:
    """The companion run of a row of a study with `baseline` (OUT/STUDY/SERIES-baseline/row)."""
    row_dir = Path(row_dir)
    return row_dir.parent.with_name(row_dir.parent.name + "-baseline") / row_dir.name


def param_value(row_dir: Path, name: str):
    """A parameter's final value from the row's run.json."""
    for p in run_record(row_dir)["params"]:
        if p["name"] == name:
            return p["value"]
    raise KeyError(f"{row_dir}/run.json has no parameter {name}")


def read_history(row_dir: Path) -> dict:
    """history.csv as columns: both the full heading (`total[eV]`) and the bare name (`total`)
    map to a list of floats."""
    with open(Path(row_dir) / "history.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{row_dir}/history.csv has no data rows")
    cols = {}
    for key in rows[0]:
        vals = [float(r[key]) for r in rows]
        cols[key] = vals
        cols.setdefault(key.split("[")[0].strip(), vals)
    return cols


def vtu_series(row_dir: Path, pvd: str = "particles.pvd") -> list:
    """[(time_ps, path)] of the row's VTU files, from its PVD collection, in time order."""
    import xml.etree.ElementTree as ET
    root = ET.parse(Path(row_dir) / pvd).getroot()
    out = [(float(d.get("timestep")), Path(row_dir) / d.get("file"))
           for d in root.find("Collection").findall("DataSet")]
    return sorted(out, key=lambda x: x[0])


def read_vtu(path: Path) -> dict:
    """A VTU file's point arrays as numpy arrays (python3-vtk9), by name, plus "points" (N x 3,
    Å), rows sorted by the `id` array when there is one (so two files' rows match)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    grid = reader.GetOutput()
    out = {"points": vtk_to_numpy(grid.GetPoints().GetData()).copy()}
    pd = grid.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        out[pd.GetArrayName(k)] = vtk_to_numpy(pd.GetArray(k)).copy()
    if "id" in out:
        order = np.argsort(out["id"], kind="stable")
        out = {k: v[order] for k, v in out.items()}
    return out


def reproducing_command(row_dir: Path, mdsph_shown: str = "build/mdsph") -> str:
    """The row's `mdsph run ...` from run.json command_line, the --out value as OUT_DIR."""
    argv = list(run_record(row_dir)["command_line"])
    out = []
    k = 0
    while k < len(argv):
        a = argv[k]
        if k == 0:
            out.append(mdsph_shown)
        elif a == "--out" and k + 1 < len(argv):
            out += ["--out", "OUT_DIR"]
            k += 1
        elif a.startswith("--out="):
            out.append("--out=OUT_DIR")
        elif a == "--overwrite":
            pass
        else:
            out.append(relative_scene(a))
        k += 1
    return " ".join(shlex.quote(a) if a != "OUT_DIR" else a for a in out)


def relative_scene(arg: str) -> str:
    """An absolute path inside the repository shown relative to its root."""
    root = Path(__file__).resolve().parents[2]
    try:
        p = Path(arg)
        if p.is_absolute() and p.resolve().is_relative_to(root):
            return str(p.resolve().relative_to(root))
    except (OSError, ValueError):
        pass
    return arg


# ----------------------------------------------------------------------------------------------
# Statistics and the front


def mean(xs):
    return sum(xs) / len(xs)


def stddev(xs) -> float:
    """Population standard deviation (about the mean), as tests/test_nve.cpp."""
    m = mean(xs)
    return math.sqrt(sum((x - m) ** 2 for x in xs) / len(xs))


def slope(t, y) -> float:
    """Least-squares slope of y against t."""
    tm, ym = mean(t), mean(y)
    stt = sum((a - tm) ** 2 for a in t)
    return sum((a - tm) * (b - ym) for a, b in zip(t, y)) / stt if stt > 0 else float("nan")


def pareto(points: list, cost_key: str) -> None:
    """Mark on_front: no other point has both lower cost and lower error."""
    for p in points:
        p.on_front = math.isfinite(p.error) and not any(
            q is not p and math.isfinite(q.error) and q.x(cost_key) < p.x(cost_key)
            and q.error < p.error for q in points)


# Timing noise of a shared machine: two costs within this fraction of each other are not told
# apart by one run each (docs/results.md: loop times of one run repeated vary by ±20-50 %).
COST_NOISE = 0.2


def recommendation(points: list, tolerance: float, cost_key: str, series=None, prefer=None):
    """The cheapest point on the front whose error meets the tolerance, or None; with `series`,
    the front of those series' points only. With `prefer` (the shipped default's point): where
    that point meets the tolerance too and costs at most (1 + COST_NOISE) times the cheapest, it
    is the recommendation, since one run each cannot say which of the two is cheaper."""
    rec = _cheapest_within(points, tolerance, cost_key, series)
    if (rec is not None and prefer is not None and prefer is not rec
            and (series is None or prefer.series in series)
            and math.isfinite(prefer.error) and prefer.error <= tolerance
            and prefer.x(cost_key) <= (1.0 + COST_NOISE) * rec.x(cost_key)):
        return prefer
    return rec


def _cheapest_within(points: list, tolerance: float, cost_key: str, series=None):
    if series is not None:
        sub = [p for p in points if p.series in series]
        keep = {id(p): p.on_front for p in points}
        pareto(sub, cost_key)
        front = {id(p) for p in sub if p.on_front}
        for p in points:
            p.on_front = keep[id(p)]
        ok = [p for p in sub if id(p) in front and p.error <= tolerance]
        return min(ok, key=lambda p: p.x(cost_key)) if ok else None
    ok = [p for p in points if p.on_front and p.error <= tolerance]
    return min(ok, key=lambda p: p.x(cost_key)) if ok else None


def monotone(values, strict=True, increasing=True) -> bool:
    pairs = list(zip(values, values[1:]))
    if increasing:
        return all((b > a) if strict else (b >= a) for a, b in pairs)
    return all((b < a) if strict else (b <= a) for a, b in pairs)


def fmt_num(x, digits=3) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    if x == 0:
        return "0"
    ax = abs(x)
    if ax >= 1e4 or ax < 1e-2:
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}"
