"""MD-SPH coupling, pulse transmission: how much of a compressive pulse crosses the interface, for
the bridging options, the ghost corrections and either SPH formulation, against the impedance
ratio.

scenes/bridge_pulse.lua: an fcc column, 2 x 2 cells across, periodic in x and z, 80 MD over 40
SPH (010) layers, SPH material saitoh2010 (the paper's Table 1 elastic constants). A Gaussian band
of atoms 40 layers above the interface starts moving down at v0 = 0.5 Å/ps (1/e half width 12
layers); it splits into two pulses of v0/2 and the downward one crosses the interface. Probes one
layer wide, 8.5 layers above and below the interface, record the mean particle velocity every
step. The interface and the free ends move on their own from t = 0 (the forces of the missing
bonds), so each point is the difference between its run and a companion run of the same column
with v0 = 0 (the study's `baseline`; its batch is listed with the others). The measured
transmission is the ratio of the transmitted to the incident velocity peak.

Reference: for the particle velocity T = 2 Z_MD / (Z_MD + Z_SPH), Z = rho c with one density:
c_MD = sqrt(C11 / rho0) = 112.9 Å/ps for the LJ crystal along [010] (docs/physics.md §7.4),
c_SPH = c_L = sqrt((K + 4G/3) / rho0) = 140.07 Å/ps for saitoh2010: T = 0.8925. Error:
|T_measured / T - 1|. Extra columns: the incident peak (exact v0/2 = 0.25 Å/ps) and T_measured.

Series: updated, total (the SPH side); in each, (bridge, ghost) pairs. Quick: B none and B
current; full: also A and C without correction and B + initial. Cost: the wall seconds of the
pulse run (one thread; its baseline costs the same again and is the measurement's, not the
model's). 480 particles, 1100 steps: about 2 s a run.
"""
import interface as iface
from common import Study, baseline_dir, read_history

C_MD = 112.9     # Å/ps, LJ crystal along [010] (docs/physics.md §7.4)
C_SPH = 140.07   # Å/ps, saitoh2010 c_L
T_IMPEDANCE = 2 * C_MD / (C_MD + C_SPH)
V0 = 0.5
COMMON = {"material": "saitoh2010", "v0": V0}


def tables(quick):
    return iface.tables(COMMON, quick)


def _peaks(row_dir):
    """(incident, transmitted) velocity peaks [Å/ps] (negative: downward), run minus baseline."""
    h, b = read_history(row_dir), read_history(baseline_dir(row_dir))
    md = [x - y for x, y in zip(h["probe_md_y[A/ps]"], b["probe_md_y[A/ps]"])]
    sph = [x - y for x, y in zip(h["probe_sph_y[A/ps]"], b["probe_sph_y[A/ps]"])]
    if len(md) != len(h["probe_md_y[A/ps]"]) or len(md) < 10:
        raise ValueError(f"the baseline of {row_dir} has {len(b['probe_md_y[A/ps]'])} rows, "
                         f"the run {len(h['probe_md_y[A/ps]'])}")
    return min(md), min(sph)


def error(row_dir, params):
    inc, tr = _peaks(row_dir)
    return abs(tr / inc / T_IMPEDANCE - 1.0)


def extras(row_dir, params):
    inc, tr = _peaks(row_dir)
    return {"incident": -inc, "T": tr / inc}


def checks(points):
    out = []
    # Bridge B only: where the interface reflects strongly (A) the reflection reaches the MD
    # probe while the incident pulse is still passing it.
    inc = [p.extras["incident"] for p in points if p.params["bridge"] == "B"]
    out.append((f"bridge B: every incident peak is v0/2 = {V0 / 2} Å/ps within 10 % (the MD side, "
                f"{min(inc) if inc else float('nan'):.4f}-{max(inc) if inc else float('nan'):.4f})",
                bool(inc) and all(abs(x - V0 / 2) < 0.1 * V0 / 2 for x in inc)))
    for f in ("updated", "total"):
        p = iface.find(points, f, "B", "current")
        out.append((f"{f}: B + current transmits at the impedance ratio T = {T_IMPEDANCE:.4f} "
                    f"within 5 % ({iface.pct(p)}; tests/test_bridge.cpp asks the same)",
                    p is not None and p.error < 0.05))
    u = iface.find(points, "updated", "B", "current")
    un = iface.find(points, "updated", "B", "none")
    out.append(("updated: the force-based ghost correction transmits closer to the impedance "
                f"ratio than the paper's B alone ({iface.pct(u)} against {iface.pct(un)})",
                u is not None and un is not None and u.error < un.error))
    return out


def describe(points, study):
    s = []
    for f in ("updated", "total"):
        ps = [p for p in points if p.series == f]
        if ps:
            s.append(f"{f}: " + "; ".join(f"{p.label} T = {p.extras['T']:.4f} "
                                          f"({100 * (p.extras['T'] / T_IMPEDANCE - 1):+.1f} %)"
                                          for p in ps) + f" against T = {T_IMPEDANCE:.4f}.")
    s.append("Below the impedance ratio the bridged interface acts as a thin compliant layer "
             "(shorter pulses transmit less, docs/results.md).")
    return " ".join(s)


STUDY = Study(
    name="coupling_pulse",
    title="MD-SPH coupling: pulse transmission across the interface",
    scene="scenes/bridge_pulse.lua",
    error_name="transmission error |T_measured / T_impedance − 1| of the velocity pulse",
    reference=(f"the impedance ratio T = 2 Z_MD / (Z_MD + Z_SPH) = {T_IMPEDANCE:.4f} (Z = ρc, "
               f"c_MD = {C_MD} Å/ps along [010], c_SPH = c_L = {C_SPH} Å/ps for saitoh2010; "
               "docs/physics.md §7 test (c)); each run's velocities minus those of its baseline "
               "(the same column with v0 = 0: `--set v0=0.0` on the command shown). incident "
               "[Å/ps]: the incident peak (exact 0.25); T [1]: the measured ratio."),
    tables=tables,
    error=error,
    extras=extras,
    extra_units={"incident": "Å/ps", "T": "1"},
    checks=checks,
    describe=describe,
    **iface.STUDY_FIELDS,
    tolerance_note="5 %: the criterion of tests/test_bridge.cpp for the transmitted peak.",
    default_note=("the scene default is the recommended interface of scenes/nanoindent.lua "
                  "(bridge B, ghost current, TLSPH). Every point does the same work; their "
                  "wall times differ by the noise of a two-second run, so the cheapest within "
                  "the tolerance is decided by the noise."),
    baseline={"v0": 0.0},
)
