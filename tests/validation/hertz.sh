#!/usr/bin/env bash
# Hertz contact (docs/physics.md §11.4, docs/results.md "Hertz contact"): a rigid sphere (R = 205 Å,
# wall K = 1000 eV/Å³) pressed 2.1 Å deep at 0.1 Å/ps (quasi-static: 0.5 Å/ps adds 15-20 %) into
# an elastic SPH slab graded in depth (scenes/hertz.lua levels = 4: 4 layers at the spacing
# 5.115 Å, 4 at 2x, 4 at 4x, the rest at 8x; 40 x 40 particles across the top, W = 205 Å = 10 a
# at d = 2 Å; TLSPH with mts), its bottom layer fixed. The cases differ in the slab's depth H, its
# sides (periodic or free) and the material:
#   iso_p225 iso_p429 iso_p838   saitoh2010 (E* = 357.7 GPa), periodic sides, H = 225/429/838 Å
#   iso_f225 iso_f429            the same with free sides
#   cubic_p429                   lj_cubic ((010) surface, M = 334.4 GPa, viz/indentation_modulus.py)
#   consistent_p429              lj_consistent (E* = 230.7 GPa)
#   iso_s614 cubic_s614          the half-space check: graded sideways as well (grading = shells),
#                                at the atomic spacing 2.5576 Å, pressed 4.1 Å deep and fitted over
#                                1.5-4 Å (a = 7-11 spacings): a fine box 32 x 32 x 16 spacings under
#                                the indenter, shells of 6 layers at 2x and 4x, 8x to the sides and
#                                bottom, a free block W = H = 614 Å = 30 a at d = 2 Å (60 544
#                                particles); saitoh2010 and lj_cubic (about 12 minutes each alone)
# Prints for each the fit of C in P = C d^1.5 over 1-2 Å (d: the surface approach at the axis)
# against Hertz's (4/3) M sqrt(R) (viz/plot_hertz.py, OUT_DIR/CASE.png), and for the materials the
# ratio of their C to iso_p429's against the ratio of their M to saitoh2010's E*. The W = 10 a
# slabs are not half-spaces (docs/results.md says by how much); the shell-graded W = 30 a blocks
# are the Hertz check (within 5 % of Hertz's C, printed as PASS or FAIL).
# usage: [CASES="iso_p429 ..."] bash tests/validation/hertz.sh [BUILD_DIR] [OUT_DIR] [--set k=v ...]
#        (about 3 minutes per case on one core, two at a time: 10-12 minutes for all seven)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/hertz}
shift $(($# > 2 ? 2 : $#))
mdsph="$build/mdsph"
[[ -x $mdsph ]] || { echo "no mdsph in $build: build it first (bash .ci/build.sh)" >&2; exit 1; }
mkdir -p "$out"
R=205 dx=5.1152
size=(--set levels=4 --set band_layers=4 --set spacing=$dx --set width=40 --set radius=$R
  --set mts=true --set dt=0.001 --set speed=0.1 --set gap=0.25 --set max_depth=2.1
  --set history_every=250 --set K=1000)
shells="--set grading=shells --set spacing=2.5576 --set width=240 --set depth_particles=240 --set fine_halfwidth=16 --set fine_depth=16 --set band_layers=6 --set sides=free --set max_depth=4.1"
declare -A sets=(
  [iso_p225]="--set material=saitoh2010 --set depth_particles=44"
  [iso_p429]="--set material=saitoh2010 --set depth_particles=84"
  [iso_p838]="--set material=saitoh2010 --set depth_particles=164"
  [iso_f225]="--set material=saitoh2010 --set depth_particles=44 --set sides=free"
  [iso_f429]="--set material=saitoh2010 --set depth_particles=84 --set sides=free"
  [cubic_p429]="--set material=lj_cubic --set depth_particles=84"
  [consistent_p429]="--set material=lj_consistent --set depth_particles=84"
  [iso_s614]="--set material=saitoh2010 $shells"
  [cubic_s614]="--set material=lj_cubic $shells")
declare -A plot=([cubic_p429]="--cubic 341.23 194.26 194.26" [consistent_p429]="--E 1.25017 --nu 0.363"
  [cubic_s614]="--cubic 341.23 194.26 194.26")
all="iso_p225 iso_p429 iso_p838 iso_f225 iso_f429 cubic_p429 consistent_p429 iso_s614 cubic_s614"
cases=${CASES-$all}  # CASES="" runs nothing: only the summary of the runs in OUT_DIR
n=0
for c in $cases; do
  [[ -v "sets[$c]" ]] || { echo "unknown case '$c'; valid: ${!sets[*]}" >&2; exit 2; }
  # shellcheck disable=SC2086
  "$mdsph" run "$root/scenes/hertz.lua" "${size[@]}" ${sets[$c]} "$@" --out "$out/$c" --overwrite \
    --threads 1 >"$out/$c.log" 2>&1 &
  n=$((n + 1))
  ((n % 2 == 0)) && wait
done
wait
declare -A C
for c in $all; do
  [[ -f $out/$c/history.csv ]] || continue
  # shellcheck disable=SC2086
  check=() spacing=$dx fit=(1.0 2.0)
  # The half-space cases: Hertz within 5 %, fitted over 1.5-4 Å (a = 7-11 spacings).
  [[ $c == *_s614 ]] && check=(--check 0.05) spacing=2.5576 fit=(1.5 4.0)
  result=$(/usr/bin/python3 "$root/viz/plot_hertz.py" "$out/$c" "$out/$c.png" --R $R --spacing $spacing \
    ${plot[$c]:---E 1.94173 --nu 0.361} --fit "${fit[@]}" "${check[@]}" || true)
  line=$(grep "^fit" <<<"$result" || true)
  C[$c]=$(sed -E 's/.*C = ([0-9.]+) .*/\1/' <<<"$line")
  printf '%-16s %s\n' "$c" "$line"
  grep -E "^(PASS|FAIL)" <<<"$result" | sed "s/^/                 /" || true
done
if [[ -v "C[iso_p429]" ]]; then
  for c in cubic_p429 consistent_p429; do
    [[ -v "C[$c]" ]] || continue
    /usr/bin/python3 - "$c" "${C[$c]}" "${C[iso_p429]}" "$root/viz" <<'PY'
import sys
sys.path.insert(0, sys.argv[4])
from indentation_modulus import cubic_tensor, indentation_modulus
case, c, ci = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
M = indentation_modulus(cubic_tensor(341.23, 194.26, 194.26), [0, 1, 0])[0] if case.startswith("cubic") \
    else 200.3 / (1 - 0.363 ** 2)
Mi = 311.1 / (1 - 0.361 ** 2)
print(f"{case}: C / C(iso_p429) = {c / ci:.4f} against M / E*(saitoh2010) = {M / Mi:.4f} "
      f"({100 * (c / ci / (M / Mi) - 1):+.1f} %)")
PY
  done
fi
