"""The hybrid's own knobs: SPH resolution levels (1, 2, 3), multiple time stepping (mts) and the
depth of the MD region (md_layers), on the nanoindentation, against full MD of the same slab.

scenes/nanoindent.lua with bridge B, ghost current, formulation total, lj_consistent and no atom
partners (set explicitly; series material: lj_cubic, without and with atom partners), the slab given by `thickness` so that every model is the same physical slab
(as tests/validation/hybrid_payoff.sh). The reference is mdsph's full MD of that slab
(`full_md = true`, series full_md, listed first). The error is |C / C_md - 1|, C of
P = C d^1.5 fitted over 0.5 <= d <= 2.5 Å (indentation.py, as viz/indent_elastic_fit.py);
extra columns: the signed dC, the point-by-point mean |F - F_md| / F_md over the same depths, and
the first load drop (force and depth at the running maximum before the force falls 5 % below
it, viz/hybrid_payoff.py) where the run reaches one (— where it does not). Cost: wall seconds
(one thread).

Series: full_md; one_step (levels 1, 2, 3, every SPH particle on dt); mts (graded levels with
each level on its own multiple of dt); md_layers (levels = the deepest grading of the mode, mts,
with the MD region 6 or 12 layers deep; its 8-layer point is the mts series' point); material
(full mode: the same graded mts hybrid with the cubic SPH material lj_cubic, without and with
TLSPH's atom partners, atom_partners = true; its lj_consistent point is the mts series' point).

Sizes. Quick: 4 x 4 cells, 60 Å thick (30 layers), R = 8 Å, 1 Å gap, 1 ps relaxation, 7.5 ps
(d = 2.75 Å at the end, the elastic branch only): full MD, levels = 1 and levels = 2 with mts.
Full: 8 x 8 cells (the coarsest level of levels = 3 needs multiples of 4), 94 Å thick (46 layers:
thin, but with a 4x level below the scene's mid_depth = 40 Å for md_layers = 12 too; 86 Å has
none there), R = 15 Å, 22 ps (d = 9.5 Å at the end): past the first load drop, which full MD of
this slab reaches at 7.8 Å and the graded hybrid with mts at 8.3 Å (2026-12-16, 20 ps runs: 44 s
and 37 s on one thread). The sizes of tests/validation/hybrid_payoff.sh (20 x 20 cells, 150 Å,
22 ps) take about 35 minutes on 2 cores with the uniform hybrid alone at 11 ps
(docs/hybrid-payoff.md), far over this report's time, so the full mode is smaller. On a slab
this thin the MD region is a large share of the particles, so the graded hybrid saves less
against full MD than on the 150 Å slab of docs/hybrid-payoff.md (0.65 of full MD's time) or at
scale (0.35).

Timings 2026-12-16, 2-core machine: quick 20 s at load 1.8 (45 s at load 10); full (then 7.5 ps)
241 s at load 1.2-3.3 (the uniform hybrid 99 s of it); at 22 ps about three times that.
"""
import indentation as ind
from common import Study

COMMON = {"bridge": "B", "ghost": "current", "formulation": "total", "material": "lj_consistent",
          "atom_partners": False,
          "vtk_every": 0, "history_every": 50, "speed": 0.5, "K": 10.0}
QUICK = dict(cells_x=4, cells_z=4, thickness=60.0, radius=8.0, gap=1.0, relax=1.0, duration=7.5)
FULL = dict(cells_x=8, cells_z=8, thickness=94.0, radius=15.0, gap=1.0, relax=1.0, duration=22.0)
MD_LAYERS = 8  # the scene default
MATERIAL = COMMON["material"]  # the points of the series other than `material`


def tables(quick):
    fixed = dict(COMMON)
    fixed.update(QUICK if quick else FULL)
    out = [("full_md", dict(fixed), ["full_md"], [[True]])]
    f = dict(fixed, md_layers=MD_LAYERS)
    if quick:
        out.append(("one_step", dict(f, mts=False), ["levels"], [[1]]))
        out.append(("mts", dict(f, mts=True), ["levels"], [[2]]))
    else:
        out.append(("one_step", dict(f, mts=False), ["levels"], [[1], [2], [3]]))
        out.append(("mts", dict(f, mts=True), ["levels"], [[2], [3]]))
        out.append(("md_layers", dict(fixed, levels=3, mts=True), ["md_layers"], [[6], [12]]))
        g = {k: v for k, v in f.items() if k not in ("material", "atom_partners")}
        out.append(("material", dict(g, levels=3, mts=True), ["material", "atom_partners"],
                    [["lj_cubic", False], ["lj_cubic", True]]))
    return out


_is_md = ind.is_full_md


def extras(row_dir, params):
    drop_p, drop_d = ind.first_drop(row_dir)
    ext = dict(ind.branch_extras(row_dir, params), drop_force=drop_p, drop_depth=drop_d,
               drop_dP=float("nan"), drop_dd=float("nan"))
    if _is_md(params):
        ext.update(drop_dP=0.0 if ind.finite(drop_p) else float("nan"),
                   drop_dd=0.0 if ind.finite(drop_d) else float("nan"))
    else:
        md_p, md_d = ind.first_drop(ind.reference_dir(row_dir))
        if ind.finite(drop_p) and ind.finite(md_p):
            ext.update(drop_dP=drop_p / md_p - 1.0, drop_dd=drop_d - md_d)
    return ext


def label(params):
    if _is_md(params):
        return "full MD"
    s = f"L{params['levels']}" + (" mts" if params.get("mts") else "")
    if params.get("md_layers", MD_LAYERS) != MD_LAYERS:
        s += f" md{params['md_layers']}"
    if params.get("material", MATERIAL) != MATERIAL:
        s += f" {params['material']}"
    if params.get("atom_partners"):
        s += " partners"
    return s


def _same_material(params):
    return params.get("material", MATERIAL) == MATERIAL and not params.get("atom_partners")


def _find(points, levels=None, mts=None, md_layers=MD_LAYERS, md=False):
    for p in points:
        if md:
            if _is_md(p.params):
                return p
            continue
        if _is_md(p.params):
            continue
        if p.params.get("levels") == levels and bool(p.params.get("mts")) == mts \
                and p.params.get("md_layers", MD_LAYERS) == md_layers and _same_material(p.params):
            return p
    return None


_pct = ind.pct


def checks(points):
    out = []
    md = _find(points, md=True)
    l1 = _find(points, 1, False)
    graded_mts = [p for p in points if not _is_md(p.params) and p.params.get("mts")
                  and p.params.get("levels", 1) > 1]
    if md and l1:
        out.append((f"the uniform hybrid (levels = 1, one SPH particle per atom) costs more than "
                    f"full MD on the same slab ({l1.wall_s:.3g} against {md.wall_s:.3g} s; "
                    "docs/results.md: 7-8.6x on the demo slab)", l1.wall_s > md.wall_s))
    if l1 and graded_mts:
        g = min(graded_mts, key=lambda p: p.wall_s)
        out.append((f"grading with multiple time stepping costs less than the uniform hybrid "
                    f"({g.label}: {g.wall_s:.3g} s against {l1.wall_s:.3g} s; docs/results.md: "
                    "9.9x less on the 150 Å slab)", g.wall_s < l1.wall_s))
    # Multiple time stepping against the same grading on one step (full mode: levels 2 and 3).
    # 2026-12-16, full mode: C within 0.11 percentage points, wall time about half; docs/results.md
    # (150 Å slab): C within 0.1 %, TLSPH 13.5x cheaper.
    pairs = [(a, b) for a in points for b in points
             if not _is_md(a.params) and not _is_md(b.params) and not a.params.get("mts")
             and b.params.get("mts") and a.params.get("levels") == b.params.get("levels")
             and a.params.get("md_layers", MD_LAYERS) == b.params.get("md_layers", MD_LAYERS)
             and _same_material(a.params) and _same_material(b.params)]
    if pairs:
        out.append(("multiple time stepping changes C by less than 0.5 % against the same "
                    "grading on one step ("
                    + ", ".join(f"{a.label}: {_pct(b.extras['C'] / a.extras['C'] - 1)}"
                                for a, b in pairs) + ")",
                    all(abs(b.extras["C"] / a.extras["C"] - 1) < 0.005 for a, b in pairs)))
        out.append(("multiple time stepping costs less than the same grading on one step ("
                    + ", ".join(f"{a.label}: {b.wall_s:.3g} against {a.wall_s:.3g} s"
                                for a, b in pairs) + ")",
                    all(b.wall_s < a.wall_s for a, b in pairs)))
    # Full mode indents to 9.5 Å, past the first load drop of full MD (7.8 Å on this slab,
    # 2026-12-16) and of the graded hybrid (8.3 Å): every run must reach it.
    deep = [p for p in points if float(p.params.get("duration", 0)) >= 20.0]
    if deep:
        out.append(("full mode: every run reaches the first load drop ("
                    + ", ".join(f"{p.label}: " + (f"{p.extras['drop_depth']:.2f} Å"
                                                  if ind.finite(p.extras["drop_depth"]) else "none")
                                for p in deep) + ")",
                    all(ind.finite(p.extras["drop_depth"]) for p in deep)))
    hyb = [p for p in points if not _is_md(p.params)]
    if hyb:
        worst = max(hyb, key=lambda p: p.error)
        out.append((f"every hybrid follows full MD within the 5 % criterion in the elastic branch "
                    f"(largest |dC|: {worst.label}, {_pct(worst.extras['dC'])})",
                    all(p.error <= 0.05 for p in hyb)))
    return out


def describe(points, study):
    md = _find(points, md=True)
    s = ind.hybrid_sentences(points, md, ratio_digits=2)
    cheaper = [p for p in points if not _is_md(p.params) and md and p.wall_s < md.wall_s]
    if md:
        s.append(("Cheaper than full MD on this slab: " + ", ".join(
            f"{p.label} ({100 * (1 - p.wall_s / md.wall_s):.0f} % less)" for p in cheaper)
            + (" — each by less than 30 %, within the timing noise of this shared machine "
               "(docs/hybrid-payoff.md: repeated runs of one pair gave ratios 0.65-1.0), so the "
               "saving on this thin slab is suggested, not established; it grows with the "
               "slab's depth (0.65 of full MD at 150 Å, 0.35 at 300 Å, docs/hybrid-payoff.md)."
               if all(p.wall_s > 0.7 * md.wall_s for p in cheaper) else "."))
                  if cheaper else
                 "No hybrid is cheaper than full MD on this slab: the MD region and the coupling "
                 "are too large a share of so thin a slab (docs/hybrid-payoff.md: the graded "
                 "hybrid with its own time steps takes 0.65 of full MD's time at 150 Å, 0.35 at "
                 "300 Å).")
    drops = [p for p in points if ind.finite(p.extras.get("drop_depth", float("nan")))]
    if drops:
        s.append("First load drop: " + "; ".join(
            f"{p.label} {p.extras['drop_force']:.3g} eV/Å at {p.extras['drop_depth']:.2f} Å"
            + ("" if _is_md(p.params) or not ind.finite(p.extras["drop_dP"]) else
               f" ({_pct(p.extras['drop_dP'])} in force, {p.extras['drop_dd']:+.2f} Å in depth "
               "against full MD)")
            for p in drops) + ". The drop is where the MD region first yields (dislocations "
            "nucleate under the indenter); a hybrid that puts it at the same force and depth "
            "has the MD region's stress right, not only the elastic stiffness.")
    else:
        s.append("No run reaches the first load drop (quick mode ends in the elastic branch).")
    return " ".join(s)


STUDY = Study(
    name="hybrid",
    title="The hybrid's knobs: SPH levels, multiple time stepping, MD region depth, SPH material",
    scene="scenes/nanoindent.lua",
    error_name="elastic-branch deviation from full MD |C/C_md - 1|",
    error_unit="1",
    reference=("mdsph's full MD of the same physical slab (`full_md = true`, same thickness, "
               "indenter and motion), run in this study (series full_md). C is the least-squares "
               "fit of P = C d^1.5 over 0.5 <= d <= 2.5 Å, as viz/indent_elastic_fit.py; "
               "mean_dF the mean |F - F_md(d)| / F_md(d) over the same rows; the first load "
               "drop as viz/hybrid_payoff.py (5 % below the running maximum). Quick: 4 x 4 "
               "cells, 60 Å thick, R = 8 Å, 7.5 ps (elastic branch only); full: 8 x 8 cells, 94 Å "
               "thick, R = 15 Å, 22 ps (9.5 Å deep, past the first load drop; the "
               "hybrid_payoff.sh sizes do not fit the report's time: study_hybrid.py). "
               "drop_dP, drop_dd: the drop's force (relative) and depth (Å) against full MD's. "
               "Scheme: bridge B, ghost current, TLSPH, lj_consistent (series material: "
               "lj_cubic, without and with atom partners)."),
    tables=tables,
    error=ind.error,
    extras=extras,
    extra_units={"C": "eV/Å^2.5", "dC": "1", "mean_dF": "1", "drop_force": "eV/Å",
                 "drop_depth": "Å", "drop_dP": "1", "drop_dd": "Å"},
    label=label,
    checks=checks,
    describe=describe,
    default={"levels": 1, "mts": False, "md_layers": MD_LAYERS},
    recommend_series=["one_step", "mts", "md_layers", "material"],
    recommend_note=("full MD is the reference (error 0 by definition); the recommendation is "
                    "taken among the hybrids."),
    tolerance=0.05,
    tolerance_note=("5 % is the criterion of the recommended scheme and of the pay-off goal "
                    "(docs/results.md, docs/hybrid-payoff.md)."),
    default_note=("levels = 1 (one SPH particle per atom) is the paper's hybrid and the scene "
                  "default because it needs no grading choices and works with either SPH "
                  "formulation (levels > 1 and mts need formulation = total); it is the most "
                  "expensive hybrid, and the graded one with its own time steps is the one to "
                  "use for speed (`--set levels=3 --set mts=true`, or levels = 2 on a slab too "
                  "thin for a 4x level)."),
    assert_default=False,
    threads=1,
    quick_seconds=20.0,
)
