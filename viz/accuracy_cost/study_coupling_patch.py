"""MD-SPH coupling, the interface patch test: the bridging options (bridge A, B, C) and the ghost
corrections (none, initial, current), with either SPH formulation, on a uniformly strained column.

scenes/bridge_patch.lua: an fcc column, 2 x 2 cells across, periodic in x and z, 12 MD over 12 SPH
(010) layers, material lj_consistent (the SPH C11 is the LJ crystal's, so both sides carry the
same stress at the same strain). The end layer pairs (grips) stretch it to 0.5 % in 0.5 ps and are
then held while the rest relaxes under viscous damping (10/ps) to 4 ps. In equilibrium the axial
stress is uniform: a consistent interface leaves the MD and SPH bulks (7-17 Å from the interface)
at the same sigma_yy. The error is their mismatch |sigma_MD - sigma_SPH| / |sigma_SPH| (the last
history row, a 100-step mean); the kinetic energy left at the end is an extra column (the
relaxation has converged when it is small). The atoms' virial stress uses the unstrained atomic
volume, 0.5 % high at this strain: the floor of the error.

The force balance of the transition layers themselves (r = |net| / |one-sided| per particle),
which needs each force engine evaluated alone, stays in the C++ test (tests/test_bridge.cpp,
"Bridge patch test"), which also checks the bulk stresses of this equilibrium.

Series: updated (SPHDensity + SPHStress + SPHForce, the paper's SPH side), total (TLSPH, the
recommended one); in each, (bridge, ghost) pairs. Quick: B none and B current in each; full: A,
B, C without correction and B with initial and current. Cost: wall seconds (one thread; 192
particles, 4000 steps, a few seconds a run).
"""
import interface as iface
from common import Study, read_history

COMMON = {"material": "lj_consistent"}


def tables(quick):
    return iface.tables(COMMON, quick)


def _last(h, name):
    return float(h[name][-1])


def error(row_dir, params):
    h = read_history(row_dir)
    md, sph = _last(h, "bulk_md_yy[GPa]"), _last(h, "bulk_sph_yy[GPa]")
    return abs(md - sph) / abs(sph)


def extras(row_dir, params):
    h = read_history(row_dir)
    return {"sigma_md": _last(h, "bulk_md_yy[GPa]"), "sigma_sph": _last(h, "bulk_sph_yy[GPa]"),
            "kinetic": _last(h, "kinetic[eV]")}


def checks(points):
    out = []
    tc = iface.find(points, "total", "B", "current")
    uc = iface.find(points, "updated", "B", "current")
    un = iface.find(points, "updated", "B", "none")
    out.append(("the recommended interface (B, ghost current, TLSPH) balances the two bulks "
                f"within 1 % ({iface.pct(tc)}; tests/test_bridge.cpp measured 0.08 % after a "
                "homogeneous strain)", tc is not None and tc.error < 0.01))
    out.append(("updated SPH side: the force-based ghost correction brings the two bulks "
                f"closer than the paper's B alone (current {iface.pct(uc)} against none "
                f"{iface.pct(un)})",
                uc is not None and un is not None and uc.error < un.error))
    out.append(("updated SPH side, B + current within the 5 % of docs/physics.md §7 (b) "
                f"({iface.pct(uc)})", uc is not None and uc.error < 0.05))
    out.append(("with B + current the TLSPH side is closer than the updated one "
                f"({iface.pct(tc)} against {iface.pct(uc)})",
                tc is not None and uc is not None and tc.error < uc.error))
    ke = [p.extras["kinetic"] for p in points]
    out.append(("every run relaxed: kinetic energy at the end below 1e-4 eV (max "
                f"{max(ke) if ke else float('nan'):.2g} eV)", bool(ke) and max(ke) < 1e-4))
    return out


def describe(points, study):
    s = []
    for f in ("updated", "total"):
        ps = [p for p in points if p.series == f]
        if ps:
            s.append(f"{f}: " + "; ".join(
                f"{p.label} {100 * p.error:.2f} % (MD {p.extras['sigma_md']:.4f}, SPH "
                f"{p.extras['sigma_sph']:.4f} GPa)" for p in ps) + ".")
    w = [p.wall_s for p in points]
    if w:
        s.append(f"The runs take {min(w):.3g}-{max(w):.3g} s: the interface choice costs little "
                 "next to the column itself, so the choice is one of accuracy.")
    return " ".join(s)


STUDY = Study(
    name="coupling_patch",
    title="MD-SPH coupling: the interface patch test (uniform strain)",
    scene="scenes/bridge_patch.lua",
    error_name="bulk stress mismatch |σ_yy,MD − σ_yy,SPH| / |σ_yy,SPH| in equilibrium at 0.5 % strain",
    reference=("zero: a uniformly strained column in equilibrium carries one axial stress, so "
               "the bulk of the MD side and of the SPH side (7-17 Å from the interface) must "
               "read the same σ_yy (docs/physics.md §7, test (b)); lj_consistent makes the two "
               "sides' moduli equal. sigma_md and sigma_sph [GPa] are the two bulks' σ_yy "
               "(tension positive); kinetic [eV] what the damped relaxation left."),
    tables=tables,
    error=error,
    extras=extras,
    extra_units={"sigma_md": "GPa", "sigma_sph": "GPa", "kinetic": "eV"},
    checks=checks,
    describe=describe,
    **iface.STUDY_FIELDS,
    tolerance_note="5 %: the patch-test criterion of docs/physics.md §7 (b).",
    default_note=("the scene default is the recommended interface of scenes/nanoindent.lua "
                  "(bridge B, ghost current, TLSPH). Where another setting within the "
                  "tolerance is cheaper it is by the timing noise of a few-second run: every "
                  "point does the same SPH and LJ work and differs only in which pair forces the "
                  "bridge sums."),
)
