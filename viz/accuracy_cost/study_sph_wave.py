"""SPH compression wave: the front-speed error against the cost, by resolution, kernel and
formulation.

scenes/wave.lua: an elastic column (saitoh2010, updated-Lagrangian SPH, no correction, alpha
0.5), periodic in x and z (uniaxial strain), driven at its bottom by a piston at 0.1 Å/ps. The
front speed is measured as tests/test_sph.cpp measures it: the time at which each probe layer
(y = 50 and 150 Å above the piston, history probe_lo_y, probe_hi_y) first reaches half the
piston speed, linearly interpolated between history rows, and the distance between the two
layers, (floor(150/Δx) - floor(50/Δx)) Δx, divided by the time of flight. Reference: the
longitudinal (P-wave) speed c_L = sqrt((K + 4G/3)/rho0) = 140.07 Å/ps of the saitoh2010
constants (sph_reference.py). Error: |c - c_L|/c_L; the signed error is an extra column.

Series: cubic_spline and wendland_c2 (h = 1.3Δx, the scene's updated-Lagrangian form), and total
(the cubic spline with the total-Lagrangian form, TLSPH: `formulation = total`), at Δx = k × 2.5576 Å (the scene default
al.spacing = Ω0^(1/3)), k = 2 ... 0.5, with the column 4 particles wide in x and z and the
scene's dt = 1 fs (below the limit 0.3 h/c_L = 3.6 fs at the finest Δx here, 1.28 Å). Duration
1.4 ps, as the test (the front passes the upper probe near 1.1 ps).

Cost: CPU seconds (run.json cpu_seconds, one thread): see study_sph_plate.py.
"""
import math

from common import CPU_COST, Study, monotone, read_history
from sph_reference import C_L, SPACING

QUICK = [2.0, 1.0]
QUICK_WENDLAND = [2.0]
QUICK_TOTAL = [2.0, 1.0]
FULL_TOTAL = [2.0, 1.0, 0.5]
FULL = [2.0, 1.5, 1.0, 0.5]
FULL_WENDLAND = [2.0, 1.0]


def _spacing(k):
    return SPACING if k == 1.0 else k * SPACING


def tables(quick):
    ks = QUICK if quick else FULL
    kw = QUICK_WENDLAND if quick else FULL_WENDLAND
    kt = QUICK_TOTAL if quick else FULL_TOTAL
    base = {"duration": 1.4, "vtk_every": 0, "h_factor": 1.3, "formulation": "updated"}
    return [
        ("cubic_spline", dict(base, kernel="cubic_spline"), ["spacing"],
         [[_spacing(k)] for k in ks]),
        ("wendland_c2", dict(base, kernel="wendland_c2"), ["spacing"],
         [[_spacing(k)] for k in kw]),
        ("total", dict(base, kernel="cubic_spline", formulation="total"), ["spacing"],
         [[_spacing(k)] for k in kt]),
    ]


def front_speed(row_dir, params):
    h = read_history(row_dir)
    t = h["time"]
    half = 0.5 * float(params.get("piston", 0.1))

    def arrival(col):
        v = h[col]
        for k in range(1, len(v)):
            if v[k] >= half and v[k - 1] < half:
                return t[k - 1] + (t[k] - t[k - 1]) * (half - v[k - 1]) / (v[k] - v[k - 1])
        return float("nan")

    t1, t2 = arrival("probe_lo_y"), arrival("probe_hi_y")
    dx = float(params["spacing"])
    distance = (math.floor(150 / dx) - math.floor(50 / dx)) * dx
    return distance / (t2 - t1) if t2 > t1 else float("nan")


def error(row_dir, params):
    return abs(front_speed(row_dir, params) / C_L - 1.0)


def extras(row_dir, params):
    c = front_speed(row_dir, params)
    return {"speed": c, "signed": c / C_L - 1.0}


def label(params):
    return f"Δx={params['spacing']:.3g} Å"


def _series(points, name):
    return sorted((p for p in points if p.series == name), key=lambda p: -p.params["spacing"])


def _list(ps):
    return ", ".join(f"{p.label}: {p.extras['speed']:.1f} Å/ps ({100 * p.extras['signed']:+.2f} %)"
                     for p in ps)


def checks(points):
    out = []
    cs = _series(points, "cubic_spline")
    d = [p for p in cs if math.isclose(p.params["spacing"], SPACING)]
    if d:
        out.append((f"cubic spline at the scene default Δx = {SPACING:.4f} Å: front speed within "
                    f"3 % of c_L = {C_L:.2f} Å/ps, the bound of tests/test_sph.cpp "
                    f"({d[0].extras['speed']:.2f} Å/ps)", d[0].error < 0.03))
    for name in ("cubic_spline", "wendland_c2", "total"):
        ps = _series(points, name)
        if len(ps) >= 2:
            out.append((f"{name}: the error falls strictly as Δx falls (" + _list(ps) + ")",
                        monotone([p.error for p in ps], strict=True, increasing=False)))
    wl = [(p, q) for p in _series(points, "wendland_c2") for q in cs
          if math.isclose(p.params["spacing"], q.params["spacing"])]
    if wl:
        out.append(("the cubic spline's front is the more accurate at every Δx both kernels ran ("
                    + ", ".join(f"{q.label}: {100 * q.error:.2f} % against {100 * p.error:.2f} %"
                                for p, q in wl) + " Wendland C2)",
                    all(q.error < p.error for p, q in wl)))
    tl = [(p, q) for p in _series(points, "total") for q in cs
          if math.isclose(p.params["spacing"], q.params["spacing"])]
    if tl:
        out.append(("TLSPH's front is the more accurate at every Δx both forms ran ("
                    + ", ".join(f"{q.label}: {100 * p.error:.2f} % against {100 * q.error:.2f} %"
                                for p, q in tl) + " updated)",
                    all(p.error < q.error for p, q in tl)))
    if len(cs) >= 2:
        out.append(("cubic_spline: the cost grows as Δx falls (" + ", ".join(
            f"{p.label}: {p.cost['cpu_s']:.2f} s" for p in cs) + " CPU)",
            all(a.cost["cpu_s"] < b.cost["cpu_s"] for a, b in zip(cs, cs[1:]))))
    return out


def describe(points, study):
    s = []
    for name in ("cubic_spline", "wendland_c2", "total"):
        ps = _series(points, name)
        if ps:
            s.append(f"{name}: " + _list(ps) + ".")
    slow = [p for p in points if p.extras["signed"] < 0]
    if slow:
        s.append(f"{len(slow)} of {len(points)} fronts are slower than c_L = {C_L:.2f} Å/ps.")
    return " ".join(s)


STUDY = Study(
    name="sph_wave",
    title="SPH compression wave: resolution, kernel and formulation",
    scene="scenes/wave.lua",
    error_name="relative front-speed error |c − c_L|/c_L",
    error_unit="1",
    reference=(f"the longitudinal wave speed c_L = √((K + 4G/3)/ρ0) = {C_L:.2f} Å/ps of saitoh2010 "
               "(E = 311.1 GPa, ν = 0.361, ρ0 = 1.61273 amu/Å³; docs/physics.md §11.1). The front "
               "speed c is the distance between the two probe layers over the time between their "
               "reaching half the piston speed, as tests/test_sph.cpp measures it "
               "(docs/results.md \"SPH scenes\": 138.5 Å/ps, −1.1 %). Extras: speed [Å/ps], "
               "signed = c/c_L − 1."),
    tables=tables,
    error=error,
    extras=extras,
    extra_units={"speed": "Å/ps", "signed": "1"},
    **CPU_COST,
    label=label,
    checks=checks,
    describe=describe,
    default={"spacing": SPACING, "kernel": "cubic_spline", "h_factor": 1.3,
             "formulation": "updated"},
    tolerance=0.02,
    tolerance_note=("2 %: inside the 3 % that tests/test_sph.cpp asserts, with room for the "
                    "timing of a front that is smeared over a few particles."),
    default_note=("the default spacing is the atomic one, Ω0^(1/3) = 2.5576 Å (an SPH particle "
                  "has the volume of an atom, as the MD–SPH scenes set it up); the wave scene is a "
                  "check of the solid against c_L, not a production setting, and a coarser column "
                  "that still meets the tolerance is cheaper. formulation = updated stays the "
                  "scene's default because the column is the check of the updated-Lagrangian "
                  "engines (SPHStress, SPHForce) that the paper's scenes run (tests/test_sph.cpp); "
                  "the series total shows TLSPH's front on the same columns."),
    assert_default=False,
    threads=1,
    quick_seconds=10.0,
)
