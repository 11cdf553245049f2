#!/usr/bin/python3
"""Helpers for generate.sh.

  convert.py xyz2data NAME.xyz OUT.data
      LAMMPS data file (atom_style atomic) with the coordinate strings copied
      verbatim from the .xyz text, so LAMMPS and any reader of the .xyz parse
      identical decimal strings.  Prints "bx by bz" boundary flags (p / s).

  convert.py dump2ref NAME SHIFT NAME.xyz DUMP LOG VERSION > NAME.ref
      Convert the LAMMPS dump + thermo log into the .ref format, with
      sanity checks (sum of forces, sum of per-atom pe, pressure tensor).
"""
import sys

NKTV2P = 1.6021765e6          # LAMMPS metal units: bar*A^3 per eV (update.cpp)


def fmt(x):
    return "%.17g" % x


def read_xyz(path):
    with open(path) as f:
        lines = f.read().splitlines()
    n = int(lines[0])
    hdr = lines[1]

    def field(key):
        i = hdr.index(key + '="') + len(key) + 2
        return hdr[i:hdr.index('"', i)].split()

    lat = field("Lattice")
    org = field("Origin")
    pbc = [c == "T" for c in field("pbc")]
    assert all(float(lat[k]) == 0.0 for k in (1, 2, 3, 5, 6, 7)), "orthorhombic only"
    atoms = [l.split() for l in lines[2:2 + n]]
    assert len(atoms) == n and all(a[0] == "Al" and len(a) == 4 for a in atoms)
    return n, [lat[0], lat[4], lat[8]], org, pbc, atoms


def xyz2data(xyz, out):
    n, L, org, pbc, atoms = read_xyz(xyz)
    with open(out, "w") as f:
        f.write("LAMMPS data file from %s\n\n%d atoms\n1 atom types\n\n" % (xyz, n))
        for d, ax in enumerate("xyz"):
            lo = float(org[d])
            hi = lo + float(L[d])
            f.write("%s %s %slo %shi\n" % (org[d], repr(hi), ax, ax))
        f.write("\nMasses\n\n1 26.9815\n\nAtoms # atomic\n\n")
        for i, a in enumerate(atoms):
            f.write("%d 1 %s %s %s\n" % (i + 1, a[1], a[2], a[3]))
    print(" ".join("p" if q else "s" for q in pbc))


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    i = lines.index("ITEM: NUMBER OF ATOMS")
    n = int(lines[i + 1])
    j = [k for k, l in enumerate(lines) if l.startswith("ITEM: BOX BOUNDS")][0]
    box = [[float(v) for v in lines[j + 1 + d].split()] for d in range(3)]
    k = [k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
    cols = lines[k].split()[2:]
    assert cols == ["id", "fx", "fy", "fz", "c_pe"] + ["c_st[%d]" % q for q in range(1, 7)], cols
    rows = [l.split() for l in lines[k + 1:k + 1 + n]]
    assert len(rows) == n
    return n, box, rows


BENIGN = ("WARNING: No fixes defined, atoms won't move",)   # expected for run 0


def read_thermo(path):
    with open(path) as f:
        lines = f.read().splitlines()
    for l in lines:
        if ("WARNING" in l and not l.startswith(BENIGN)) or "ERROR" in l:
            sys.exit("LAMMPS log %s: %s" % (path, l))
    k = [k for k, l in enumerate(lines) if l.split()[:2] == ["Step", "PotEng"]][0]
    keys = lines[k].split()
    vals = lines[k + 1].split()
    return dict(zip(keys, [float(v) for v in vals]))


def dump2ref(name, shift, xyz, dump, log, version):
    n, _, _, _, _ = read_xyz(xyz)
    nd, box, rows = read_dump(dump)
    th = read_thermo(log)
    assert nd == n
    out = []
    out.append("# case: %s\n" % name)
    out.append("# LAMMPS version: %s\n" % version)
    out.append("# pair_style lj/cut 6.55, epsilon 0.392 eV, sigma 2.620 A, pair_modify shift %s\n" % shift)
    out.append("# units: force eV/A, pe eV, virial eV (= LAMMPS stress/atom [bar*A^3] / %s)\n" % fmt(NKTV2P))
    out.append("# columns: index fx fy fz pe vxx vyy vzz vxy vyz vxz\n")
    out.append("total_pe %s\n" % fmt(th["PotEng"]))
    fsum = [0.0, 0.0, 0.0]
    pesum = 0.0
    ssum = [0.0] * 6
    fmax = 0.0
    for i, r in enumerate(rows):
        assert int(r[0]) == i + 1
        f = [float(v) for v in r[1:4]]
        pe = float(r[4])
        s = [float(v) for v in r[5:11]]          # xx yy zz xy xz yz (bar*A^3)
        v = [x / NKTV2P for x in (s[0], s[1], s[2], s[3], s[5], s[4])]
        for d in range(3):
            fsum[d] += f[d]
        fmax = max(fmax, sum(x * x for x in f) ** 0.5)
        pesum += pe
        for q in range(6):
            ssum[q] += s[q]
        out.append("%d %s\n" % (i, " ".join(fmt(x) for x in f + [pe] + v)))
    # sanity checks
    tol_f = 1e-10 * max(1.0, fmax)
    assert max(abs(x) for x in fsum) < tol_f, ("force sum", fsum)
    assert abs(pesum - th["PotEng"]) < 1e-10 * max(1.0, abs(pesum)), (pesum, th["PotEng"])
    vol = 1.0
    for lo, hi in box:
        vol *= hi - lo
    assert abs(vol - th["Volume"]) < 1e-9 * vol, (vol, th["Volume"])
    # virial pressure: P_ab = -sum_i S_ab,i / V (no kinetic part, velocities 0)
    for q, key in enumerate(["Pxx", "Pyy", "Pzz", "Pxy", "Pxz", "Pyz"]):
        p = -ssum[q] / vol
        assert abs(p - th[key]) < 1e-9 * max(1.0, abs(th[key])), (key, p, th[key])
    sys.stdout.write("".join(out))
    sys.stderr.write("%-22s N=%4d total_pe=%s max|F|=%.6g |sum F|=%.2e press=%.6g bar\n"
                     % (name, n, fmt(th["PotEng"]), fmax,
                        max(abs(x) for x in fsum), th["Press"]))


if __name__ == "__main__":
    if sys.argv[1] == "xyz2data":
        xyz2data(*sys.argv[2:4])
    elif sys.argv[1] == "dump2ref":
        dump2ref(*sys.argv[2:8])
    else:
        sys.exit(__doc__)
