"""SPH cantilever plate: the period error against the cost, by resolution, kernel, h/Δx and
formulation.

scenes/plate.lua (L = 200 Å, t = 20 Å, plane strain, saitoh2010 elastic, alpha = 0.2), run for
1.35 Euler-Bernoulli periods as tests/validation/plate_convergence.sh runs it. The period is the
second zero crossing of the tip's y - y0 (the tip starts at y0 moving up and comes back through
it at T/2 and T), as plate_convergence.sh and tests/test_sph.cpp measure it; the error is
|T - T_EB| / T_EB with the Euler-Bernoulli period T_EB = 107.1 ps (sph_reference.py, the scene's
formula). The signed error (T/T_EB - 1) is a second column: the plate is soft (T > T_EB).

Series:
  total         TLSPH (formulation=total, hourglass 10), cubic spline, h = 1.3Δx, at several
                resolutions (t/Δx = 4, 5, 7, 10 particles across; dt = 0.0025 Δx ps, the time
                steps of plate_convergence.sh, near the limit 0.3 h/c_L)
  updated_full  updated Lagrangian with the kernel correction in the velocity gradient and the
                force (formulation=updated correction=full), the same resolutions. Its error
                falls from 4 to 10 across here too; docs/results.md finds it rising again at 14
                across (+11.2 %, alpha = 1: the tensile instability of Eulerian kernels), a
                resolution too dear for this study (500 s of CPU), so the study asserts only
                that TLSPH is the more accurate at every common resolution.
  wendland      TLSPH with the Wendland C2 kernel (h = 1.3Δx)
  h_factor      TLSPH, cubic spline, h = 1.2 and 1.5Δx (h = 1.3Δx is the total series' point)

Cost: CPU seconds of the run (run.json cpu_seconds, one thread). The plate runs take 5-80 s of
CPU; on the shared 2-core machine their wall time was up to six times that (load 11 while these
studies were written), and wall-time differences of that size would decide the front by the
load of the moment. With one thread the CPU time is the work done; the wall time is in the
table too.
"""
import math

from common import CPU_COST, Study, monotone
from sph_reference import T_EB, plate_decay_per_period, plate_period

PERIODS = 1.35
# spacing (Å) -> dt (ps): plate_convergence.sh's cases (dt = 0.0025 spacing, rounded), and 4 across
DT = {5.0: 0.0125, 4.0: 0.01, 2.857142857142857: 0.007, 2.0: 0.005, 1.4285714285714286: 0.0035}

QUICK = dict(total=[5.0, 4.0], updated_full=[5.0], wendland=[5.0], h_factor=[])
FULL = dict(total=[5.0, 4.0, 2.857142857142857, 2.0],
            updated_full=[5.0, 4.0, 2.857142857142857, 2.0],
            wendland=[5.0, 4.0, 2.857142857142857],
            h_factor=[(4.0, 1.2), (4.0, 1.5)])


def tables(quick):
    c = QUICK if quick else FULL
    base = {"periods": PERIODS, "vtk_every": 0}
    cols = ["spacing", "dt"]
    out = [
        ("total", dict(base, formulation="total", kernel="cubic_spline", h_factor=1.3), cols,
         [[s, DT[s]] for s in c["total"]]),
        ("updated_full", dict(base, formulation="updated", correction="full",
                              kernel="cubic_spline", h_factor=1.3), cols,
         [[s, DT[s]] for s in c["updated_full"]]),
        ("wendland", dict(base, formulation="total", kernel="wendland_c2", h_factor=1.3), cols,
         [[s, DT[s]] for s in c["wendland"]]),
        ("h_factor", dict(base, formulation="total", kernel="cubic_spline"),
         ["spacing", "dt", "h_factor"], [[s, DT[s], hf] for s, hf in c["h_factor"]]),
    ]
    return [t for t in out if t[3]]


def error(row_dir, params):
    return abs(plate_period(row_dir) / T_EB - 1.0)


def extras(row_dir, params):
    return {"signed": plate_period(row_dir) / T_EB - 1.0,
            "period": plate_period(row_dir),
            "decay": plate_decay_per_period(row_dir)}


def across(params):
    return round(20.0 / params["spacing"])


def label(params):
    s = f"{across(params)} across"
    if params.get("h_factor", 1.3) != 1.3:
        s += f", h={params['h_factor']:g}Δx"
    return s


def _series(points, name):
    return sorted((p for p in points if p.series == name), key=lambda p: -p.params["spacing"])


def _at(points, series, spacing, h_factor=1.3):
    for p in points:
        if (p.series == series and math.isclose(p.params["spacing"], spacing)
                and math.isclose(p.params.get("h_factor", 1.3), h_factor)):
            return p
    return None


def _list(ps, key=lambda p: p.extras["signed"]):
    return ", ".join(f"{p.label}: {100 * key(p):+.2f} %" for p in ps)


def checks(points):
    out = []
    tot = _series(points, "total")
    out.append(("total (TLSPH): the error falls strictly as the resolution grows (" + _list(tot)
                + ")", len(tot) >= 2 and monotone([p.error for p in tot], strict=True, increasing=False)))
    out.append(("total (TLSPH): the plate is soft at every resolution, T > T_EB (converges from "
                "above, docs/results.md)", bool(tot) and all(p.extras["signed"] > 0 for p in tot)))
    up = _series(points, "updated_full")
    common = [(a, _at(points, "total", a.params["spacing"])) for a in up]
    common = [(a, b) for a, b in common if b is not None]
    if common:
        a, b = common[-1]
        out.append((f"at the finest resolution both formulations ran ({b.label}) TLSPH beats the "
                    f"corrected updated Lagrangian: {100 * b.error:.2f} % against "
                    f"{100 * a.error:.2f} %", b.error < a.error))
    if len(common) >= 2:
        out.append(("TLSPH has the smaller error at every resolution both formulations ran ("
                    + ", ".join(f"{b.label}: {100 * b.error:.2f} % against {100 * a.error:.2f} %"
                                for a, b in common) + ")",
                    all(b.error < a.error for a, b in common)))
    if common:
        out.append(("the updated Lagrangian costs more CPU than TLSPH at the same resolution "
                    "(TLSPH keeps its reference pairs; the updated form rebuilds a neighbour list: "
                    + ", ".join(
                        f"{b.label}: {a.cost['cpu_s']:.1f} against {b.cost['cpu_s']:.1f} s"
                        for a, b in common) + ")",
                    all(a.cost["cpu_s"] > b.cost["cpu_s"] for a, b in common)))
    if len(tot) >= 2:
        out.append(("total: the cost grows with the resolution (" + ", ".join(
            f"{p.label}: {p.cost['cpu_s']:.1f} s" for p in tot) + " CPU)",
            all(x.cost["cpu_s"] < y.cost["cpu_s"] for x, y in zip(tot, tot[1:]))))
    return out


def describe(points, study):
    s = []
    tot = _series(points, "total")
    if tot:
        s.append("TLSPH (total): period error " + _list(tot) + f" (T_EB = {T_EB:.2f} ps); N × "
                 "error (N particles across) is " + ", ".join(
                     f"{across(p.params) * 100 * p.error:.0f}" for p in tot)
                 + " % (constant for first-order convergence in Δx).")
    up = _series(points, "updated_full")
    if up:
        s.append("Updated Lagrangian, corrected: " + _list(up) + ".")
    for name, ps in (("TLSPH", tot), ("the corrected updated Lagrangian", up)):
        if len(ps) >= 2 and ps[-2].error > 0:
            s.append(f"From {ps[-2].label} to {ps[-1].label} the error of {name} falls by "
                     f"{100 * (1 - ps[-1].error / ps[-2].error):.0f} %.")
    wl = [(p, _at(points, "total", p.params["spacing"])) for p in _series(points, "wendland")]
    wl = [(p, q) for p, q in wl if q]
    if wl:
        s.append("Wendland C2 instead of the cubic spline: " + ", ".join(
            f"{p.label} {100 * p.extras['signed']:+.2f} % against {100 * q.extras['signed']:+.2f} % "
            f"at {p.cost['cpu_s'] / q.cost['cpu_s']:.2f}× the CPU time" for p, q in wl) + ".")
    for p in _series(points, "h_factor"):
        q = _at(points, "total", p.params["spacing"])
        if q:
            s.append(f"h = {p.params['h_factor']:g}Δx at {across(p.params)} across: "
                     f"{100 * p.extras['signed']:+.2f} % against {100 * q.extras['signed']:+.2f} % "
                     f"at h = 1.3Δx, {p.cost['cpu_s'] / q.cost['cpu_s']:.2f}× the CPU time.")
    dec = [p.extras["decay"] for p in points
           if p.series != "updated_full" and math.isfinite(p.extras["decay"])]
    if dec:
        s.append(f"The amplitude lost per period (alpha = 0.2) is {100 * min(dec):.2g} to "
                 f"{100 * max(dec):.2g} % for TLSPH (study_sph_viscosity varies alpha)")
        if up:
            s[-1] += ("; for the updated Lagrangian " + ", ".join(
                f"{p.label}: {100 * p.extras['decay']:.2g} %" for p in up)
                + " (docs/results.md: at 14 across the updated form's mode loses its energy "
                "into a particle-scale mode, the tensile instability of Eulerian kernels)")
        s[-1] += "."
    return " ".join(s)


STUDY = Study(
    name="sph_plate",
    title="SPH cantilever plate: resolution, kernel, h/Δx, formulation",
    scene="scenes/plate.lua",
    error_name="relative period error |T − T_EB|/T_EB",
    error_unit="1",
    reference=(f"the Euler–Bernoulli first-mode period of the clamped plate in plane strain, "
               f"T_EB = 2π/ω1, ω1 = (k1 L)² t/L² √(E′/(12 ρ0)), k1 L = 1.8751, E′ = E/(1 − ν²), "
               f"saitoh2010 E = 311.1 GPa, ν = 0.361, ρ0 = 1.61273 amu/Å³: T_EB = {T_EB:.2f} ps "
               "for L = 200 Å, t = 20 Å (scenes/plate.lua, docs/physics.md §11.2). T is the second "
               "zero crossing of the tip's y − y0 (tests/validation/plate_convergence.sh, "
               "docs/results.md \"Plate convergence\"); every run covers 1.35 T_EB. Extras: "
               "signed = T/T_EB − 1, period [ps], decay = amplitude lost per period, "
               "1 − (A(3T/4)/A(T/4))²."),
    tables=tables,
    error=error,
    extras=extras,
    extra_units={"signed": "1", "period": "ps", "decay": "1"},
    **CPU_COST,
    label=label,
    checks=checks,
    describe=describe,
    default={"spacing": 4.0, "kernel": "cubic_spline", "h_factor": 1.3, "formulation": "total"},
    tolerance=0.05,
    tolerance_note=("5 %: the coarse-plate bound of tests/test_tlsph.cpp is 10 % at 5 across and "
                    "docs/results.md's target is 3 % (reached at 14 across, +2.36 %, 169 s on 2 "
                    "threads, too dear for this study); 5 % is what a plate of 7-10 particles "
                    "across gives."),
    default_note=("the scene default (5 particles across, cubic spline, h = 1.3Δx, TLSPH; "
                  "+8.7 %) is the cheap setting for watching the plate move, not for its period: "
                  "it is outside the 5 % tolerance, and the error falls about as 1/N (N × error "
                  "in the text). For the period use the recommended resolution (`--set "
                  "spacing=... --set dt=...`, dt = 0.0025 spacing). Where the default is off the "
                  "front it is beaten at the same resolution by Wendland C2 or h = 1.2Δx, by "
                  "a few tenths of a percent, against an error of 8.7 %; their CPU times "
                  "differ from the cubic spline's by the load (docs/results.md, SPH block "
                  "benchmark: the two kernels cost the same per particle-step). The cubic spline "
                  "at 1.3Δx stays the default of all the SPH scenes: in study_sph_wave Wendland "
                  "C2 has the larger front-speed error, and for the updated-Lagrangian scenes "
                  "h = 1.2Δx puts the nearest neighbour at q = 0.83, further past the Swegle "
                  "limit 2/3 than 1.3Δx (q = 0.77; docs/results.md, tensile instability)."),
    assert_default=False,
    threads=1,
    quick_seconds=40.0,
)
