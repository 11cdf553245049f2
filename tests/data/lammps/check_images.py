#!/usr/bin/python3
"""Independent brute-force check of a LAMMPS LJ reference (.ref) against a
direct numpy sum over all periodic images (no neighbour lists, no ghosts).

Usage: check_images.py NAME.xyz NAME.ref [tol]      (tol default 1e-10)

Checks total energy, per-atom energy, forces (eV/A) and per-atom virials (eV)
to an absolute tolerance; exits 1 on any disagreement.
"""
import math
import sys

import numpy as np

EPS, SIG, RC = 0.392, 2.620, 6.55


def read_xyz(path):
    with open(path) as f:
        lines = f.read().splitlines()
    n = int(lines[0])
    hdr = lines[1]

    def field(key):
        i = hdr.index(key + '="') + len(key) + 2
        return hdr[i:hdr.index('"', i)].split()

    lat = [float(v) for v in field("Lattice")]
    L = np.array([lat[0], lat[4], lat[8]])
    pbc = [c == "T" for c in field("pbc")]
    x = np.array([[float(v) for v in l.split()[1:4]] for l in lines[2:2 + n]])
    return x, L, pbc


def read_ref(path):
    shift = None
    total = None
    rows = []
    with open(path) as f:
        for l in f:
            if l.startswith("#"):
                if "pair_modify shift" in l:
                    shift = l.split("pair_modify shift")[1].split()[0] == "yes"
            elif l.startswith("total_pe"):
                total = float(l.split()[1])
            elif l.strip():
                rows.append([float(v) for v in l.split()])
    a = np.array(rows)
    assert np.all(a[:, 0] == np.arange(len(a)))
    return shift, total, a[:, 1:4], a[:, 4], a[:, 5:11]


def phi(r2):
    s6 = (SIG * SIG / r2) ** 3
    return 4.0 * EPS * (s6 * s6 - s6)


def brute(x, L, pbc, shift):
    n = len(x)
    ecut = phi(RC * RC) if shift else 0.0
    nmax = []
    for d in range(3):
        if pbc[d]:
            span = x[:, d].max() - x[:, d].min()
            nmax.append(int(math.ceil((RC + span) / L[d])))
        else:
            nmax.append(0)
    pe = np.zeros(n)
    f = np.zeros((n, 3))
    w = np.zeros((n, 3, 3))
    eye = np.eye(n, dtype=bool)
    dx0 = x[:, None, :] - x[None, :, :]             # r_i - r_j
    nimg = 0
    npair_img = np.zeros((n, n), dtype=int)        # images of j within rc of i
    for a in range(-nmax[0], nmax[0] + 1):
        for b in range(-nmax[1], nmax[1] + 1):
            for c in range(-nmax[2], nmax[2] + 1):
                sh = np.array([a, b, c]) * L
                dx = dx0 - sh                       # r_i - (r_j + shift)
                r2 = np.einsum("ijk,ijk->ij", dx, dx)
                m = r2 < RC * RC
                if a == b == c == 0:
                    m &= ~eye
                if not m.any():
                    continue
                nimg += 1
                npair_img += m
                r2m = np.where(m, r2, 1.0)
                s6 = (SIG * SIG / r2m) ** 3
                e = np.where(m, 4.0 * EPS * (s6 * s6 - s6) - ecut, 0.0)
                fpair = np.where(m, 24.0 * EPS * (2.0 * s6 * s6 - s6) / r2m, 0.0)
                pe += 0.5 * e.sum(axis=1)
                f += np.einsum("ij,ijk->ik", fpair, dx)
                # LAMMPS stress/atom sign: S_i = -1/2 sum_j dx (x) (fpair dx)
                w -= 0.5 * np.einsum("ij,ijk,ijl->ikl", fpair, dx, dx)
    v = np.stack([w[:, 0, 0], w[:, 1, 1], w[:, 2, 2],
                  w[:, 0, 1], w[:, 1, 2], w[:, 0, 2]], axis=1)   # xx yy zz xy yz xz
    multi = int((npair_img > 1).sum())             # ordered (i,j) pairs, j may be i
    selfint = int(np.diag(npair_img).sum())        # i with its own images
    return pe, f, v, nimg, nmax, multi, selfint


def main():
    xyz, ref = sys.argv[1], sys.argv[2]
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-10
    x, L, pbc = read_xyz(xyz)
    shift, total, fr, per, vr = read_ref(ref)
    assert shift is not None and total is not None and len(fr) == len(x)
    pe, f, v, nimg, nmax, multi, selfint = brute(x, L, pbc, shift)
    d = {
        "total_pe": abs(pe.sum() - total),
        "pe/atom": np.abs(pe - per).max(),
        "force": np.abs(f - fr).max(),
        "virial": np.abs(v - vr).max(),
    }
    ok = all(val <= tol for val in d.values())
    print("%-26s image_cells=%3d multi_image_pairs=%4d self_image_terms=%d  %s  -> %s"
          % (xyz, nimg, multi, selfint, " ".join("%s=%.1e" % kv for kv in d.items()),
             "OK" if ok else "FAIL (tol %.0e)" % tol))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
