#!/usr/bin/python3
"""The indentation modulus M of an elastic half-space with any anisotropy, from its elastic
constants: P = (4/3) M sqrt(R) d^1.5 for a sphere of radius R pressed d deep (Hertz, with M in
place of the isotropic E* = E / (1 - nu^2)).

Method (Vlassak & Nix, Phil. Mag. A 67 (1993) 1045 and J. Mech. Phys. Solids 42 (1994) 1223;
Stroh, J. Math. Phys. 41 (1962) 77; Barnett & Lothe, Phys. Norvegica 7 (1973) 13): a surface
traction t e^{i k.x} on the half-space gives the surface displacement u = Z(k_hat)^-1 t / |k|,
with the surface impedance Z = -i B A^-1 from the Stroh eigenvectors (a, b) of the decaying
solutions of the 2-D problem in the plane of k_hat and the surface normal n. The normal
compliance g(phi) = n . Z^-1 n depends on the in-plane direction phi of k. For an isotropic solid
g = 2 / E* for every phi (Boussinesq; checked at run time). The surface displacement of a normal
point force is then w(theta) / r, whose angular mean is mean(g) / (2 pi); the axisymmetric
contact sees that mean (Vlassak & Nix's approximation, theirs too for a sphere on a cubic
crystal), so M = 2 / mean_phi g(phi).

usage: /usr/bin/python3 viz/indentation_modulus.py [--C11 341.23 --C12 194.26 --C44 194.26]
           [--normal 0 1 0] [--E 200.3 --nu 0.363]
Prints M (GPa) for the cubic constants (GPa, crystal axes = box axes) on the surface of the given
normal, and the isotropic E* of --E/--nu if given. Needs numpy.
"""
import argparse
import sys

import numpy as np


def cubic_tensor(c11, c12, c44):
    """C_ijkl of a cubic crystal in its own axes."""
    C = np.zeros((3, 3, 3, 3))
    for i in range(3):
        for j in range(3):
            for k in range(3):
                for l in range(3):
                    if i == j and k == l:
                        C[i, j, k, l] = c11 if i == k else c12
                    elif (i == k and j == l) or (i == l and j == k):
                        C[i, j, k, l] = c44
    return C


def isotropic_tensor(E, nu):
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    mu = E / (2 * (1 + nu))
    return cubic_tensor(lam + 2 * mu, lam, mu)


def normal_compliance(C, n, m):
    """g = n . Z^-1 n for the in-plane direction m (unit, m . n = 0) of the surface normal n."""
    Q = np.einsum("ijkl,j,l->ik", C, m, m)
    R = np.einsum("ijkl,j,l->ik", C, m, n)
    T = np.einsum("ijkl,j,l->ik", C, n, n)
    Ti = np.linalg.inv(T)
    N = np.block([[-Ti @ R.T, Ti], [R @ Ti @ R.T - Q, -R @ Ti]])
    p, v = np.linalg.eig(N)
    up = np.argsort(-p.imag)[:3]  # the three roots decaying into the solid (Im p > 0)
    if not np.all(p[up].imag > 1e-9):
        raise ValueError("Stroh roots on the real axis: the constants are not positive definite")
    A, B = v[:3, up], v[3:, up]
    Z = -1j * B @ np.linalg.inv(A)
    g = n @ np.linalg.solve(Z, n.astype(complex))
    return g.real


def indentation_modulus(C, n, samples=720):
    n = np.asarray(n, float) / np.linalg.norm(n)
    t1 = np.cross(n, [1.0, 0.0, 0.0])
    if np.linalg.norm(t1) < 1e-6:
        t1 = np.cross(n, [0.0, 0.0, 1.0])
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(n, t1)
    phis = (np.arange(samples) + 0.5) * np.pi / samples  # g(phi + pi) = g(phi)
    g = np.array([normal_compliance(C, n, np.cos(f) * t1 + np.sin(f) * t2) for f in phis])
    return 2.0 / g.mean(), g


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--C11", type=float, default=341.23, help="GPa (default: the LJ crystal's)")
    ap.add_argument("--C12", type=float, default=194.26, help="GPa")
    ap.add_argument("--C44", type=float, default=194.26, help="GPa")
    ap.add_argument("--normal", type=float, nargs=3, default=[0.0, 1.0, 0.0])
    ap.add_argument("--E", type=float, help="isotropic E (GPa) to compare with")
    ap.add_argument("--nu", type=float, default=0.3)
    a = ap.parse_args()
    # The isotropic check: g = 2 / E* in every direction.
    Ei, nui = 200.0, 0.3
    Mi, gi = indentation_modulus(isotropic_tensor(Ei, nui), [0.3, 1.0, 0.2])
    if abs(Mi / (Ei / (1 - nui**2)) - 1) > 1e-7 or np.ptp(gi) > 1e-7 * gi.mean():
        sys.exit(f"isotropic check failed: M = {Mi} against E* = {Ei / (1 - nui ** 2)}")
    C = cubic_tensor(a.C11, a.C12, a.C44)
    M, g = indentation_modulus(C, a.normal)
    zener = 2 * a.C44 / (a.C11 - a.C12)
    print(f"cubic C11 {a.C11:g}, C12 {a.C12:g}, C44 {a.C44:g} GPa (Zener ratio {zener:.3f}), "
          f"surface normal {tuple(a.normal)}")
    print(f"indentation modulus M = {M:.2f} GPa (2 / mean of the normal surface compliance over "
          f"{len(g)} in-plane directions; its range {2 / g.max():.2f} .. {2 / g.min():.2f} GPa)")
    if a.E is not None:
        print(f"isotropic E = {a.E:g} GPa, nu = {a.nu:g}: E* = {a.E / (1 - a.nu ** 2):.2f} GPa")
    return 0


if __name__ == "__main__":
    sys.exit(main())
