#!/usr/bin/env bash
# Angular-momentum drift of the coarse free cylinder (docs/physics.md §6, §11.5): the run of
# tests/test_rotation.cpp (R = 16 Å, spacing 4 Å, omega R = 0.05 c_s, elastic, dt = 0.01 ps, two
# revolutions of 30.8 ps) for every scheme, printing max |Lz(t) - Lz(0)| / |Lz(0)| over the
# history rows (200 per revolution; history precision ~1e-10). The doctest asserts the schemes
# that conserve Lz by construction (scale, gauss, corrected, total: < 1e-8); the drift of `std`
# (no fix) and `plain` (no fix, uncorrected velocity gradient) is a discretisation error with no
# reference value, so it is reported here and not asserted (docs/results.md: std ~2e-5, plain
# ~1.7, the spin reverses). The plain run may stop with exit 3 when its stress runs away; the
# drift up to that point is printed. About a minute on one core.
#   bash tests/validation/free_cylinder_drift.sh [BUILD_DIR] [OUT_DIR]    (CASES="plain std" ...)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/free_cylinder_drift}
mdsph="$build/mdsph"
[[ -x $mdsph ]] || { echo "no mdsph in $build: build it first (bash .ci/build.sh)" >&2; exit 1; }
CASES=${CASES:-"plain std scale gauss corrected total"}
coarse=(--set mode=free --set radius=16 --set spacing=4 --set dt=0.01 --set rim_ratio=0.05
        --set elastic=true --set revolutions=2 --set vtk_every=100000)
args() {
  case $1 in
    plain) echo "--set torque=none --set correction=none" ;;
    std) echo "--set torque=none --set correction=gradient" ;;
    scale | gauss) echo "--set torque=$1 --set correction=gradient" ;;
    corrected) echo "--set correction=full" ;;
    total) echo "--set formulation=total" ;;
    *) echo "unknown case $1 (plain std scale gauss corrected total)" >&2; exit 2 ;;
  esac
}
mkdir -p "$out"
printf '%-10s %-24s %-10s %s\n' case "max|Lz-Lz0|/|Lz0|" "t_end[ps]" status
for c in $CASES; do
  a=$(args "$c")
  status=done
  # shellcheck disable=SC2086
  "$mdsph" run "$root/scenes/rotating_cylinder.lua" --out "$out/$c" --overwrite --threads 1 "${coarse[@]}" $a \
    >"$out/$c.log" 2>&1 || status="stopped (exit $?): $(tail -1 "$out/$c.log")"
  awk -F, -v c="$c" -v status="$status" '
    NR == 1 { for (k = 1; k <= NF; ++k) if ($k ~ /^Lz\[/) col = k; next }
    col && NR == 2 { l0 = $col }
    col { d = $col - l0; if (d < 0) d = -d; if (d > worst) worst = d; t = $2 }
    END {
      if (!col || l0 == 0) { printf "%-10s no Lz column in history.csv (%s)\n", c, status; exit 1 }
      rel = worst / (l0 < 0 ? -l0 : l0)
      if (rel == 0) printf "%-10s %-24s %-10.2f %s\n", c, "< 1e-10 (csv precision)", t, status
      else printf "%-10s %-24.3e %-10.2f %s\n", c, rel, t, status
    }' "$out/$c/history.csv"
done
