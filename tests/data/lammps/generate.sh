#!/bin/bash
# Regenerate the LAMMPS Lennard-Jones reference data in this folder.
# Requires: lmp (Debian package lammps), /usr/bin/python3 with numpy.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
PY=/usr/bin/python3
LMP=${LMP:-lmp}
export OMP_NUM_THREADS=1

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

VERSION=$("$LMP" -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - //p' | head -n1)
[ -n "$VERSION" ] || { echo "cannot determine LAMMPS version" >&2; exit 1; }

# 1. input configurations
"$PY" make_configs.py .

# 2. LAMMPS runs + conversion;  case:shift
CASES="fcc_periodic_shift:yes fcc_periodic_noshift:no fcc_small_box:yes cluster_open:yes slab_mixed:yes fcc_tiny_box:yes fcc_tiny_box_strained:no"
for c in $CASES; do
    name=${c%%:*}; shift_flag=${c##*:}
    read -r bx by bz < <("$PY" convert.py xyz2data "$name.xyz" "$TMP/$name.data")
    (cd "$TMP" && "$LMP" -nocite -screen none -log "$name.log" -in "$OLDPWD/in.lj_ref" \
        -var data "$name.data" -var dump "$name.dump" -var shift "$shift_flag" \
        -var bx "$bx" -var by "$by" -var bz "$bz") \
        || { cat "$TMP/$name.log" >&2; exit 1; }
    "$PY" convert.py dump2ref "$name" "$shift_flag" "$name.xyz" \
        "$TMP/$name.dump" "$TMP/$name.log" "$VERSION" > "$TMP/$name.ref"
    mv "$TMP/$name.ref" "$name.ref"
done

# 3. independent brute-force periodic-image check (exit non-zero on mismatch)
for c in $CASES; do
    name=${c%%:*}
    "$PY" check_images.py "$name.xyz" "$name.ref" 1e-10
done
echo "done."
