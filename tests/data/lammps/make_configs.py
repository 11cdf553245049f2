#!/usr/bin/python3
"""Write the deterministic input configurations (extended XYZ) for the
LAMMPS Lennard-Jones reference cases.  Pure stdlib (random.Random is a
Mersenne Twister whose stream is guaranteed stable across Python versions).

Usage: make_configs.py [outdir]     (default: directory of this script)
"""
import math
import os
import random
import sys

A0 = 4.05996                      # fcc lattice constant, Angstrom
BASIS = [(0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.5, 0.0, 0.5), (0.0, 0.5, 0.5)]
MARGIN = 5.0                      # vacuum margin for non-periodic axes


def fmt(x):
    return "%.15g" % x


def fcc_sites(nx, ny, nz):
    """Perfect fcc sites; order: ix, iy, iz (outer to inner), then basis."""
    out = []
    for ix in range(nx):
        for iy in range(ny):
            for iz in range(nz):
                for b in BASIS:
                    out.append([(ix + b[0]) * A0, (iy + b[1]) * A0, (iz + b[2]) * A0])
    return out


def displace(sites, amp, seed):
    rng = random.Random(seed)
    return [[c + rng.uniform(-amp, amp) for c in s] for s in sites]


def write_xyz(path, pos, ncell, pbc, scale=(1.0, 1.0, 1.0)):
    """ncell: cells per axis (box length for periodic axes = n*A0*scale, origin 0).
    Non-periodic axes get an integer-valued box with >= MARGIN of vacuum."""
    origin, length = [], []
    pos = [list(p) for p in pos]
    for d in range(3):
        if pbc[d]:
            L = ncell[d] * A0 * scale[d]
            for p in pos:                    # wrap into [0, L)
                p[d] -= math.floor(p[d] / L) * L
            origin.append(0.0)
            length.append(L)
        else:
            lo = math.floor(min(p[d] for p in pos) - MARGIN)
            hi = math.ceil(max(p[d] for p in pos) + MARGIN)
            origin.append(float(lo))
            length.append(float(hi - lo))
    # round to the printed precision, check that the printed values are inside
    lines = []
    for p in pos:
        s = [fmt(c) for c in p]
        for d in range(3):
            v = float(s[d])
            Lp = float(fmt(length[d]))
            Op = float(fmt(origin[d]))
            assert Op <= v < Op + Lp, (path, p, d)
            if not pbc[d]:
                assert Op + MARGIN <= v <= Op + Lp - MARGIN
        lines.append("Al %s %s %s\n" % tuple(s))
    lat = "%s 0.0 0.0 0.0 %s 0.0 0.0 0.0 %s" % tuple(fmt(L) for L in length)
    org = "%s %s %s" % tuple(fmt(o) for o in origin)
    pbcs = " ".join("T" if q else "F" for q in pbc)
    with open(path, "w") as f:
        f.write("%d\n" % len(pos))
        f.write('Lattice="%s" Origin="%s" Properties=species:S:1:pos:R:3 pbc="%s"\n'
                % (lat, org, pbcs))
        f.writelines(lines)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))

    # 4x4x4 periodic, 256 atoms, same positions for shift / noshift
    p = displace(fcc_sites(4, 4, 4), 0.1, 1001)
    write_xyz(os.path.join(out, "fcc_periodic_shift.xyz"), p, (4, 4, 4), (True, True, True))
    write_xyz(os.path.join(out, "fcc_periodic_noshift.xyz"), p, (4, 4, 4), (True, True, True))

    # 2x2x2 periodic, 32 atoms, box edge 8.11992 < 2*rc
    p = displace(fcc_sites(2, 2, 2), 0.1, 1002)
    write_xyz(os.path.join(out, "fcc_small_box.xyz"), p, (2, 2, 2), (True, True, True))

    # open cluster: sites of a 3x3x3-cell block within 6 A of the block centre
    c = 1.5 * A0
    sites = [s for s in fcc_sites(3, 3, 3)
             if math.sqrt(sum((s[d] - c) ** 2 for d in range(3))) <= 6.0]
    p = displace(sites, 0.15, 1003)
    write_xyz(os.path.join(out, "cluster_open.xyz"), p, (3, 3, 3), (False, False, False))

    # slab: 4x3x4 cells, periodic x and z, open in y
    p = displace(fcc_sites(4, 3, 4), 0.1, 1004)
    write_xyz(os.path.join(out, "slab_mixed.xyz"), p, (4, 3, 4), (True, False, True))

    # 1x1x1 periodic, 4 atoms, box edge a0 = 4.05996 < rc: self-image terms
    p = displace(fcc_sites(1, 1, 1), 0.1, 1005)
    write_xyz(os.path.join(out, "fcc_tiny_box.xyz"), p, (1, 1, 1), (True, True, True))

    # same 4 atoms, box and positions scaled by (1.02, 0.99, 1.0)
    st = (1.02, 0.99, 1.0)
    ps = [[c[d] * st[d] for d in range(3)] for c in p]
    write_xyz(os.path.join(out, "fcc_tiny_box_strained.xyz"), ps, (1, 1, 1),
              (True, True, True), st)


if __name__ == "__main__":
    main()
