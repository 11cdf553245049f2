"""MD time step: NVE energy conservation of the LJ aluminium crystal against the wall time.

scenes/lj_crystal.lua (periodic fcc Al, Lennard-Jones, velocity Verlet, NVE), run for the same
simulated time at dt = 0.5 ... 8 fs, with the LJ energy shifted to zero at the cutoff (the
scene's default) and without the shift (plain truncation: the energy jumps whenever a pair
crosses the cutoff). The error is the fluctuation of the total energy (population standard
deviation of history total[eV] over the run, per atom; tests/test_nve.cpp measures the same);
the drift (least-squares slope of total/N against time) is a second column, not plotted. The
exact answer is zero: NVE conserves the energy. Cost: wall seconds per simulated ps.

History rows are taken at the same simulated times for every dt (every `sample_fs` fs), so the
fluctuations of the different time steps are sampled alike.

Temperature: 300 K initial (the crystal settles near 150 K as the kinetic energy shares itself
with the potential). At the scene's 20 K, and up to 50 K, no pair of the crystal crosses the
cutoff in 10 ps (the fifth neighbour shell, at 6.42 Å, sits 0.13 Å inside rc = 6.55 Å; the sixth
is at 7.03 Å): the unshifted runs
then give the shifted numbers to 9 digits and the shift would not be studied at all (measured
2026-12-16: 864 atoms, 10 ps, dt = 1 fs, 30 K and 50 K, fluctuation equal to 1e-9 relative).
At 300 K pairs cross rc all the time and the plain truncation shows its energy jumps.

The unshifted fluctuation has a floor set by those jumps, not by dt: at dt <= 1 fs it is flat
(full mode 2026-12-16: 7.18e-5 at 0.5 fs, 7.19e-5 at 1 fs), so its check allows a 5 % fall
between neighbouring steps instead of asserting strict growth.
"""
import math

from common import Study, default_cost, monotone, param_value, read_history, run_record, slope, stddev

QUICK = dict(cells=4, ps=2.0, dts_fs=[1.0, 2.0, 4.0], sample_fs=4.0)
FULL = dict(cells=6, ps=10.0, dts_fs=[0.5, 1.0, 2.0, 4.0, 8.0], sample_fs=8.0)
TEMPERATURE = 300.0  # K, initial: at 20-50 K no pair crosses the cutoff (see the docstring)


def tables(quick):
    c = QUICK if quick else FULL
    rows = []
    for dt_fs in c["dts_fs"]:
        steps = int(round(c["ps"] * 1000.0 / dt_fs))
        every = max(1, int(round(c["sample_fs"] / dt_fs)))
        rows.append([dt_fs * 1e-3, steps, every])
    out = []
    for series, shift in (("shifted", True), ("unshifted", False)):
        fixed = {"cells": c["cells"], "temperature": TEMPERATURE, "shift": shift,
                 "vtk_every": 0}
        out.append((series, fixed, ["dt", "steps", "history_every"], rows))
    return out


def _energy_per_atom(row_dir):
    h = read_history(row_dir)
    n = int(run_record(row_dir)["particles"])
    return h["time"], [e / n for e in h["total"]]


def error(row_dir, params):
    _, e = _energy_per_atom(row_dir)
    return stddev(e)


def extras(row_dir, params):
    t, e = _energy_per_atom(row_dir)
    return {"drift": slope(t, e)}


def cost(row_dir):
    c = default_cost(row_dir)
    rec = run_record(row_dir)
    dt = float(param_value(row_dir, "dt"))
    sim_ps = dt * int(rec["steps_run"])
    c["simulated_ps"] = sim_ps
    c["wall_s_per_ps"] = c["wall_s"] / sim_ps
    return c


def label(params):
    return f"{params['dt'] * 1e3:g} fs"


def _series(points, name):
    return sorted((p for p in points if p.series == name), key=lambda p: p.params["dt"])


def _at(points, series, dt_fs):
    for p in points:
        if p.series == series and math.isclose(p.params["dt"], dt_fs * 1e-3, rel_tol=1e-9):
            return p
    return None


def _kinetic(row_dir):
    return read_history(row_dir)["kinetic"]


def checks(points):
    out = []
    sh, un = _series(points, "shifted"), _series(points, "unshifted")
    out.append(("shifted: the fluctuation grows strictly with dt ("
                + ", ".join(f"{p.label}: {p.error:.3g}" for p in sh) + " eV/atom)",
                len(sh) >= 2 and monotone([p.error for p in sh], strict=True)))
    out.append(("unshifted: the fluctuation does not fall (by more than 5 %, the floor of the "
                "cutoff jumps) as dt grows ("
                + ", ".join(f"{p.label}: {p.error:.3g}" for p in un) + " eV/atom)",
                len(un) >= 2 and all(b.error >= 0.95 * a.error for a, b in zip(un, un[1:]))))
    out.append(("unshifted: the fluctuation at the largest dt exceeds that at the smallest",
                len(un) >= 2 and un[-1].error > un[0].error))
    a, b = _at(points, "shifted", 1.0), _at(points, "shifted", 2.0)
    r = b.error / a.error if a and b and a.error > 0 else float("nan")
    out.append((f"shifted: fluctuation ratio dt = 2 fs / 1 fs is {r:.2f}, between 3 and 5 "
                "(second-order integrator: 4)", 3.0 <= r <= 5.0))
    a, b = _at(points, "shifted", 1.0), _at(points, "unshifted", 1.0)
    out.append(("at dt = 1 fs the unshifted energy fluctuates more than the shifted one "
                f"({b.error:.3g} against {a.error:.3g} eV/atom)" if a and b else
                "at dt = 1 fs both series have a point", bool(a and b and b.error > a.error)))
    pairs = [(a, b) for a in sh for b in un if math.isclose(a.params["dt"], b.params["dt"])]
    out.append(("shifted and unshifted runs follow the same trajectory (kinetic energy equal to "
                f"the bit at every step, {len(pairs)} dt values): the shift changes the energy only",
                bool(pairs) and all(_kinetic(a.row_dir) == _kinetic(b.row_dir) for a, b in pairs)))
    if sh:
        lo, hi = sh[0], sh[-1]
        out.append((f"shifted: the largest dt ({hi.label}) costs less per simulated ps than the "
                    f"smallest ({lo.label}): {hi.cost['wall_s_per_ps']:.3g} against "
                    f"{lo.cost['wall_s_per_ps']:.3g} s/ps",
                    hi.cost["wall_s_per_ps"] < lo.cost["wall_s_per_ps"]))
    return out


def describe(points, study):
    sh, un = _series(points, "shifted"), _series(points, "unshifted")
    s = []
    ratios = [(b.error / a.error, b.params["dt"] / a.params["dt"]) for a, b in zip(sh, sh[1:])
              if a.error > 0]
    if ratios:
        orders = [math.log(r) / math.log(f) for r, f in ratios]
        s.append("Shifted series: each doubling of dt multiplies the fluctuation by "
                 + ", ".join(f"{r:.2f}" for r, _ in ratios)
                 + f" (order {min(orders):.2f} to {max(orders):.2f} in dt; velocity Verlet: 2).")
    pairs = [(a, b) for a in sh for b in un if math.isclose(a.params["dt"], b.params["dt"])]
    if pairs:
        same = all(_kinetic(a.row_dir) == _kinetic(b.row_dir) for a, b in pairs)
        s.append("Without the shift the fluctuation is "
                 + ", ".join(f"{b.error / a.error:.3g}×" for a, b in pairs)
                 + " that of the shifted energy at the same dt ("
                 + ", ".join(a.label for a, _ in pairs) + ").")
        s.append(("The dynamics are the same: the kinetic energy of the two series agrees to the "
                  "bit at every dt (the shift changes the energy, not the forces). "
                  if same else "The kinetic energies of the two series differ (they should "
                  "not: the shift changes the energy only). ")
                 + "The unshifted total is not the energy these truncated forces conserve: it "
                 "jumps by the pair energy at the cutoff each time a pair crosses it, a floor "
                 "that does not shrink with dt and hides the integration error where the ratio "
                 "is large. Plain truncation saves no time and changes no trajectory; it only makes the "
                 "energy a worse measure of the integration error.")
        diffs = [abs(a.cost["wall_s_per_ps"] / b.cost["wall_s_per_ps"] - 1) for a, b in pairs]
        s.append("Since the two series do the same work, their wall times at equal dt differ by "
                 "the timing noise alone: "
                 + ", ".join(f"{100 * d:.0f} %" for d in diffs)
                 + f" ({', '.join(a.label for a, _ in pairs)}) in this invocation; a cost "
                 "difference of that size between two points decides nothing.")
    if sh:
        d = max(sh, key=lambda p: abs(p.extras["drift"]))
        s.append(f"The largest drift of the shifted series is {d.extras['drift']:.2g} eV/atom/ps "
                 f"({d.label})")
        if un:
            du = max(un, key=lambda p: abs(p.extras["drift"]))
            s[-1] += f"; unshifted {du.extras['drift']:.2g} eV/atom/ps ({du.label})"
        s[-1] += ". The plotted error is the fluctuation, not the drift."
        c0, c1 = sh[0], sh[-1]
        s.append(f"The cost falls from {c0.cost['wall_s_per_ps']:.3g} s/ps at {c0.label} to "
                 f"{c1.cost['wall_s_per_ps']:.3g} s/ps at {c1.label} "
                 f"({c0.cost['wall_s_per_ps'] / c1.cost['wall_s_per_ps']:.1f}× for a "
                 f"{c1.params['dt'] / c0.params['dt']:.0f}× larger step; the rest is setup, "
                 "neighbour-list rebuilds and output).")
    return " ".join(s)


STUDY = Study(
    name="md_dt",
    title="MD time step (LJ crystal, NVE)",
    scene="scenes/lj_crystal.lua",
    error_name="NVE total-energy fluctuation",
    error_unit="eV/atom",
    reference=("exact answer 0 (NVE conserves the total energy); the error is the standard "
               "deviation of history total[eV] over the run divided by the atom count, as "
               "tests/test_nve.cpp measures it (docs/results.md, NVE energy conservation). "
               f"Periodic fcc Al at {TEMPERATURE:g} K initial temperature (at 20-50 K no pair "
               "crosses the cutoff and the shift changes nothing: study_md_dt.py); quick: "
               f"{QUICK['cells']}³ cells ({4 * QUICK['cells'] ** 3} atoms), {QUICK['ps']:g} ps; "
               f"full: {FULL['cells']}³ cells ({4 * FULL['cells'] ** 3} atoms), {FULL['ps']:g} ps; "
               "history rows at the same simulated times for every dt (every 4 fs quick, 8 fs "
               "full). The drift column is the least-squares slope of total/N against time."),
    tables=tables,
    error=error,
    extras=extras,
    extra_units={"drift": "eV/atom/ps"},
    cost=cost,
    cost_key="wall_s_per_ps",
    cost_label="wall time per simulated ps [s/ps]",
    cost_unit="s/ps",
    label=label,
    checks=checks,
    describe=describe,
    default={"dt": 1.0e-3, "shift": True},
    recommend_series=["shifted"],
    recommend_note=("the unshifted runs follow the same trajectory at the same cost (only the "
                    "energy is counted differently); an unshifted point on the front is there "
                    "by timing noise."),
    tolerance=1.0e-4,
    tolerance_note=("1e-4 eV/atom is the bound tests/test_nve.cpp asserts, about 0.1 % of "
                    "the thermal energy 3 k_B T per atom at 300 K (0.078 eV). The fluctuation "
                    "per atom falls with the crystal's size (it is a sum of N independent "
                    "contributions: about 1/sqrt(N)), so the tolerance is met more easily by a "
                    "larger crystal than the one measured here."),
    default_note=("1 fs is kept as the scene default: it is the usual MD step for metals "
                  "(LAMMPS metal units) and the step of the NVE test and of the MD parts of "
                  "nanoindent.lua and tension_md.lua, and it keeps the energy error more than an order of magnitude inside "
                  "the tolerance, so that hotter crystals stay within it too (at 600 K the "
                  "hard cases blow up at 12 fs and drift at 10 fs, docs/results.md). A run "
                  "that only needs the tolerance can take the recommended step: "
                  "`--set dt=...` as in the recommendation."),
    assert_default=False,
    threads=1,
    quick_seconds=20.0,
)
