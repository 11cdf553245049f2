#!/bin/bash
# Regenerate the LAMMPS data-file reference data in this folder (README.md, "Data files").
# Requires: lmp (Debian package lammps). Does not touch the .xyz/.ref files of generate.sh.
#   1. lmp builds and heats an fcc crystal, runs 300 steps and writes a data file (write_data):
#      lj_ppp.data (boundary p p p) and lj_psp.data (boundary p s p: y shrink-wrapped);
#   2. lmp reads each data file back and dumps the LJ forces of run 0 (sorted by id) into
#      NAME.forces (y read as `f` for lj_psp: non-periodic, the box as written);
#   3. lmp reads mdsph_written.data (written by mdsph's LAMMPSDataWriter, committed) and writes
#      it again: mdsph_written_lmp.data.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
LMP=${LMP:-lmp}
export OMP_NUM_THREADS=1
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

run_lmp() {  # log name, input, -var arguments...
    local log=$1 input=$2
    shift 2
    (cd "$TMP" && "$LMP" -nocite -screen none -log "$log.log" -in "$OLDPWD/$input" "$@") \
        || { cat "$TMP/$log.log" >&2; exit 1; }
    # Any warning but the expected one of `run 0` is an error.
    if grep WARNING "$TMP/$log.log" | grep -v "No fixes defined" >&2; then exit 1; fi
}

# name:cells:boundary along y while running:boundary along y when reading:velocity seed
for c in lj_ppp:4x4x4:p:p:4928459 lj_psp:4x3x4:s:f:8812347; do
    IFS=: read -r name cells by_run by_read seed <<<"$c"
    IFS=x read -r nx ny nz <<<"$cells"
    run_lmp "$name.make" in.lj_data_make -var out "$name.data" -var nx "$nx" -var ny "$ny" \
        -var nz "$nz" -var by "$by_run" -var seed "$seed"
    run_lmp "$name.forces" in.lj_data_forces -var data "$name.data" -var dump "$name.dump" \
        -var by "$by_read"

    cp "$TMP/$name.data" "$name.data"
    {
        echo "# LAMMPS run 0 forces of $name.data: pair_style lj/cut 6.55, epsilon 0.392 eV,"
        echo "# sigma 2.620 A, pair_modify shift yes, boundary p $by_read p, metal units"
        echo "# columns: id fx fy fz (eV/A, %.17g), sorted by id"
        awk 'f {print} /^ITEM: ATOMS/ {f = 1}' "$TMP/$name.dump"
    } >"$name.forces"
done

cp mdsph_written.data "$TMP/"
run_lmp mdsph_written in.lj_data_rewrite -var data mdsph_written.data \
    -var out mdsph_written_lmp.data -var by p
cp "$TMP/mdsph_written_lmp.data" mdsph_written_lmp.data
echo "done."
