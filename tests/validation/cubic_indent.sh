#!/usr/bin/env bash
# The README nanoindentation (10 x 10 cells, R = 20 Å, 0.5 Å/ps, 22 ps) in full MD (full_md=true)
# and in the hybrid with the isotropic lj_consistent or the cubic lj_cubic SPH material
# (docs/physics.md §5.7), each without and with TLSPH's atom partners (atom_partners: the atoms
# next to the interface are neighbours of the SPH particles' deformation gradient); lj_cubic with
# atom partners is scheme=recommended. The cases *_md12 are the same slab (26 layers) with 12 MD
# layers over 14 SPH layers, against full MD with its control volumes in the same place (full_md12).
# Prints, for each: C of P = C d^1.5 over 0.5-3 Å (viz/indent_elastic_fit.py), the first load drop
# (the force maximum before the first row, d >= 0.5 Å, 5 % below the running maximum, as
# viz/hybrid_payoff.py) and the SPH control volume's sigma_yy [GPa] (in full MD: the same volume
# of atoms) at d = 1, 2, 3 Å, each against full MD; then the sigma_yy profile along the axis at
# step 8000 (d = 2 Å) as OUT_DIR/axis_stress.png (viz/plot_axis_stress.py) of the 8-layer cases.
# docs/results.md, "The cubic SPH solid under the indenter", records a run of it.
# usage: [CASES="full lj_cubic ..."] bash tests/validation/cubic_indent.sh [BUILD_DIR] [OUT_DIR]
#        (CASES="" runs nothing and prints the summary of the runs already in OUT_DIR)
#        (about 30 minutes on 2 cores for the seven cases, one thread each, two at a time)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/cubic_indent}
mkdir -p "$out"
declare -A sets=([full]="--set full_md=true"
  [lj_consistent]="--set material=lj_consistent --set atom_partners=false"
  [lj_cubic]="--set material=lj_cubic --set atom_partners=false"
  [lj_consistent_partners]="--set material=lj_consistent --set atom_partners=true"
  [lj_cubic_partners]="--set scheme=recommended"
  [full_md12]="--set full_md=true --set md_layers=12 --set sph_layers=14"
  [lj_cubic_partners_md12]="--set scheme=recommended --set md_layers=12 --set sph_layers=14")
all="full lj_consistent lj_cubic lj_consistent_partners lj_cubic_partners full_md12 lj_cubic_partners_md12"
cases=${CASES-$all}  # CASES="" runs nothing: only the summary of the runs in OUT_DIR
n=0
for c in $cases; do
  [[ -v "sets[$c]" ]] || { echo "unknown case '$c'; valid: ${!sets[*]}" >&2; exit 2; }
  # shellcheck disable=SC2086
  "$build/mdsph" run "$root/scenes/nanoindent.lua" ${sets[$c]} --threads 1 --out "$out/$c" --overwrite \
    >"$out/$c.log" 2>&1 &
  n=$((n + 1))
  ((n % 2 == 0)) && wait
done
wait
/usr/bin/python3 - "$out" "$root/viz" "$all" <<'PY'
import os, sys
out, viz = sys.argv[1], sys.argv[2]
sys.path.insert(0, viz)
from hybrid_payoff import read_history, first_drop, at_depth
from indent_elastic_fit import fit
order = sys.argv[3].split()
runs = [c for c in order if os.path.isfile(f"{out}/{c}/history.csv")]
refs = {}
for case in runs:
    h = read_history(f"{out}/{case}")
    d, p = h["indenter_depth"], h["indenter_force"]
    C = fit(d, p, 0.5, 3.0)[0]
    dr = first_drop(d, p, 0.05, 0.5)
    drop = (p[dr[0]], d[dr[0]]) if dr else None
    cv = [at_depth(d, h["cv_sph_yy"], t) for t in (1.0, 2.0, 3.0)]
    is_ref = case.startswith("full")
    key = "md12" if case.endswith("md12") else "md8"
    if is_ref:
        refs[key] = (C, drop, cv)
    ref = None if is_ref else refs.get(key)
    line = f"{case:24s} C {C:7.3f} eV/Å^2.5"
    if ref:
        line += f" ({100 * (C / ref[0] - 1):+.1f} %)"
    line += f"; first drop {drop[0]:.1f} eV/Å at {drop[1]:.2f} Å" if drop else "; no load drop"
    if ref and ref[1] and drop:
        line += f" ({100 * (drop[0] / ref[1][0] - 1):+.1f} %, {drop[1] - ref[1][1]:+.2f} Å)"
    line += "; cv_sph_yy " + " / ".join("—" if v is None else f"{v:.3f}" for v in cv) + " GPa"
    if ref and None not in cv and None not in ref[2]:
        line += " (" + " / ".join(f"{100 * (v / r - 1):+.0f} %" for v, r in zip(cv, ref[2])) + ")"
    print(line)
PY
plots=()
for c in $cases; do [[ $c == *md12 ]] || plots+=("$c=$out/$c"); done
if ((${#plots[@]})); then
  /usr/bin/python3 "$root/viz/plot_axis_stress.py" --step 8000 --out "$out/axis_stress.png" "${plots[@]}" | tail -1
fi
