#!/usr/bin/env bash
# Rotating cylinder (docs/results.md "Rotating bodies"): the angular-momentum drift table
# (free cylinder, 2 revolutions) and the driven ring with and without the fixes (Figs. 1-2).
# Runs two cases at a time on one thread each; about 25 minutes on 2 cores.
#   bash tests/validation/rotating_cylinder.sh [OUT]     (default OUT = out/rotation)
# then: /usr/bin/python3 viz/plot_rotation.py OUT docs/figures
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=${1:-out/rotation}
CASES=${CASES:-"free_plain free_std free_scale free_gauss free_corrected free_total driven_plain_none driven_plain_scale driven_std_none driven_std_scale driven_corrected driven_total"}
mkdir -p "$OUT"
# Free: R = 50 Å, spacing 4 Å, omega R = 0.015 c_s (omega = 0.0196 rad/ps), elastic, dt 0.01 ps.
FREE="--set mode=free --set radius=50 --set spacing=4 --set dt=0.01 --set revolutions=2 --set elastic=true --set vtk_every=16000"
# Driven: R = 30 Å, core 10 Å, Al spacing 2.5576 Å, omega R = 0.015 c_s, saitoh2010 (elastic-plastic).
DRIVEN="--set mode=driven --set radius=30 --set core_radius=10 --set revolutions=3"
args() {
  case $1 in
    free_plain) echo "$FREE --set correction=none --set torque=none" ;;
    free_std) echo "$FREE --set correction=gradient --set torque=none" ;;
    free_scale) echo "$FREE --set correction=gradient --set torque=scale" ;;
    free_gauss) echo "$FREE --set correction=gradient --set torque=gauss" ;;
    free_corrected) echo "$FREE --set correction=full" ;;
    free_total) echo "$FREE --set formulation=total" ;;
    driven_plain_none) echo "$DRIVEN --set correction=none --set torque=none" ;;
    driven_plain_scale) echo "$DRIVEN --set correction=none --set torque=scale" ;;
    driven_std_none) echo "$DRIVEN --set correction=gradient --set torque=none" ;;
    driven_std_scale) echo "$DRIVEN --set correction=gradient --set torque=scale" ;;
    driven_corrected) echo "$DRIVEN --set correction=full" ;;
    driven_total) echo "$DRIVEN --set formulation=total" ;;
    *) echo "unknown case $1" >&2; exit 2 ;;
  esac
}
run_case() {
  local c=$1
  # shellcheck disable=SC2046
  if ./build/mdsph run scenes/rotating_cylinder.lua --out "$OUT/$c" --overwrite --threads 1 $(args "$c") \
      > "$OUT/$c.log" 2>&1; then
    echo "$c: done ($(grep -o 'loop time [0-9.]* s' "$OUT/$c.log"))"
  else
    echo "$c: stopped with exit $? ($(tail -1 "$OUT/$c.log"))"
  fi
}
export -f run_case args
export OUT FREE DRIVEN
printf '%s\n' $CASES | xargs -P 2 -I{} bash -c 'run_case {}'
