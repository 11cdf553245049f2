"""MD-SPH coupling: the bridging options (bridge A, B, C) and the ghost-force corrections (ghost
none, initial, current) on the nanoindentation, against full MD of the same slab.

scenes/nanoindent.lua, the same slab and indenter in every run; the runs differ only in
`bridge` and `ghost` (the SPH side: formulation = total (TLSPH), material = lj_consistent, no
atom partners, set explicitly so that the rows do not depend on the scene's preset).
The reference is mdsph's own full MD of the same atoms (`full_md = true`, series full_md, listed
first so that it has run before the hybrid rows are measured). The error is the relative
deviation of the elastic-branch stiffness: |C / C_md - 1| with C of P = C d^1.5 fitted over
0.5 <= d <= 2.5 Å (indentation.py, as viz/indent_elastic_fit.py); the point-by-point mean of
|F - F_md| / F_md over the same depths and the signed dC are extra columns. Cost: wall seconds
of the run (one thread).

Series: full_md (the reference; its error is 0 by definition and it is a point of its own, with
its own cost); bridge (A, B, C, each without ghost correction: the three options as the paper
defines them); ghost_B (bridge B with the dead-load correction `initial` and the force-based
`current`, the scene default). Bridge B without correction is in the series bridge.

Sizes: quick, a 4 x 4-cell slab of 8 MD over 6 SPH layers under R = 8 Å (the short
indentation of tests/test_bridge.cpp), 0.5 Å gap, 0.5 ps relaxation, 6 ps (contact at 1 ps,
d = 2.5 Å at 6 ps); 2026-12-16 on the 2-core machine: full MD 0.8 s, a hybrid 5-6 s at load
1.3-1.8 (3.4 s and 23 s at load 10); the quick mode of this study 18 s. Full:
the demo slab (10 x 10 cells, 8 MD over 18 SPH layers, R = 20 Å) with a 1 Å gap, 1 ps relaxation
and 7.5 ps (contact at 2 ps, d = 2.75 Å at the end) instead of the demo's 2 Å, 3 ps and 22 ps:
the elastic branch only: 766 s for the six runs at load 5.3-7.5 (2026-12-16; a hybrid run of
the whole demo takes 330-370 s on one thread, docs/results.md).

The interface's own tests are the studies coupling_patch (the bulk stresses of a uniformly
strained column in equilibrium, scenes/bridge_patch.lua) and coupling_pulse (the transmission of
a compressive pulse, scenes/bridge_pulse.lua); the per-particle force balance of the transition
layers stays in tests/test_bridge.cpp (docs/results.md, "Bridging tests").
"""
import indentation as ind
from common import Study

COMMON = {"formulation": "total", "material": "lj_consistent", "atom_partners": False,
          "vtk_every": 0, "history_every": 50, "speed": 0.5, "K": 10.0}
QUICK = dict(cells_x=4, cells_z=4, md_layers=8, sph_layers=6, radius=8.0, gap=0.5, relax=0.5,
             duration=6.0)
FULL = dict(cells_x=10, cells_z=10, md_layers=8, sph_layers=18, radius=20.0, gap=1.0, relax=1.0,
            duration=7.5)
QUICK_BRIDGES, FULL_BRIDGES = ["A", "B"], ["A", "B", "C"]
QUICK_GHOSTS, FULL_GHOSTS = ["current"], ["initial", "current"]


def tables(quick):
    size = dict(QUICK if quick else FULL)
    fixed = dict(COMMON)
    fixed.update(size)
    out = [("full_md", dict(fixed), ["full_md"], [[True]])]
    f = dict(fixed, ghost="none")
    out.append(("bridge", f, ["bridge"], [[b] for b in (QUICK_BRIDGES if quick else FULL_BRIDGES)]))
    f = dict(fixed, bridge="B")
    out.append(("ghost_B", f, ["ghost"], [[g] for g in (QUICK_GHOSTS if quick else FULL_GHOSTS)]))
    return out


_is_md = ind.is_full_md


def extras(row_dir, params):
    return ind.branch_extras(row_dir, params)


def label(params):
    if _is_md(params):
        return "full MD"
    return f"{params['bridge']}, ghost {params['ghost']}"


def _find(points, bridge=None, ghost=None, md=False):
    for p in points:
        if md and _is_md(p.params):
            return p
        if not md and not _is_md(p.params) and p.params.get("bridge") == bridge \
                and p.params.get("ghost") == ghost:
            return p
    return None


_pct = ind.pct


def checks(points):
    out = []
    md = _find(points, md=True)
    hyb = [p for p in points if not _is_md(p.params)]
    if md and hyb:
        slowest_ratio = min(p.wall_s for p in hyb) / md.wall_s
        out.append((f"full MD costs less than every hybrid at one SPH particle per atom (the "
                    f"cheapest hybrid takes {slowest_ratio:.1f}x full MD's {md.wall_s:.3g} s; "
                    "docs/results.md: 7-8.6x on the demo slab)",
                    all(p.wall_s > md.wall_s for p in hyb)))
    a, b = _find(points, "A", "none"), _find(points, "B", "none")
    if a and b:
        out.append((f"bridge B is closer to full MD than bridge A in the elastic branch "
                    f"(dC {_pct(b.extras['dC'])} against {_pct(a.extras['dC'])})",
                    b.error < a.error))
    cur = _find(points, "B", "current")
    if cur:
        out.append((f"the default (B, ghost current) follows full MD within the 5 % criterion "
                    f"(dC {_pct(cur.extras['dC'])}, mean |F - F_md| / F_md "
                    f"{100 * cur.extras['mean_dF']:.1f} %)", cur.error <= 0.05))
    return out


def describe(points, study):
    md = _find(points, md=True)
    s = ind.hybrid_sentences(points, md, ratio_digits=1)
    none, cur = _find(points, "B", "none"), _find(points, "B", "current")
    if none and cur:
        s.append(f"With bridge B the force-based ghost correction moves dC from "
                 f"{_pct(none.extras['dC'])} (none) to {_pct(cur.extras['dC'])} (current)"
                 + (f", initial {_pct(_find(points, 'B', 'initial').extras['dC'])}"
                    if _find(points, "B", "initial") else "")
                 + ": in the elastic branch of this TLSPH / lj_consistent hybrid the "
                 "corrections change the stiffness by "
                 f"{100 * abs(cur.extras['dC'] - none.extras['dC']):.1f} percentage points, "
                 + ("closer to full MD." if cur.error < none.error else
                    "not closer to full MD (docs/results.md reports the correction helping the "
                    "elastic branch with the saitoh2010 material, +8.8 % to +6.6 %, and hurting "
                    "it with lj_consistent and the updated SPH side, -1.4 % to -3.5 %)."))
    hyb = sorted((p for p in points if not _is_md(p.params)), key=lambda p: p.error)
    ok = [p for p in hyb if p.error <= study.tolerance]
    if ok and cur and min(ok, key=lambda p: p.wall_s) is not cur:
        c = min(ok, key=lambda p: p.wall_s)
        s.append(f"The cheapest hybrid within the tolerance, {c.label}, is "
                 f"{100 * (1 - c.wall_s / cur.wall_s):.0f} % cheaper than the default in this "
                 "invocation (machine load "
                 f"{c.load1_before:.1f}-{cur.load1_after:.1f}); "
                 + ("a difference of that size is within the timing noise of this shared "
                    "machine (docs/results.md: loop times ±30-50 %), so it is no reason to leave "
                    "the default" if c.wall_s > 0.7 * cur.wall_s else
                    "more than the timing noise of this shared machine (docs/results.md: loop "
                    "times ±30-50 %), but the default is chosen for the interface, not for the "
                    "elastic branch (note below)")
                 + (" — and bridge A shakes the SPH side (kinetic energy 4-9 eV against "
                    "0.04-0.45 eV with B in the first 10 ps, docs/results.md) and leaves the "
                    "SPH particles of the patch test 148x out of balance." if
                    c.params.get("bridge") == "A" else "."))
    if hyb:
        s.append(f"Closest to full MD: {hyb[0].label}; farthest: {hyb[-1].label}.")
        w = [p.wall_s for p in hyb]
        loads = [x for p in hyb for x in (p.load1_before, p.load1_after)]
        span = max(w) / min(w) - 1
        s.append(f"The hybrids' wall times span {min(w):.3g}-{max(w):.3g} s "
                 f"({100 * span:.0f} %) while the machine's load went "
                 f"{min(loads):.1f}-{max(loads):.1f}: "
                 + ("the bridge and the ghost correction change the cost little next to the "
                    "SPH side itself" if span < 0.3 else
                    "a spread of that size on a shared machine whose load changed during the "
                    "study is as much load as model (every hybrid does the same SPH work; the "
                    "bridge passes differ only in which pair forces they sum)")
                 + ", so the choice among them is one of accuracy (and of the interface's "
                 "patch test), not of cost.")
    return " ".join(s)


STUDY = Study(
    name="coupling",
    title="MD-SPH bridging options and ghost corrections (nanoindentation)",
    scene="scenes/nanoindent.lua",
    error_name="elastic-branch deviation from full MD |C/C_md - 1|",
    error_unit="1",
    reference=("mdsph's full MD of the same slab (`full_md = true`: every particle an LJ atom, "
               "same indenter and motion), run in this study (series full_md). C is the "
               "least-squares fit of P = C d^1.5 over 0.5 <= d <= 2.5 Å, as "
               "viz/indent_elastic_fit.py (docs/results.md: the scheme must follow full MD "
               "within 5 % there); mean_dF is the mean of |F - F_md(d)| / F_md(d) over the "
               "same rows. Quick: 4 x 4 cells, 8 MD over 6 SPH layers, R = 8 Å, 6 ps; full: "
               "the demo slab (10 x 10 cells, 8 over 18 layers, R = 20 Å), 1 Å gap, 1 ps relaxation, 7.5 ps. SPH side "
               "TLSPH with lj_consistent in every hybrid."),
    tables=tables,
    error=ind.error,
    extras=extras,
    extra_units={"C": "eV/Å^2.5", "dC": "1", "mean_dF": "1"},
    label=label,
    checks=checks,
    describe=describe,
    default={"bridge": "B", "ghost": "current", "formulation": "total"},
    recommend_series=["bridge", "ghost_B"],
    recommend_note=("full MD is the reference (error 0 by definition) and, at one SPH particle "
                    "per atom, cheaper than any hybrid: the recommendation is taken among the "
                    "hybrids. What makes the hybrid pay is grading and multiple time stepping "
                    "(study hybrid)."),
    tolerance=0.05,
    tolerance_note=("5 % is the criterion the recommended scheme was chosen by (docs/results.md, "
                    "'Nanoindentation: the default scheme, and why')."),
    default_note=("ghost = current is the default because it is the only bridge that passes "
                  "the interface patch test on both sides (tests/test_bridge.cpp: atoms 3.2 %, "
                  "SPH 1.6 %; B alone leaves the atoms at 124 %; the bulk stresses of study "
                  "coupling_patch) and transmits a pulse within 5 % of the impedance ratio with "
                  "either SPH side (study coupling_pulse); the elastic branch alone does not "
                  "single it out, "
                  "and the full-MD reference, exact and cheaper at one SPH particle per atom, "
                  "keeps every hybrid off this study's front."),
    assert_default=False,
    threads=1,
    quick_seconds=20.0,
)
