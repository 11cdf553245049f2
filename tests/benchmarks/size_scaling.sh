#!/usr/bin/env bash
# Size scaling: cost per particle-step and memory per particle from 1e4 to 1e6 particles, one
# thread, with CellBinner's spatial sort (sort_every = 1) and without it
# (sort_every = 0, the default), for
#   - the LJ aluminium crystal (bench_lj.lua, 300 K, skin 1 Å): 14, 30, 63 fcc cells per edge
#     = 10,976, 108,000, 1,000,188 atoms, created in lattice order;
#   - the same crystal with the atoms put in random order after creation (bench_lj.lua
#     shuffle=true: the same system, the same velocity per id), which is what sorting is for;
#   - the TLSPH block (bench_sph.lua formulation=total, J2 saitoh2010, compressed): 22, 46, 100
#     particles per edge = 10,648, 97,336, 1,000,000.
# ns/particle-step is mdsph's loop time (steps 1..N, setup and step 0 excluded) per particle and
# step; MB is the peak resident memory (/usr/bin/time %M), B/particle that over the particles.
# The goal of issue 13: ns per particle-step within 1.3x from 1e4 to 1e6.
# usage: bash tests/benchmarks/size_scaling.sh [BUILD_DIR] [REPEATS]
#   env: LJ_STEPS (default 40), SPH_STEPS (default 20), SIZES (default "small medium large"),
#        BENCH_CPU (core to pin to, default 0; none = no pinning)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
repeats=${2:-1}
lj_steps=${LJ_STEPS:-40}
sph_steps=${SPH_STEPS:-20}
sizes=${SIZES:-small medium large}
# shellcheck source=tests/benchmarks/common.sh
source "$here/common.sh"
bench_init "$build"
bench_header "mdsph size scaling"
echo "load:    $(uptime | sed 's/.*load average/load average/')"
echo "runs:    LJ $lj_steps steps, TLSPH $sph_steps steps, 1 thread (pinned to core ${BENCH_CPU:-0}), best of $repeats"
echo

# run LABEL N SCENE ARGS...: best loop cost of REPEATS runs, with its peak memory.
run() {
  local label=$1 n=$2 scene=$3 r ns mem wall best_ns="" best_mem="" best_wall="" builds=""
  shift 3
  for ((r = 1; r <= repeats; ++r)); do
    OMP_NUM_THREADS=1 /usr/bin/time -f '%M %e' -o "$tmp/time" "${pin[@]}" "$mdsph" run "$scene" \
      --out "$tmp/run" --overwrite --threads 1 "$@" >"$tmp/out" 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
    ns=$(sed -n 's/^loop time [0-9.]* s, \([0-9.]*\) ns per particle-step.*/\1/p' "$tmp/out")
    read -r mem wall < <(tail -n1 "$tmp/time")
    if [[ -z $best_ns ]] || awk -v a="$ns" -v b="$best_ns" 'BEGIN { exit !(a < b) }'; then
      best_ns=$ns best_mem=$mem
      builds=$(sed -n 's/.* \([0-9]*\) neighbour-list builds$/\1/p' "$tmp/out")
      best_wall=$wall
    fi
    rm -rf "$tmp/run"
  done
  awk -v l="$label" -v n="$n" -v ns="$best_ns" -v kb="$best_mem" -v b="$builds" -v s="$best_wall" \
    'BEGIN { printf "| %-28s | %9d | %8.1f | %7.0f | %6.0f | %6s | %7.2f |\n", l, n, ns, kb / 1024, kb * 1024 / n, b, s }'
}

echo "| case                         | particles | ns/p-step |      MB | B/part | builds |  wall s |"
echo "|------------------------------|-----------|-----------|---------|--------|--------|---------|"
for size in $sizes; do
  case $size in
    small) cells=14 edge=22 ;;
    medium) cells=30 edge=46 ;;
    large) cells=63 edge=100 ;;
    *) echo "unknown size $size (small, medium, large)" >&2; exit 1 ;;
  esac
  atoms=$((4 * cells * cells * cells)) parts=$((edge * edge * edge))
  lj=("$here/bench_lj.lua" --set cells=$cells --set steps=$lj_steps)
  run "LJ lattice order, sorted" $atoms "${lj[@]}" --set sort_every=1
  run "LJ lattice order, unsorted" $atoms "${lj[@]}" --set sort_every=0
  run "LJ shuffled, sorted" $atoms "${lj[@]}" --set shuffle=true --set sort_every=1
  run "LJ shuffled, unsorted" $atoms "${lj[@]}" --set shuffle=true --set sort_every=0
  sph=("$here/bench_sph.lua" --set formulation=total --set n=$edge --set steps=$sph_steps)
  run "TLSPH block, sorted" $parts "${sph[@]}" --set sort_every=1
  run "TLSPH block, unsorted" $parts "${sph[@]}" --set sort_every=0
done
echo
echo "(ns/p-step: loop time per particle and step, steps 1..N; wall s: the whole run, with"
echo " loading, set-up (first sort, TLSPH reference pairs) and step 0 (first neighbour list);"
echo " builds: neighbour-list builds in all, step 0 included)"
