#!/usr/bin/env bash
# What angular-momentum accuracy costs (issue 5): time per particle-step of the free rotating
# cylinder (R = 50 Å, spacing 4 Å, 982 SPH particles, 0.1 revolution = 3,200 steps of 0.01 ps),
# one thread, for each formulation / fix, best of REPEATS, and the ratio to the standard scheme.
# usage: bash tests/benchmarks/rotation_cost.sh [BUILD_DIR] [REPEATS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
repeats=${2:-3}
mdsph="$build/mdsph"
[[ -x $mdsph ]] || { echo "no mdsph in $build: build it first (bash .ci/build.sh)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pin=()
if [[ ${BENCH_CPU:-0} != none ]] && command -v taskset >/dev/null 2>&1; then pin=(taskset -c "${BENCH_CPU:-0}"); fi
echo "=== mdsph rotation cost benchmark ==="
echo "date:    $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), nproc $(nproc)"
echo "mdsph:   $("$mdsph" --version) (git $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo ?))"
echo
printf '%-12s %14s %10s %18s\n' "variant" "ns/part-step" "vs std" "TorqueScaling %"
base=""
for v in "std --set torque=none" "scale --set torque=scale" "gauss --set torque=gauss" \
  "corrected --set formulation=corrected" "total --set formulation=total" \
  "plain --set l_correction=false"; do
  read -r name sets <<<"$v"
  best=""
  for ((r = 1; r <= repeats; ++r)); do
    # shellcheck disable=SC2086
    OMP_NUM_THREADS=1 "${pin[@]}" "$mdsph" run "$root/scenes/rotating_cylinder.lua" --out "$tmp/run" \
      --threads 1 --set mode=free --set radius=50 --set spacing=4 --set dt=0.01 --set elastic=true \
      --set revolutions=0.1 --set vtk_every=100000 $sets >"$tmp/out" 2>"$tmp/err" ||
      { cat "$tmp/err" >&2; exit 1; }
    ns=$(sed -n 's/^loop time [0-9.]* s, \([0-9.]*\) ns per particle-step.*/\1/p' "$tmp/out")
    if [[ -z $best ]] || awk -v a="$ns" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$ns
      cp "$tmp/out" "$tmp/best"
    fi
  done
  [[ -z $base ]] && base=$best
  share=$(sed -n 's/^TorqueScaling .* \([0-9.]*%\)$/\1/p' "$tmp/best")
  printf '%-12s %14.0f %10.2f %18s\n' "$name" "$best" "$(awk -v a="$best" -v b="$base" 'BEGIN { print a / b }')" "${share:--}"
done
