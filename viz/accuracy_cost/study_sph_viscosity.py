"""SPH artificial viscosity on the cantilever plate: the damping it adds against the cost.

scenes/plate.lua (as study_sph_plate.py: L = 200 Å, t = 20 Å, plane strain, saitoh2010 elastic,
1.35 Euler-Bernoulli periods), with the Monaghan artificial viscosity alpha varied (beta = 0).
The plate is elastic and nothing else dissipates, so the exact amplitude loss is zero; the error
is the fraction of the oscillation amplitude lost per period, 1 - (A2/A1)^2, from the tip's
first two turning points |y - y0| (T/4 and 3T/4: half a period apart, so squared). The period
error |T - T_EB|/T_EB (as study_sph_plate.py measures it) is an extra column: viscosity should
damp the mode, not change its period.

Series:
  total         TLSPH (the scene default formulation), 5 particles across (the scene default
                spacing 4 Å) in full mode; 4 across (spacing 5 Å) in quick mode
  updated_full  formulation=updated correction=full, 5 across (full mode only): the
                updated-Lagrangian form, where docs/results.md found that more viscosity changes
                the period (tensile instability)

Cost: CPU seconds (run.json cpu_seconds, one thread): see study_sph_plate.py. The viscosity is a
pair term that every step computes, whatever alpha is; the cost differences here are small.
"""
from common import CPU_COST, Study, monotone
from sph_reference import T_EB, plate_decay_per_period, plate_extrema, plate_period

PERIODS = 1.35
QUICK = dict(spacing=5.0, dt=0.0125, total=[0.2, 1.0], updated_full=[])
FULL = dict(spacing=4.0, dt=0.01, total=[0.0, 0.2, 1.0, 2.0], updated_full=[0.2, 1.0])


def tables(quick):
    c = QUICK if quick else FULL
    base = {"periods": PERIODS, "vtk_every": 0, "spacing": c["spacing"], "dt": c["dt"],
            "kernel": "cubic_spline", "h_factor": 1.3}
    out = [("total", dict(base, formulation="total"), ["alpha"], [[a] for a in c["total"]])]
    if c["updated_full"]:
        out.append(("updated_full", dict(base, formulation="updated", correction="full"),
                    ["alpha"], [[a] for a in c["updated_full"]]))
    return out


def error(row_dir, params):
    return plate_decay_per_period(row_dir)


def extras(row_dir, params):
    a = plate_extrema(row_dir)
    return {"period_error": abs(plate_period(row_dir) / T_EB - 1.0),
            "A1": a[0] if a else float("nan")}


def label(params):
    return f"α={params['alpha']:g}"


def _series(points, name):
    return sorted((p for p in points if p.series == name), key=lambda p: p.params["alpha"])


def _list(ps):
    return ", ".join(f"{p.label}: {100 * p.error:.3g} %" for p in ps)


def checks(points):
    out = []
    tot = _series(points, "total")
    out.append(("total: the amplitude lost per period grows strictly with alpha (" + _list(tot)
                + ")", len(tot) >= 2 and monotone([p.error for p in tot], strict=True)))
    if len(tot) >= 2:
        pe = [p.extras["period_error"] for p in tot]
        out.append(("total: alpha leaves the period alone: the period error changes by less "
                    "than 0.5 % of T_EB over the alpha range (" + ", ".join(
                        f"{p.label}: {100 * p.extras['period_error']:.2f} %" for p in tot) + ")",
                    max(pe) - min(pe) < 0.005))
    return out


def describe(points, study):
    s = []
    for name in ("total", "updated_full"):
        ps = _series(points, name)
        if not ps:
            continue
        s.append(f"{name}: amplitude lost per period " + _list(ps) + "; period error "
                 + ", ".join(f"{100 * p.extras['period_error']:.2f} %" for p in ps) + ".")
        if len(ps) >= 2 and ps[0].params["alpha"] == 0.0 and ps[-1].error > 0:
            s.append(f"Without viscosity the {name} plate still loses "
                     f"{100 * ps[0].error:.2g} % per period (energy going into other modes "
                     "and the sampling of the turning points, history every 20 steps).")
    return " ".join(s)


STUDY = Study(
    name="sph_viscosity",
    title="SPH artificial viscosity: damping of the plate",
    scene="scenes/plate.lua",
    error_name="amplitude lost per period (exact: 0, elastic plate)",
    error_unit="1",
    reference=("zero: the plate is elastic (saitoh2010, hardening none) and undriven, so its "
               "first-mode amplitude is constant. Measured as 1 − (A2/A1)² from the tip's first two "
               "turning points |y − y0| (T/4, 3T/4). Extras: period_error = |T − T_EB|/T_EB, "
               f"T_EB = {T_EB:.2f} ps (Euler–Bernoulli, as study_sph_plate; docs/results.md "
               "\"Plate convergence\"); A1 [Å], the first turning point. Quick mode: 4 particles "
               "across (spacing 5 Å); full: 5 across (the scene default 4 Å)."),
    tables=tables,
    error=error,
    extras=extras,
    extra_units={"period_error": "1", "A1": "Å"},
    **CPU_COST,
    label=label,
    checks=checks,
    describe=describe,
    default={"alpha": 0.2},
    recommend_series=["total"],
    recommend_note="the shipped plate runs TLSPH; the updated form is shown for its period.",
    tolerance=0.01,
    tolerance_note=("1 % of the amplitude per period: over the 10 periods of a long plate run "
                    "the amplitude stays within 10 % of its start."),
    default_note=("alpha = 0.2 is the plate scene's shipped value. On the TLSPH plate every "
                  "alpha measured keeps the damping within the tolerance and the CPU times differ "
                  "by noise, so which alpha is 'cheapest' is decided by the noise; alpha matters "
                  "for the updated-Lagrangian form (docs/results.md, Plate convergence: at 10 "
                  "across alpha = 0 gives > +24 %, alpha = 2 +5.6 %)."),
    assert_default=False,
    threads=1,
    quick_seconds=20.0,
)
