#!/usr/bin/env bash
# What angular-momentum accuracy costs: time per particle-step of the free rotating
# cylinder (R = 50 Å, spacing 4 Å, 982 SPH particles, 0.1 revolution = 3,200 steps of 0.01 ps),
# one thread, for each formulation / fix, best of REPEATS, and the ratio to the standard scheme.
# usage: bash tests/benchmarks/rotation_cost.sh [BUILD_DIR] [REPEATS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
repeats=${2:-3}
# shellcheck source=tests/benchmarks/common.sh
source "$here/common.sh"
bench_init "$build"
bench_header "mdsph rotation cost benchmark"
echo
printf '%-12s %14s %10s %18s\n' "variant" "ns/part-step" "vs std" "TorqueScaling %"
base=""
for v in "std --set torque=none --set correction=gradient" "scale --set torque=scale --set correction=gradient" "gauss --set torque=gauss --set correction=gradient" \
  "corrected --set correction=full" "total --set formulation=total" \
  "plain --set correction=none"; do
  read -r name sets <<<"$v"
  # shellcheck disable=SC2086
  bench_best "$repeats" "$mdsph" run "$root/scenes/rotating_cylinder.lua" --out "$tmp/run" --overwrite \
    --threads 1 --set mode=free --set radius=50 --set spacing=4 --set dt=0.01 --set elastic=true \
    --set revolutions=0.1 --set vtk_every=100000 $sets
  [[ -z $base ]] && base=$best
  share=$(sed -n 's/^TorqueScaling .* \([0-9.]*%\)$/\1/p' "$tmp/best")
  printf '%-12s %14.0f %10.2f %18s\n' "$name" "$best" "$(awk -v a="$best" -v b="$base" 'BEGIN { print a / b }')" "${share:--}"
done
