"""Rotation: the angular-momentum drift of the free SPH cylinder against the wall time.

scenes/rotating_cylinder.lua with mode = free: an elastic Al cylinder (periodic along z, plane
strain) starts in rigid rotation and nothing drives it, so its angular momentum L_z is constant
exactly. Six schemes, as tests/validation/free_cylinder_drift.sh runs them (and docs/results.md,
"Free cylinder: the angular-momentum drift table"):

    plain      formulation=updated correction=none     torque=none   (plain SPH)
    std        formulation=updated correction=gradient torque=none   (corrected L, no fix)
    T1         formulation=updated correction=gradient torque=scale  (pairwise torque scaling)
    T2         formulation=updated correction=gradient torque=gauss  (Gaussian torque fix)
    corrected  formulation=updated correction=full     torque=none   (the scene default)
    total      formulation=total                       torque=none   (TLSPH)

The error is the script's: max over the history rows (200 per revolution) of
|L_z(t) - L_z(0)| / |L_z(0)|. history.csv writes L_z with 10 significant digits, which resolve a
relative change of 1e-10 to 1e-9 depending on L_z(0)'s leading digits; a drift below 1e-9 is
plotted at 1e-9 (FLOOR, an upper bound, the same for every size so that the sizes compare)
and the drift at full precision, from the VTU frames (float64 positions, velocities and masses,
L_z = sum m (x v_y - y v_x), 16 frames per revolution), is the column lz_drift_vtu (round-off,
~1e-15, for the schemes that conserve L_zby construction).

Extras: vm_end, the mean von Mises stress of the last VTU frame (GPa; at the end of the run up
to less than 1/16 revolution); vm_centrifugal, the mean von Mises stress of the exact elastic
equilibrium of a rotating solid cylinder in plane strain at the same particles (the physical
level: sigma_r = (3-2nu)/(8(1-nu)) rho w^2 (R^2 - r^2), sigma_t = rho w^2/(8(1-nu))
((3-2nu) R^2 - (1+2nu) r^2), sigma_z = nu (sigma_r + sigma_t), the long rotating cylinder of
Timoshenko & Goodier, Theory of Elasticity (rotating disks); it satisfies d sigma_r/dr +
(sigma_r - sigma_t)/r + rho w^2 r = 0 and sigma_r(R) = 0; the run starts stress-free, so the
stress oscillates about that level, damped by the artificial viscosity); spin_end, L_z/I at the end
over its start (a body that contracts at constant L_z spins up, docs/results.md).

Sizes: quick, the coarse cylinder of tests/test_rotation.cpp and free_cylinder_drift.sh (R =
16 Å, spacing 4 Å, omega R = 0.05 c_s, dt = 0.01 ps, 104 particles) for one revolution (30.8
ps; the plain run still finishes); full, that cylinder and one of R = 32 Å (R/dx = 8, 416
particles, same rim speed: period 61.6 ps) for two revolutions. The table of docs/results.md
(R = 50 Å, 982 particles, omega R = 0.015 c_s, two revolutions of 321 ps, 64 k steps) would
take ~3 minutes of CPU time per scheme (2.8 us per particle-step, measured for corrected at
R = 32 Å) and ~6x that in wall time at this machine's load: too long for the full mode's
~15 minutes.

The recommendation is taken from corrected and total only: T1 and T2 conserve L_z as exactly,
but the paper's pair force they correct carries more stress than corrected (checked at every
size), and T1's grows to many times the centrifugal level in the full mode (checked: R = 32 Å,
0.33 GPa at 123 ps against 0.028 GPa for corrected, measured 2026-12-16). T2 and std were
expected to grow as well (docs/results.md: 0.68 and 0.63 GPa at R = 50 Å after 641 ps), but
at R = 32 Å they have only begun to rise at 123 ps (1.09x corrected): that ordering does not
hold in runs this short and is not asserted (their ratios are reported).

Measured 2026-12-16, full mode (one core, load 8-11 on two cores): every scheme's L_z check
holds; plain drifts 1.73 (R = 16 Å) and 1.83 (R = 32 Å), the spin reversing; std 2.4e-5 and
2.2e-5; T1, T2, corrected, total 4e-16 to 1.6e-15 at full precision. TLSPH is the cheapest
of the conserving schemes (0.55-0.6x the CPU time of corrected).
"""
import math

from common import Study, default_cost, param_value, read_history, read_vtu, run_record, vtu_series

SCHEMES = [  # series, formulation, correction, torque
    ("plain", "updated", "none", "none"),
    ("std", "updated", "gradient", "none"),
    ("T1", "updated", "gradient", "scale"),
    ("T2", "updated", "gradient", "gauss"),
    ("corrected", "updated", "full", "none"),
    ("total", "total", "full", "none"),
]
CONSERVING = ["T1", "T2", "corrected", "total"]
QUICK = dict(radii=[16.0], revolutions=1.0)
FULL = dict(radii=[16.0, 32.0], revolutions=2.0)
COMMON = dict(mode="free", spacing=4.0, dt=0.01, rim_ratio=0.05, elastic=True)
GPA_PER_AMU_A_PS2 = 1.0364269e-4 * 160.21766  # amu/(Å ps²) -> eV/Å³ -> GPa
NU = {"saitoh2010": 0.361, "lj_consistent": 0.363}  # engine/material/presets.hpp
TOL = 1e-8  # the bound tests/test_rotation.cpp asserts
LATE_PS = 100.0  # T1's spurious stress shows from here on at R = 32 Å (checks)
FLOOR = 1e-9  # the history's 10 digits resolve 1e-10 to 1e-9 relative (error)


def tables(quick):
    c = QUICK if quick else FULL
    out = []
    for series, form, corr, torque in SCHEMES:
        fixed = dict(COMMON, formulation=form, correction=corr, torque=torque,
                     revolutions=c["revolutions"])
        out.append((series, fixed, ["radius"], [[r] for r in c["radii"]]))
    return out


def _lz(row_dir):
    h = read_history(row_dir)
    return h["time"], h["Lz"]


def csv_resolution(lz0):
    """One unit of the 10th significant digit of |L_z(0)| relative to it (history.csv writes
    10 significant digits)."""
    a = abs(lz0)
    return 10.0 ** (math.floor(math.log10(a)) - 9) / a


def drift_csv(row_dir):
    _, lz = _lz(row_dir)
    return max(abs(v - lz[0]) for v in lz) / abs(lz[0])


def error(row_dir, params):
    return max(drift_csv(row_dir), FLOOR)


def _frame_lz(v):
    import numpy as np
    x, u, m = v["points"], v["velocity"], v["mass"]
    lz = float(np.sum(m * (x[:, 0] * u[:, 1] - x[:, 1] * u[:, 0])))
    inertia = float(np.sum(m * (x[:, 0] ** 2 + x[:, 1] ** 2)))
    return lz, inertia


def _centrifugal_vm(v, rho, omega, radius, nu):
    """Mean von Mises (GPa) of the exact plane-strain centrifugal field at the frame's particles
    (rho: the initial density, amu/Å³; omega: the initial spin, rad/ps)."""
    import numpy as np
    x = v["points"]
    r2 = x[:, 0] ** 2 + x[:, 1] ** 2
    k = rho * omega ** 2 * GPA_PER_AMU_A_PS2
    R2 = radius ** 2
    sr = (3 - 2 * nu) / (8 * (1 - nu)) * k * (R2 - r2)
    st = k / (8 * (1 - nu)) * ((3 - 2 * nu) * R2 - (1 + 2 * nu) * r2)
    sz = nu * (sr + st)
    vm = np.sqrt(0.5 * ((sr - st) ** 2 + (st - sz) ** 2 + (sz - sr) ** 2))
    return float(np.mean(vm))


def extras(row_dir, params):
    frames = vtu_series(row_dir)
    first = read_vtu(frames[0][1])
    lz0, i0 = _frame_lz(first)
    worst, last, t_last = 0.0, first, frames[0][0]
    for t, p in frames[1:]:
        v = read_vtu(p)
        lz, _ = _frame_lz(v)
        worst = max(worst, abs(lz - lz0) / abs(lz0))
        last, t_last = v, t
    lz1, i1 = _frame_lz(last)
    omega0 = lz0 / i0
    nu = NU.get(str(param_value(row_dir, "material")), float("nan"))
    h = read_history(row_dir)
    return {
        "lz_drift_vtu": worst,
        "lz_drift_csv": drift_csv(row_dir),
        "vm_end": float(last["von_mises"].mean()),
        "vm_centrifugal": _centrifugal_vm(last, float(first["density"].mean()), omega0, float(params["radius"]), nu),
        "spin_end": (lz1 / i1) / omega0,
        "lz_min": min(h["Lz"]) / h["Lz"][0],
        "t_last_vtu": t_last,
        "t_end": h["time"][-1],
        "cpu_s": float(run_record(row_dir)["cpu_seconds"]),
    }


def cost(row_dir):
    return default_cost(row_dir)


def label(params):
    return f"R={params['radius']:g} Å"


def _pts(points, series):
    return sorted((p for p in points if p.series == series), key=lambda p: p.params["radius"])


def _fmt(x):
    return f"{x:.2g}"


def _same(series_pts, p):
    """The point of series_pts at p's radius, or None."""
    return next((q for q in series_pts if q.params["radius"] == p.params["radius"]), None)


def checks(points):
    out = []
    cons = [p for p in points if p.series in CONSERVING]
    out.append((f"T1, T2, corrected and total conserve L_z to {TOL:g}: history drift "
                + ", ".join(f"{p.series} {p.label}: {_fmt(p.extras['lz_drift_csv'])}" for p in cons)
                + "; full precision (VTU) "
                + ", ".join(f"{_fmt(p.extras['lz_drift_vtu'])}" for p in cons),
                len(cons) == len(CONSERVING) * len(_pts(points, "corrected")) and bool(cons)
                and all(p.extras["lz_drift_csv"] < TOL and p.extras["lz_drift_vtu"] < TOL
                        for p in cons)))
    pl = _pts(points, "plain")
    out.append(("plain SPH does not conserve L_z: drift > 1e-3 ("
                + ", ".join(f"{p.label}: {_fmt(p.error)}" for p in pl) + ")",
                bool(pl) and all(p.error > 1e-3 for p in pl)))
    sd = _pts(points, "std")
    out.append(("std (corrected velocity gradient, no fix) drifts: more than the history "
                f"precision and {TOL:g}, less than plain at the same size ("
                + ", ".join(f"{p.label}: {_fmt(p.error)}" for p in sd) + ")",
                bool(sd) and len(sd) == len(pl) and all(
                    s.error > TOL and s.extras["lz_drift_csv"] > 10 * csv_resolution(
                        _lz(s.row_dir)[1][0]) and s.error < q.error for s, q in zip(sd, pl))))
    # The history and VTU measurements agree where the drift is resolved.
    res = [p for p in points if p.series in ("plain", "std")]
    out.append(("where the drift is resolved (plain, std) the full-precision VTU drift (16 "
                "frames/rev) is within a factor 2 of the history drift (200 rows/rev)",
                bool(res) and all(0.5 * p.extras["lz_drift_csv"] <= p.extras["lz_drift_vtu"]
                                  <= 1.0001 * p.extras["lz_drift_csv"] for p in res)))
    co, to = _pts(points, "corrected"), _pts(points, "total")
    phys = co + to
    out.append(("corrected and total keep the physical stress: mean von Mises at the end "
                "within a factor 3 of the centrifugal equilibrium ("
                + ", ".join(f"{p.series} {p.label}: {_fmt(p.extras['vm_end'])} / "
                            f"{_fmt(p.extras['vm_centrifugal'])} GPa" for p in phys) + ")",
                bool(phys) and all(p.extras["vm_end"] < 3 * p.extras["vm_centrifugal"]
                                   for p in phys)))
    # The schemes with the paper's pair force (std, T1, T2) carry more stress than corrected at
    # every size and time measured (2026-12-16: 1.09x to 1.13x where it has not grown).
    pf = [p for n in ("std", "T1", "T2") for p in _pts(points, n)]
    out.append(("std, T1 and T2 (the paper's pair force) end with a higher mean von Mises than "
                "corrected at the same size ("
                + ", ".join(f"{p.series} {p.label}: "
                            f"{p.extras['vm_end'] / _same(co, p).extras['vm_end']:.3g}x"
                            for p in pf if _same(co, p)) + ")",
                bool(pf) and all(_same(co, p) is not None and
                                 p.extras["vm_end"] > _same(co, p).extras["vm_end"] for p in pf)))
    # T1's spurious stress grows late and at the larger size only (measured 2026-12-16, R = 32
    # Å: flat at the centrifugal level up to ~60 ps, then ~5 MPa/ps to 0.33 GPa at 123 ps;
    # R = 16 Å: flat for 61 ps): asserted on the largest cylinder of the table when its run
    # reaches LATE_PS (full mode), not in quick mode. T2 and std were expected to grow as well
    # (docs/results.md, R = 50 Å after 641 ps: 0.68 and 0.63 GPa, 25x the centrifugal stress),
    # but at R = 32 Å they have only begun to rise at 123 ps (1.09x corrected): not asserted,
    # their ratio is in the check above and in the text.
    big = max((p.params["radius"] for p in points), default=None)
    t1 = [p for p in _pts(points, "T1") if p.params["radius"] == big]
    cb = [c for c in co if c.params["radius"] == big]
    if t1 and cb and t1[0].extras["t_end"] >= LATE_PS:
        out.append((f"T1 conserves L_z but not the stress: at R = {big:g} Å after "
                    f"{t1[0].extras['t_end']:.3g} ps its mean von Mises ({t1[0].extras['vm_end']:.2g} "
                    f"GPa) is more than 3x that of corrected ({cb[0].extras['vm_end']:.2g} GPa)",
                    t1[0].extras["vm_end"] > 3 * cb[0].extras["vm_end"]))
    return out


def describe(points, study):
    s = []
    order = [x[0] for x in SCHEMES]
    radii = sorted({p.params["radius"] for p in points})
    for r in radii:
        at = {p.series: p for p in points if p.params["radius"] == r}
        if not at:
            continue
        any_p = next(iter(at.values()))
        parts = []
        for name in order:
            p = at.get(name)
            if p is None:
                continue
            d = p.extras["lz_drift_csv"]
            dtxt = (f"{_fmt(d)}" if d > FLOOR
                    else f"< {FLOOR:g} in the history ({_fmt(p.extras['lz_drift_vtu'])} at full "
                         "precision)")
            parts.append(f"{name} {dtxt}, {_fmt(p.extras['vm_end'])} GPa, "
                         f"{p.wall_s:.3g} s")
        s.append(f"At R = {r:g} Å ({int(run_record(any_p.row_dir)['particles'])} particles, "
                 f"{any_p.extras['t_end']:.3g} ps) the L_z drift, mean von Mises at the end and "
                 "wall time are: " + "; ".join(parts) + ". The centrifugal (physical) level is "
                 f"{_fmt(any_p.extras['vm_centrifugal'])} GPa.")
        c, pl = at.get("corrected"), at.get("plain")
        if c and pl:
            s.append(f"Plain SPH's L_z drifts by {_fmt(pl.extras['lz_drift_csv'])} of its "
                     f"initial value (its lowest L_z is {pl.extras['lz_min']:.3g} L_z0"
                     + (": the spin reverses" if pl.extras["lz_min"] < 0 else "")
                     + f"; spin at the end {pl.extras['spin_end']:.3g} of the initial) and it "
                     f"carries {pl.extras['vm_end'] / c.extras['vm_centrifugal']:.0f}x the "
                     "centrifugal stress.")
        sd = at.get("std")
        if sd:
            s.append(f"std drifts by {_fmt(sd.extras['lz_drift_csv'])} (spin at the end "
                     f"{sd.extras['spin_end']:.4g}) with {sd.extras['vm_end'] / sd.extras['vm_centrifugal']:.1f}x "
                     "the centrifugal stress: the corrected velocity gradient removes plain SPH's "
                     "spurious strain rate, but its pair force still is not angular-momentum "
                     "conserving.")
        fx = [at[n] for n in ("T1", "T2") if n in at]
        if fx and c:
            s.append("T1/T2 bring the drift to "
                     + ", ".join(f"{_fmt(p.extras['lz_drift_vtu'])}" for p in fx)
                     + " (full precision) at "
                     + ", ".join(f"{p.wall_s / c.wall_s:.2f}x" for p in fx)
                     + " the wall time of corrected, with "
                     + ", ".join(f"{p.extras['vm_end'] / p.extras['vm_centrifugal']:.1f}x" for p in fx)
                     + " the centrifugal stress (corrected: "
                     f"{c.extras['vm_end'] / c.extras['vm_centrifugal']:.2f}x).")
        t = at.get("total")
        if t and c:
            s.append(f"TLSPH costs {t.wall_s / c.wall_s:.2f}x the wall time of corrected "
                     f"({t.extras['cpu_s'] / c.extras['cpu_s']:.2f}x its CPU time), with "
                     f"{t.extras['vm_end'] / t.extras['vm_centrifugal']:.2f}x the centrifugal "
                     f"stress and spin at the end {t.extras['spin_end']:.5g} "
                     f"(corrected {c.extras['spin_end']:.5g}: the updated-Lagrangian body "
                     "contracts slowly at constant L_z).")
    cons = [p for p in points if p.series in CONSERVING]
    if cons:
        cw = min(cons, key=lambda p: p.wall_s)
        cc = min(cons, key=lambda p: p.extras["cpu_s"])
        s.append("The four L_z-conserving schemes share the plotted error (the 1e-9 floor of the history "
                 "precision), so among them the front is decided by the cost alone: the "
                 f"cheapest is {cw.series} {cw.label} by wall time and {cc.series} {cc.label} by "
                 "CPU time.")
    w = sum(p.wall_s for p in points)
    cpu = sum(p.extras["cpu_s"] for p in points)
    if cpu > 0:
        s.append(f"The runs took {w:.3g} s of wall time for {cpu:.3g} s of CPU time ({w / cpu:.1f}x"
                 + (": the machine was shared, the load average of each batch is in points.csv"
                    "), so wall-time differences of a few tens of per cent between one-point "
                    "series are within the noise; the cpu_s column is the steadier cost measure."
                    if w / cpu > 1.5 else ")."))
    return " ".join(s)


STUDY = Study(
    name="rotation",
    title="Rotation: angular momentum of the free SPH cylinder",
    scene="scenes/rotating_cylinder.lua",
    error_name="angular-momentum drift max|ΔL_z|/|L_z0|",
    error_unit="1",
    reference=("exact answer 0: nothing acts on the free cylinder, so L_z is constant. The error "
               "is max over the history rows (200 per revolution) of |L_z(t) - L_z(0)|/|L_z(0)| "
               "from history.csv, as tests/validation/free_cylinder_drift.sh measures it; its "
               "10 digits resolve 1e-10 to 1e-9 relative, so a drift below 1e-9 is plotted at "
               "1e-9 (an upper bound) and lz_drift_vtu gives it at full precision from the VTU "
               "frames. The physical stress level vm_centrifugal is the mean von Mises of the "
               "exact plane-strain elastic field of a long rotating solid cylinder (Timoshenko & "
               "Goodier, Theory of Elasticity) at the particles of the last frame. Elastic saitoh2010 Al, spacing "
               "4 Å, omega R = 0.05 c_s, dt = 0.01 ps; quick: R = 16 Å, 1 revolution; full: R = "
               "16 and 32 Å, 2 revolutions."),
    tables=tables,
    error=error,
    extras=extras,
    extra_units={"lz_drift_vtu": "1", "lz_drift_csv": "1", "vm_end": "GPa",
                 "vm_centrifugal": "GPa", "spin_end": "1", "lz_min": "L_z0", "t_last_vtu": "ps",
                 "t_end": "ps", "cpu_s": "s"},
    cost=cost,
    label=label,
    checks=checks,
    describe=describe,
    default={"formulation": "updated", "correction": "full", "torque": "none"},
    recommend_series=["corrected", "total"],
    recommend_note=("T1 and T2 conserve L_z as exactly as corrected and total, but they keep "
                    "the paper's pair force, whose stress is above corrected's (checked) and, for "
                    "T1, grows to many times the centrifugal level in the full mode (checked at "
                    "R = 32 Å after 123 ps; at R = 16 Å it stays flat for 61 ps, so quick mode "
                    "does not show it; T2 and std grow later: docs/results.md, 25x at R = 50 Å "
                    "after 641 ps); plain and std do not conserve L_z. A tolerance on L_z alone "
                    "cannot tell those apart, so the recommendation is taken from the two "
                    "schemes that get both."),
    tolerance=TOL,
    tolerance_note=("1e-8 is the bound tests/test_rotation.cpp asserts for the schemes that "
                    "conserve L_z by construction (they reach round-off, ~1e-15); any "
                    "discretisation drift is orders of magnitude above it."),
    default_note=("the scene default, corrected (formulation = updated, correction = full, "
                  "torque = none), conserves L_z to round-off and keeps the centrifugal stress "
                  "level; TLSPH (formulation = total) does both as well, so their plotted errors "
                  "tie at the history precision and the cheaper of the two is recommended. "
                  "TLSPH is one engine that evaluates its kernels once, over a pair list fixed "
                  "at setup (docs/physics.md §2.7), where corrected runs SPHDensity, SPHStress "
                  "and SPHForce every step. corrected stays the default because that fixed pair "
                  "list suits only solids that stay coherent (§2.7), and the scene's driven mode "
                  "and the paper's comparison (plain SPH against its fixes) are updated-"
                  "Lagrangian; for a free elastic spin like this one, --set formulation=total "
                  "is the cheaper choice at the same accuracy."),
    assert_default=False,
    threads=1,
    quick_seconds=50.0,
)
