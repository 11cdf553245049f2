"""SPH artificial stress in tension: the softening it costs against the strain it buys.

scenes/tension_sph.lua (uniaxial strain: periodic in x and z, 2 x 12 fcc cells, saitoh2010 with
Swift hardening, updated-Lagrangian SPH with the corrected velocity gradient, alpha 0.5), pulled
at 0.01/ps to an applied strain of 7 %, with the Gray-Monaghan artificial stress (epsilon 0.3,
n 4) off and on, at h = 1.5Δx (the scene default) and h = 1.3Δx (the plate's and wave's h).

Error: the elastic slope as tests/test_sph.cpp measures it, sigma_yy / eps at the first history
row whose gauge strain (gauge length / initial - 1) exceeds 1 %, against the uniaxial-strain
modulus K + 4G/3 = 525.4 GPa of saitoh2010 (sph_reference.py): |slope / (K + 4G/3) - 1|. The
artificial stress adds a repulsion between particles in tension and so softens the block; that
softening is what the error measures ("tension softening", docs/results.md "SPH scenes").

Extras: signed = slope/(K + 4G/3) - 1; fail_strain = the applied strain (rate x time) at the
peak of the middle-third sigma_yy when that stress later falls below half its peak (the block
has failed: tensile instability), else the final applied strain (no failure within the run);
failed = 1 or 0.

Measured 2026-12-16 (quick and full mode are the same table): h = 1.5Δx without artificial
stress peaks at 4.2 % applied strain, where the gauge strain is 5.5 % (docs/results.md's "stable
up to about 5.5 %" is that gauge strain; the gauge strains faster than the grips once the block
starts to neck). At h = 1.3Δx without it the gauge falls behind the grips from 1.8 % applied
strain (gauge 1.4 %; the block deforms outside the gauge: docs/results.md's "fails near 1 %"),
its gauge strain peaks at 1.7 % and the stress at 3.3 % applied; its slope at "1 %" is then no
elastic modulus (+13 %). With artificial stress neither block fails up to 7 %; docs/results.md reports failure
near 2.8 % for h = 1.3Δx with artificial stress, which these runs do not reproduce.

Cost: CPU seconds (run.json cpu_seconds, one thread). The block has 192 particles: the runs
take about a second each, and the artificial stress is one more pair term.
"""
import math

from common import CPU_COST, Study, read_history
from sph_reference import M_UNIAXIAL_GPA

STRAIN = 0.07
RATE = 0.01


def tables(quick):
    base = {"strain": STRAIN, "rate": RATE, "history_every": 5, "vtk_every": 0,
            "mode": "uniaxial_strain", "kernel": "cubic_spline"}
    rows = [[False], [True]]
    return [("h1.5", dict(base, h_factor=1.5), ["artificial_stress"], rows),
            ("h1.3", dict(base, h_factor=1.3), ["artificial_stress"], rows)]


def _curves(row_dir):
    h = read_history(row_dir)
    g0 = h["gauge_top_y"][0] - h["gauge_bottom_y"][0]
    eps = [(a - b) / g0 - 1.0 for a, b in zip(h["gauge_top_y"], h["gauge_bottom_y"])]
    return h["time"], eps, h["mid_yy"]


def slope(row_dir):
    _, eps, syy = _curves(row_dir)
    for e, s in zip(eps, syy):
        if e > 0.01:
            return s / e
    return float("nan")


def failure(row_dir, params):
    t, _, syy = _curves(row_dir)
    rate = float(params.get("rate", RATE))
    k = max(range(len(syy)), key=lambda i: syy[i])
    failed = any(s < 0.5 * syy[k] for s in syy[k:])
    return (rate * t[k] if failed else rate * t[-1]), failed


def error(row_dir, params):
    return abs(slope(row_dir) / M_UNIAXIAL_GPA - 1.0)


def extras(row_dir, params):
    f, failed = failure(row_dir, params)
    return {"signed": slope(row_dir) / M_UNIAXIAL_GPA - 1.0, "fail_strain": f,
            "failed": 1.0 if failed else 0.0}


def label(params):
    return f"h={params['h_factor']:g}Δx, AS {'on' if params['artificial_stress'] else 'off'}"


def _pt(points, h, a_s):
    for p in points:
        if math.isclose(p.params["h_factor"], h) and p.params["artificial_stress"] == a_s:
            return p
    return None


def _fail_txt(p):
    return (f"fails at {100 * p.extras['fail_strain']:.2g} %" if p.extras["failed"]
            else f"no failure up to {100 * p.extras['fail_strain']:.2g} %")


def checks(points):
    out = []
    off, on = _pt(points, 1.5, False), _pt(points, 1.5, True)
    if off:
        out.append((f"h = 1.5Δx, no artificial stress (the scene default): slope "
                    f"{100 * off.extras['signed']:+.2f} % from K + 4G/3, within the 3 % of "
                    "tests/test_sph.cpp", off.error < 0.03))
    if off and on:
        out.append((f"h = 1.5Δx: the artificial stress softens the block: slope error "
                    f"{100 * on.extras['signed']:+.2f} % on against {100 * off.extras['signed']:+.2f} "
                    "% off (docs/results.md: modulus down 5-6 %)",
                    on.extras["signed"] < off.extras["signed"] and on.error > off.error))
        out.append((f"h = 1.5Δx: without artificial stress the block fails within {100 * STRAIN:g} % "
                    f"({_fail_txt(off)}), with it it does not ({_fail_txt(on)})",
                    off.extras["failed"] == 1.0 and on.extras["failed"] == 0.0))
    o13 = _pt(points, 1.3, False)
    if off and o13:
        out.append((f"without artificial stress h = 1.3Δx fails at a smaller strain than "
                    f"h = 1.5Δx (the Swegle criterion: nearest neighbour at q = 0.77 > 2/3; "
                    f"{_fail_txt(o13)} against {_fail_txt(off)})",
                    o13.extras["failed"] == 1.0
                    and o13.extras["fail_strain"] < off.extras["fail_strain"]))
    return out


def describe(points, study):
    s = []
    for p in sorted(points, key=lambda p: (-p.params["h_factor"], p.params["artificial_stress"])):
        s.append(f"{p.label}: slope {slope(p.row_dir):.1f} GPa ({100 * p.extras['signed']:+.2f} %), "
                 f"{_fail_txt(p)}.")
    s.append(f"K + 4G/3 = {M_UNIAXIAL_GPA:.1f} GPa. Where the block fails before 1 % gauge "
             "strain is reached cleanly (the gauge length stops growing when the block necks "
             "outside it), the slope is not an elastic modulus and its error says that the run is "
             "no measurement.")
    return " ".join(s)


STUDY = Study(
    name="sph_artificial_stress",
    title="SPH artificial stress in tension: softening against failure strain",
    scene="scenes/tension_sph.lua",
    error_name="relative error of the elastic slope σ_yy/ε at 1 % strain",
    error_unit="1",
    reference=(f"the uniaxial-strain modulus K + 4G/3 = {M_UNIAXIAL_GPA:.1f} GPa of saitoh2010 "
               "(E = 311.1 GPa, ν = 0.361); slope = σ_yy/ε of the middle third at the first "
               "history row with gauge strain above 1 %, as tests/test_sph.cpp measures it "
               "(docs/results.md \"SPH scenes\": 516 GPa, −1.8 %; with artificial stress 497 GPa). "
               "Extras: signed = slope/(K + 4G/3) − 1; fail_strain = applied strain at the peak "
               "stress of a block that then fails (σ_yy below half its peak), else the final "
               f"applied strain ({100 * STRAIN:g} %); failed = 1/0."),
    tables=tables,
    error=error,
    extras=extras,
    extra_units={"signed": "1", "fail_strain": "1", "failed": "1"},
    **CPU_COST,
    label=label,
    checks=checks,
    describe=describe,
    default={"h_factor": 1.5, "artificial_stress": False},
    tolerance=0.03,
    tolerance_note="3 %: the bound tests/test_sph.cpp asserts on this slope.",
    default_note=("the scene default (h = 1.5Δx, no artificial stress) has the elastic slope "
                  "within the tolerance and holds past yield (3.1 % strain). Where h = 1.3Δx with "
                  "artificial stress is the recommendation it wins on CPU time (fewer neighbours "
                  "within 2h) and on failure strain, but the artificial stress changes the "
                  "stress the particles carry (by 30 % between nearest neighbours in tension, "
                  "docs/results.md: the plate period grows by 10 %), which is why the tension "
                  "and plate scenes leave it off."),
    assert_default=False,
    threads=1,
    quick_seconds=10.0,
)
