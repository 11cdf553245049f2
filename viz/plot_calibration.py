#!/usr/bin/python3
"""MD tension curve against the SPH check run with the fitted material (calibration, Table 1).

usage: /usr/bin/python3 viz/plot_calibration.py MD_RUN SPH_RUN OUT.png [--material FILE.lua]

MD_RUN/history.csv: scenes/tension_md.lua (columns strain_yy, box_yy, box_xx [GPa]).
SPH_RUN/history.csv: scenes/tension_sph.lua (gauge_top_y, gauge_bottom_y [A] give the strain
  (gauge length / initial - 1); mid_yy, mid_xx [GPa] the stress of the middle third).
--material: the Lua file written by `mdsph calibrate`; its 1D curve (elastic line E eps up to
  sigma_y, then sigma_f(eps - sigma/E)) is drawn too (paper convention only: a consistent
  material is a 3D J2 law, its curve is the SPH run). Writes OUT.png (sigma_yy and sigma_xx
  against strain, GPa) and prints the SPH/MD ratio of sigma_yy at 1 %, 2 % and at the SPH run's
  last strain. Headless (Agg).
"""
import argparse
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def history(run):
    with open(os.path.join(run, "history.csv")) as f:
        rows = list(csv.reader(f))
    cols = {}
    for k, name in enumerate(rows[0]):
        cols[re.sub(r"\[.*\]$", "", name)] = [float(r[k]) for r in rows[1:]]
    return cols


def material(path):
    text = open(path).read()
    get = lambda key: float(re.search(key + r"\s*=\s*([-+0-9.eE]+)", text).group(1))  # noqa: E731
    m = {"E": get(r"\bE"), "sigma_y": get("sigma_y"), "hardening": re.search(
        r'hardening\s*=\s*"(\w+)"', text).group(1)}
    for k in ("n", "F", "H"):
        try:
            m[k] = get(r"\b" + k)
        except AttributeError:
            pass
    return m


def flow(m, ep):
    if m["hardening"] == "swift":
        eps0 = (m["sigma_y"] / m["F"]) ** (1.0 / m["n"])
        return m["F"] * (eps0 + ep) ** m["n"]
    if m["hardening"] == "ludwik":
        return m["sigma_y"] + m["F"] * ep ** m["n"]
    return m["sigma_y"] + m["H"] * ep


def curve_1d(m, emax):
    """The 1D model curve: sigma = E eps to yield, then sigma = sigma_f(eps - sigma/E)."""
    eps, sig = [], []
    for k in range(401):
        e = emax * k / 400
        if m["E"] * e <= m["sigma_y"]:
            s = m["E"] * e
        else:  # solve s = sigma_f(e - s/E) by bisection on s
            lo, hi = m["sigma_y"], m["E"] * e
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                if flow(m, max(e - mid / m["E"], 0.0)) > mid:
                    lo = mid
                else:
                    hi = mid
            s = 0.5 * (lo + hi)
        eps.append(e)
        sig.append(s)
    return eps, sig


def at(xs, ys, x):
    for k in range(1, len(xs)):
        if (xs[k - 1] - x) * (xs[k] - x) <= 0 and xs[k] != xs[k - 1]:
            return ys[k - 1] + (ys[k] - ys[k - 1]) * (x - xs[k - 1]) / (xs[k] - xs[k - 1])
    return float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("md_run")
    ap.add_argument("sph_run")
    ap.add_argument("out")
    ap.add_argument("--material")
    a = ap.parse_args()
    md = history(a.md_run)
    sph = history(a.sph_run)
    for need, h, run in ((("strain_yy", "box_yy", "box_xx"), md, a.md_run),
                         (("gauge_top_y", "gauge_bottom_y", "mid_yy", "mid_xx"), sph, a.sph_run)):
        for c in need:
            if c not in h:
                sys.exit(f"plot_calibration: {run}/history.csv has no column {c}")
    g0 = sph["gauge_top_y"][0] - sph["gauge_bottom_y"][0]
    e_sph = [(t - b) / g0 - 1.0 for t, b in zip(sph["gauge_top_y"], sph["gauge_bottom_y"])]
    emax = max(e_sph)
    fig, ax = plt.subplots(figsize=(7, 5))
    e_md = md["strain_yy"]
    keep = [k for k, e in enumerate(e_md) if e <= 1.6 * emax]
    ax.plot([e_md[k] for k in keep], [md["box_yy"][k] for k in keep], "k-", label="MD σ_yy")
    ax.plot([e_md[k] for k in keep], [md["box_xx"][k] for k in keep], "k--", label="MD σ_xx")
    ax.plot(e_sph, sph["mid_yy"], "C0-", label="SPH σ_yy (fitted material)")
    ax.plot(e_sph, sph["mid_xx"], "C0--", label="SPH σ_xx")
    if a.material and "consistent convention" not in open(a.material).read():
        m = material(a.material)
        e1, s1 = curve_1d(m, 1.6 * emax)
        ax.plot(e1, s1, "C3:", label=f"fit, 1D {m['hardening']} curve")
    ax.set_xlabel("strain ε_yy")
    ax.set_ylabel("stress (GPa)")
    ax.set_title("uniaxial strain along [010]: MD (LJ, 240 atoms) and SPH with the fitted J2")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")
    for e in (0.01, 0.02, emax):
        s_md, s_sph = at(e_md, md["box_yy"], e), at(e_sph, sph["mid_yy"], e)
        ratio = s_sph / s_md if s_md and not math.isnan(s_md) else float("nan")
        print(f"strain {e:.4f}: sigma_yy MD {s_md:.3f} GPa, SPH {s_sph:.3f} GPa, SPH/MD {ratio:.3f}")


if __name__ == "__main__":
    main()
