"""Shared by study_coupling_patch.py and study_coupling_pulse.py (not a study itself: run.py
loads study_*.py only): the MD-SPH interface studies run the same (bridge, ghost) pairs with
either SPH formulation, one series per formulation.
"""
QUICK_ROWS = [["B", "none"], ["B", "current"]]
FULL_ROWS = [["A", "none"], ["B", "none"], ["C", "none"], ["B", "initial"], ["B", "current"]]


def tables(fixed: dict, quick: bool):
    """One series per SPH formulation (updated, total), the (bridge, ghost) pairs as rows."""
    rows = QUICK_ROWS if quick else FULL_ROWS
    return [(f, dict(fixed, formulation=f), ["bridge", "ghost"], [list(r) for r in rows])
            for f in ("updated", "total")]


def label(params):
    return f"{params['bridge']}, {params['ghost']}"


def find(points, series, bridge, ghost):
    """The point of `series` with this bridge and ghost correction, or None."""
    for p in points:
        if p.series == series and p.params["bridge"] == bridge and p.params["ghost"] == ghost:
            return p
    return None


def pct(p):
    """A point's error in percent, or "missing"."""
    return f"{100 * p.error:.2f} %" if p else "missing"


# The Study fields both interface studies share: Study(..., **STUDY_FIELDS). Their default is
# the recommended interface of scenes/nanoindent.lua, which both scenes ship.
STUDY_FIELDS = dict(error_unit="1", label=label, tolerance=0.05, assert_default=False, threads=1,
                    quick_seconds=20.0,
                    default={"bridge": "B", "ghost": "current", "formulation": "total"})
