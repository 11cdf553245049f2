"""Shared pieces of the SPH accuracy-cost studies (study_sph_*.py): the analytic answers of the
saitoh2010 material and the measurements the validation scripts make.

Material constants: engine/material/presets.hpp (kSaitoh2010: E = 311.1 GPa, nu = 0.361;
LJAluminium: mass 26.9815 amu, a0 = 4.05996 Å, atomic volume a0^3/4) and
engine/core/units.hpp (1 eV/Å^3 = 160.2177 GPa; 1 eV/(Å amu) = 9648.533 Å/ps^2, the factor
scenes/plate.lua uses).

Not a study (run.py loads study_*.py only); imported by the SPH study modules.
"""
from __future__ import annotations

import math

from common import read_history

E_GPA = 311.1
NU = 0.361
SIGMA_Y_GPA = 7.002
EV_PER_A3_IN_GPA = 160.2177
FTM2V = 9648.533  # (eV/Å)/amu -> Å/ps^2, as scenes/plate.lua writes it
MASS = 26.9815  # amu
A0 = 4.05996  # Å
ATOMIC_VOLUME = A0 ** 3 / 4.0  # Å^3
RHO0 = MASS / ATOMIC_VOLUME  # amu/Å^3, 1.61273
SPACING = ATOMIC_VOLUME ** (1.0 / 3.0)  # Å, 2.5576: the scenes' al.spacing (pow, as the prelude)

E = E_GPA / EV_PER_A3_IN_GPA  # eV/Å^3
G = E / (2 * (1 + NU))
K = E / (3 * (1 - 2 * NU))
M_UNIAXIAL_GPA = (K + 4 * G / 3) * EV_PER_A3_IN_GPA  # K + 4G/3 = 525.4 GPa
C_L = math.sqrt((K + 4 * G / 3) * FTM2V / RHO0)  # Å/ps, 140.07


def euler_bernoulli_period(length=200.0, thickness=20.0):
    """First cantilever period in plane strain (scenes/plate.lua's formula): omega1 =
    (k1 L)^2 t/L^2 sqrt(E'/(12 rho0)), k1 L = 1.8751, E' = E/(1 - nu^2). 107.1 ps for
    L = 200 Å, t = 20 Å."""
    ep = E / (1 - NU ** 2)
    omega = 1.8751 ** 2 * thickness / length ** 2 * math.sqrt(ep * FTM2V / (12 * RHO0))
    return 2 * math.pi / omega


T_EB = euler_bernoulli_period()


def tip_signal(row_dir):
    h = read_history(row_dir)
    t, y = h["time"], h["tip_y"]
    return t, [v - y[0] for v in y]


def zero_crossings(t, d):
    """Linear-interpolated sign changes of d (tests/validation/plate_convergence.sh)."""
    c = []
    for k in range(1, len(d)):
        a, b = d[k - 1], d[k]
        if a * b < 0:
            c.append(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b))
    return c


def plate_period(row_dir):
    """The period of the tip: the second zero crossing of y - y0 (the tip starts at y0 moving
    up and comes back through y0 at T/2 and T), as tests/validation/plate_convergence.sh and
    tests/test_sph.cpp measure it. NaN when the run did not reach it."""
    t, d = tip_signal(row_dir)
    c = zero_crossings(t, d)
    return c[1] if len(c) > 1 else float("nan")


def plate_extrema(row_dir):
    """The tip's turning points |y - y0| in time order: the largest |y - y0| between successive
    zero crossings (first one before the first crossing)."""
    t, d = tip_signal(row_dir)
    c = zero_crossings(t, d)
    bounds = [t[0]] + c
    out = []
    for a, b in zip(bounds, bounds[1:]):
        seg = [abs(v) for tt, v in zip(t, d) if a <= tt <= b]
        if seg:
            out.append(max(seg))
    return out


def plate_decay_per_period(row_dir):
    """Fraction of the oscillation amplitude lost per period, from the first two turning points
    (T/4 and 3T/4, half a period apart): 1 - (A2/A1)^2. NaN without two turning points."""
    a = plate_extrema(row_dir)
    if len(a) < 2 or a[0] <= 0:
        return float("nan")
    return 1.0 - (a[1] / a[0]) ** 2
