"""Nanoindentation measures and the Study pieces shared by study_coupling.py and study_hybrid.py (not a study itself:
run.py loads study_*.py only).

The elastic branch is measured as viz/indent_elastic_fit.py does it (docs/results.md,
"Nanoindentation: the default scheme, and why"): least squares of P = C d^1.5 over the history
rows with DMIN <= indenter_depth <= DMAX, C = sum(P d^1.5) / sum(d^3). The first load drop is
viz/hybrid_payoff.py's: scanning the rows with d >= DROP_DMIN (here the end of the elastic window, 2.5 Å), the first row whose force is below
(1 - DROP_REL) times the running maximum; the drop is reported at that maximum (force, depth).

The full-MD reference of a study is the single row of its series `full_md`, which the study's
tables list first, so run.py has run it before the hybrid rows' errors are computed.
"""
from __future__ import annotations

import math
from pathlib import Path

from common import read_history, read_summary

DMIN, DMAX = 0.5, 2.5      # Å, the elastic-branch window (both modes reach d = 2.75 Å or more)
DROP_REL = 0.05
DROP_DMIN = DMAX  # Å: past the elastic window (at 0.5 Å, hybrid_payoff.py's, the small forces of
                  # the quick slabs fall 5 % by noise: a "drop" at 0.7 Å, 1.9 eV/Å, 2026-12-16)
REFERENCE_SERIES = "full_md"


def depth_force(row_dir: Path):
    h = read_history(row_dir)
    return h["indenter_depth"], h["indenter_force"]


def hertz_c(row_dir: Path, dmin: float = DMIN, dmax: float = DMAX) -> float:
    """C of P = C d^1.5 (eV/Å^2.5), least squares over dmin <= d <= dmax (indent_elastic_fit.py)."""
    d, p = depth_force(row_dir)
    pairs = [(x, y) for x, y in zip(d, p) if dmin <= x <= dmax]
    if len(pairs) < 3:
        raise ValueError(f"{row_dir}: fewer than 3 history rows with {dmin} <= depth <= {dmax} Å "
                         f"(deepest {max(d):.2f} Å): run longer")
    return sum(y * x ** 1.5 for x, y in pairs) / sum(x ** 3 for x, _ in pairs)


def interp(xs, ys, x):
    """ys at x, linear between the first bracketing pair of rows (xs rising), None outside."""
    for i in range(1, len(xs)):
        if xs[i - 1] <= x <= xs[i] and xs[i] > xs[i - 1]:
            w = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + w * (ys[i] - ys[i - 1])
    return None


def mean_force_deviation(row_dir: Path, ref_dir: Path, dmin: float = DMIN,
                         dmax: float = DMAX) -> float:
    """mean over the run's rows with dmin <= d <= dmax of |F - F_ref(d)| / F_ref(d), F_ref
    interpolated linearly in depth (the rows of two runs of the same slab and indenter motion
    are at the same depths)."""
    d, p = depth_force(row_dir)
    dr, pr = depth_force(ref_dir)
    devs = []
    for x, y in zip(d, p):
        if dmin <= x <= dmax:
            r = interp(dr, pr, x)
            if r is not None and r > 0:
                devs.append(abs(y - r) / r)
    return sum(devs) / len(devs) if devs else float("nan")


def first_drop(row_dir: Path):
    """(force eV/Å, depth Å) at the running maximum before the first load drop, or (nan, nan)
    when the run ends before one (viz/hybrid_payoff.py first_drop)."""
    d, p = depth_force(row_dir)
    peak = None
    for j in range(len(p)):
        if d[j] < DROP_DMIN:
            continue
        if peak is None or p[j] > p[peak]:
            peak = j
        elif p[j] < (1 - DROP_REL) * p[peak]:
            return p[peak], d[peak]
    return float("nan"), float("nan")


def reference_dir(row_dir: Path) -> Path:
    """The full-MD row of the study whose batch folders hold row_dir (OUT/STUDY/SERIES/row)."""
    study_dir = Path(row_dir).parent.parent
    rows = read_summary(study_dir / REFERENCE_SERIES)
    ok = [r for r in rows if r.get("result") == "ok"]
    if not ok:
        raise ValueError(f"no finished full-MD reference row in {study_dir / REFERENCE_SERIES}")
    return study_dir / REFERENCE_SERIES / ok[0]["folder"]


def relative_c_error(row_dir: Path):
    """(|C / C_md - 1|, C / C_md - 1, C) of a run against the study's full-MD run."""
    c = hertz_c(row_dir)
    c_ref = hertz_c(reference_dir(row_dir))
    rel = c / c_ref - 1.0
    return abs(rel), rel, c


def finite(x) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x)


# ----------------------------------------------------------------------------------------------
# Study pieces of both indentation studies (full MD is the series full_md, error 0)


def is_full_md(params) -> bool:
    return bool(params.get("full_md", False))


def error(row_dir, params):
    """The studies' error: 0 for full MD, else |C / C_md - 1|."""
    return 0.0 if is_full_md(params) else relative_c_error(row_dir)[0]


def branch_extras(row_dir, params) -> dict:
    """C [eV/Å^2.5], the signed dC = C / C_md - 1 and mean_dF (mean |F - F_md| / F_md)."""
    c = hertz_c(row_dir)
    if is_full_md(params):
        return {"C": c, "dC": 0.0, "mean_dF": 0.0}
    _, dc, _ = relative_c_error(row_dir)
    return {"C": c, "dC": dc, "mean_dF": mean_force_deviation(row_dir, reference_dir(row_dir))}


def pct(x) -> str:
    return f"{100 * x:+.1f} %"


def hybrid_sentences(points, md, ratio_digits: int = 1) -> list:
    """["Full MD: C = ... in ... s.", "Hybrids: <label> dC ... (mean |dF|/F ..., N x full MD's
    time); ..."] for the describe paragraphs."""
    s = []
    if md:
        s.append(f"Full MD: C = {md.extras['C']:.3f} eV/Å^2.5 in {md.wall_s:.3g} s.")
    rows = []
    for p in points:
        if is_full_md(p.params):
            continue
        r = f"{p.label} dC {pct(p.extras['dC'])} (mean |dF|/F {100 * p.extras['mean_dF']:.1f} %"
        if md:
            r += f", {p.wall_s / md.wall_s:.{ratio_digits}f}x full MD's time"
        rows.append(r + ")")
    if rows:
        s.append("Hybrids: " + "; ".join(rows) + ".")
    return s
