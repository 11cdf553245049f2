#!/usr/bin/env bash
# Nanoindentation validation (docs/results.md): the demo-size slab run as
#   md        full MD (sph_layers = 0, md_layers = 26: the same atoms)
#   b_ljc     hybrid, bridge B, SPH material lj_consistent (elastically matched to the LJ crystal)
#   b         hybrid, bridge B, saitoh2010 (the paper's Table 1; the README's main job)
#   a, c      hybrid, bridge A and C, saitoh2010
#   b_cur, b_ljc_cur   b and b_ljc with the force-based ghost-force correction (ghost=current)
#   b_tl, b_ljc_tl     the same with the SPH side total-Lagrangian (formulation=total, TLSPH)
# then prints each run's cost and writes the comparison plots with viz/.
# usage: [THREADS=2] [CASES="md b_ljc b a c"] (CASES="" only redraws the plots) bash tests/validation/nanoindent_compare.sh [BUILD_DIR] [OUT_DIR] [--set k=v ...]
# About 12 minutes on 2 cores at the demo size.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/nanoindent_compare}
shift $(($# > 2 ? 2 : $#))
mdsph="$build/mdsph"
[[ -x $mdsph ]] || { echo "no mdsph in $build: build it first (bash .ci/build.sh)" >&2; exit 1; }
mkdir -p "$out"
# Every hybrid case starts from scheme=paper and names what it changes, so the cases do not
# depend on the scene's default scheme (b_ljc_tl is scheme=recommended).
declare -A sets=(
  [md]="--set sph_layers=0 --set md_layers=26"
  [b_ljc]="--set scheme=paper --set bridge=B --set material=lj_consistent"
  [b]="--set scheme=paper --set bridge=B"
  [a]="--set scheme=paper --set bridge=A"
  [c]="--set scheme=paper --set bridge=C"
  [b_cur]="--set scheme=paper --set bridge=B --set ghost=current"
  [b_ljc_cur]="--set scheme=paper --set bridge=B --set material=lj_consistent --set ghost=current"
  [b_tl]="--set scheme=paper --set bridge=B --set ghost=current --set formulation=total"
  [b_ljc_tl]="--set scheme=paper --set bridge=B --set material=lj_consistent --set ghost=current --set formulation=total"
)
for c in ${CASES-md b_ljc b a c}; do
  [[ -v "sets[$c]" ]] || { echo "unknown case '$c'; valid: ${!sets[*]}" >&2; exit 2; }
  # shellcheck disable=SC2086
  "$mdsph" run "$root/scenes/nanoindent.lua" --out "$out/$c" --overwrite --threads "${THREADS:-2}" ${sets[$c]} "$@" \
    >"$out/$c.log" 2>&1 || { echo "case $c failed (exit $?): see $out/$c.log"; tail -3 "$out/$c.log"; continue; }
  echo "$c: $(grep -E '^loop time' "$out/$c.log")"
done
plot() { [[ -d $out/$1 && -d $out/$2 ]] && /usr/bin/python3 "$root/viz/plot_indent_history.py" "$out/$1" "$out/$3" \
  --compare "$out/$2" --label "$4" --other-label "$5" || true; }
plot b_ljc md hybrid_vs_md "hybrid (B, lj_consistent)" "full MD"
plot b md hybrid_saitoh_vs_md "hybrid (B, saitoh2010)" "full MD"
plot a b option_a_vs_b "option A" "option B"
plot c b option_c_vs_b "option C" "option B"
plot b_ljc_cur md hybrid_current_vs_md "hybrid (B + ghost=current, lj_consistent)" "full MD"
plot b_cur b current_vs_b "B + ghost=current" "option B"
plot b_ljc_tl md hybrid_tl_vs_md "hybrid (B + ghost=current, TLSPH, lj_consistent)" "full MD"
[[ -d $out/b ]] && /usr/bin/python3 "$root/viz/plot_von_mises_map.py" "$out/b" "$out/von_mises_b.png" || true
runs=()
for c in md b_ljc b_ljc_cur b_ljc_tl b b_cur b_tl a c; do [[ -f $out/$c/history.csv ]] && runs+=("$out/$c"); done
[[ -f $out/md/history.csv ]] && /usr/bin/python3 "$root/viz/indent_elastic_fit.py" "${runs[@]}" || true
echo "plots in $out"
