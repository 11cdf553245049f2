#!/usr/bin/env bash
# SPH cost benchmark: time per particle-step of the elastic-plastic SPH block (about 10,000
# particles, J2 with Swift hardening), one thread, with the mean neighbour count and the cost per
# neighbour and per pair. Yardsticks (quoted by the project, same kind of machine, one core):
# LAMMPS MACHDYN smd/tlsph 3D J2 aluminium block, 10k particles, 29 neighbours: 2.5 us per
# particle-step (86 ns per neighbour); PySPH 2D elastic plate: 4.2 us. Debian's LAMMPS has no
# MACHDYN package, so it cannot be run side by side here.
# usage: bash tests/benchmarks/sph_block.sh [BUILD_DIR] [REPEATS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
repeats=${2:-3}
# shellcheck source=tests/benchmarks/common.sh
source "$here/common.sh"
bench_init "$build"
bench_header "mdsph SPH block benchmark"
echo "system:  22^3 = 10,648 SPH particles, spacing 2.5576 Å, saitoh2010 J2 (Swift), 200 steps of 1 fs,"
echo "         compressed at 0.25/ps (yields from ~0.12 ps), 1 thread (pinned to core ${BENCH_CPU:-0})"
echo
printf '%-22s %12s %12s %14s %12s\n' "case" "ns/part-step" "neighbours" "ns/neighbour" "ns/pair"
for case in "updated cubic_spline 1.3" "updated cubic_spline 1.2" "updated wendland_c2 1.3" \
  "total cubic_spline 1.3"; do
  read -r formulation kernel hf <<<"$case"
  bench_best "$repeats" "$mdsph" run "$here/bench_sph.lua" --out "$tmp/run" --overwrite --threads 1 \
    --set kernel="$kernel" --set h_factor="$hf" --set formulation="$formulation"
  nb=$(sed -n 's/^neighbours per particle within the cutoff .*: \([0-9.]*\)$/\1/p' "$tmp/best")
  awk -v c="${formulation:0:1} $kernel h=$hf" -v ns="$best" -v nb="$nb" \
    'BEGIN { printf "%-22s %12.1f %12.1f %14.1f %12.1f\n", c, ns, nb, ns / nb, 2 * ns / nb }'
  if [[ $kernel == cubic_spline && $hf == 1.3 ]]; then cp "$tmp/best" "$tmp/main_$formulation"; fi
done
echo
echo "(best of $repeats runs each; u = updated Lagrangian (SPHDensity + SPHStress + SPHForce, plain"
echo " velocity gradient), t = total Lagrangian (TLSPH, hourglass control);"
echo " ns/neighbour = ns per particle-step / mean neighbours within 2h)"
echo "MACHDYN yardstick: 2500 ns per particle-step at 29 neighbours = 86 ns/neighbour; target half."
echo
for formulation in updated total; do
  echo "--- per-engine timing, $formulation, cubic spline h = 1.3 dx ---"
  sed -n '/^per-engine timing/,/^neighbours/p' "$tmp/main_$formulation"
done
