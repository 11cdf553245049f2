#!/usr/bin/env bash
# The README nanoindentation (10 x 10 cells, R = 20 Å, 0.5 Å/ps, 22 ps) three times: full MD
# (full_md=true), the recommended hybrid with the isotropic lj_consistent SPH material, and the
# same with the cubic lj_cubic (docs/physics.md §5.7). Prints, for each, the SPH control volume's
# sigma_yy [GPa] (in full MD: the same volume of atoms) at indentation depths 1, 2, 3 Å and the
# first load drop (the first history row whose force is 10 % or more below the previous row's).
# docs/results.md, "The cubic SPH solid under the indenter", records a run of it.
# usage: bash tests/validation/cubic_indent.sh [BUILD_DIR] [OUT_DIR]   (about 10 minutes on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/cubic_indent}
mkdir -p "$out"
declare -A sets=([full]="--set full_md=true" [lj_consistent]="--set material=lj_consistent"
  [lj_cubic]="--set material=lj_cubic")
for c in full lj_consistent lj_cubic; do
  # shellcheck disable=SC2086
  "$build/mdsph" run "$root/scenes/nanoindent.lua" ${sets[$c]} --out "$out/$c" --overwrite >"$out/$c.log" 2>&1
done
/usr/bin/python3 - "$out" <<'PY'
import csv, sys
out = sys.argv[1]
def col(row, name):
    return float(next(v for k, v in row.items() if k.startswith(name + "[")))
for case in ("full", "lj_consistent", "lj_cubic"):
    rows = list(csv.DictReader(open(f"{out}/{case}/history.csv")))
    cells = []
    for d in (1.0, 2.0, 3.0):
        r = min(rows, key=lambda x: abs(col(x, "indenter_depth") - d))
        cells.append(f"d = {col(r, 'indenter_depth'):.2f} Å: {col(r, 'cv_sph_yy'):.3f} GPa")
    drop, prev = None, None
    for r in rows:
        f = col(r, "indenter_force")
        if prev is not None and prev[1] > 50 and f < 0.9 * prev[1]:
            drop = prev
            break
        prev = (col(r, "indenter_depth"), f)
    first = f"first drop {drop[1]:.1f} eV/Å at {drop[0]:.2f} Å" if drop else "no load drop"
    print(f"{case:14s} cv_sph_yy " + "; ".join(cells) + f"; {first}")
PY
