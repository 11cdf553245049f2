#!/usr/bin/env bash
# Thread scaling and per-engine cost: LJ crystal, updated-Lagrangian SPH block, total-Lagrangian
# SPH block, and the coupled nanoindentation on the paper's 20 x 20-cell slab, each on 1 and on 2
# threads: ns per particle-step (best of REPEATS), the speed-up, and the per-engine table of the
# best 2-thread run.
#
#   bash tests/benchmarks/thread_scaling.sh [BUILD_DIR] [REPEATS]
#
# BASELINE=/path/to/other/mdsph: time that binary too, alternating with BUILD_DIR's run by run
# (same cases, same threads), and print the ratio new/baseline: the before/after of a change
# measured side by side on the same (noisy) machine. BASELINE_ROOT=/path/to/its/checkout: the
# baseline then runs that checkout's scene files (needed when the scenes gained parameters).
# CASES="lj sph tlsph hybrid" (default all) selects cases.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
repeats=${2:-3}
# shellcheck source=tests/benchmarks/common.sh
source "$here/common.sh"
bench_init "$build"
bench_header "mdsph thread scaling"
echo "load:    $(uptime | sed 's/.*load average/load average/')"
[[ -n ${BASELINE:-} ]] && echo "baseline: $BASELINE"
echo

declare -A args=(
  [lj]="$here/bench_lj.lua --set cells=20 --set steps=200"
  [sph]="$here/bench_sph.lua --set formulation=updated --set steps=100"
  [tlsph]="$here/bench_sph.lua --set formulation=total --set steps=100"
  [hybrid]="$root/scenes/nanoindent.lua --set cells_x=20 --set cells_z=20 --set duration=0.2 --set relax=0 --set vtk_every=0"
)
declare -A label=(
  [lj]="LJ crystal, 32,000 atoms"
  [sph]="SPH block updated, 10,648"
  [tlsph]="SPH block total (TLSPH), 10,648"
  [hybrid]="nanoindent 20x20 cells, 20,800"
)

# time_one BIN THREADS: ns per particle-step of one run of the current case into $ns (output kept
# in $tmp/last).
time_one() {
  local bin=$1 threads=$2 cpus=0 a=${args[$case]}
  [[ $threads -gt 1 ]] && cpus=0-$((threads - 1))
  [[ $bin != "$mdsph" && -n ${BASELINE_ROOT:-} ]] && a=${a//$root/$BASELINE_ROOT}
  rm -rf "$tmp/run"  # (not --overwrite: a BASELINE binary may predate it)
  # shellcheck disable=SC2086
  taskset -c "$cpus" "$bin" run $a --out "$tmp/run" --threads "$threads" \
    >"$tmp/last" 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
  ns=$(sed -n 's/^loop time [0-9.]* s, \([0-9.]*\) ns per particle-step.*/\1/p' "$tmp/last")
}

printf '%-32s %8s %12s %12s %9s' "case" "binary" "1 thread" "2 threads" "speed-up"
[[ -n ${BASELINE:-} ]] && printf ' %11s %11s' "new/base 1" "new/base 2"
echo "   (ns per particle-step, best of $repeats)"
for case in ${CASES:-lj sph tlsph hybrid}; do
  declare -A best=()
  for ((r = 1; r <= repeats; ++r)); do
    for threads in 1 2; do
      for which in new ${BASELINE:+base}; do
        bin=$mdsph
        [[ $which == base ]] && bin=$BASELINE
        time_one "$bin" "$threads"
        key=$which$threads
        if [[ -z ${best[$key]:-} ]] || awk -v a="$ns" -v b="${best[$key]}" 'BEGIN { exit !(a < b) }'; then
          best[$key]=$ns
          cp "$tmp/last" "$tmp/best_$which$threads"
        fi
      done
    done
  done
  for which in new ${BASELINE:+base}; do
    printf '%-32s %8s %12.1f %12.1f %8.2fx' "${label[$case]}" "$which" "${best[${which}1]}" \
      "${best[${which}2]}" "$(awk -v a="${best[${which}1]}" -v b="${best[${which}2]}" 'BEGIN { print a / b }')"
    if [[ -n ${BASELINE:-} && $which == new ]]; then
      printf ' %11.2f %11.2f' "$(awk -v a="${best[new1]}" -v b="${best[base1]}" 'BEGIN { print a / b }')" \
        "$(awk -v a="${best[new2]}" -v b="${best[base2]}" 'BEGIN { print a / b }')"
    fi
    echo
  done
  cp "$tmp/best_new2" "$tmp/table_$case"
  [[ -n ${BASELINE:-} ]] && cp "$tmp/best_base2" "$tmp/table_base_$case"
  unset best
done
echo
echo "load after: $(uptime | sed 's/.*load average/load average/')"
for case in ${CASES:-lj sph tlsph hybrid}; do
  echo
  echo "--- per-engine timing, ${label[$case]}, 2 threads (best run) ---"
  sed -n '/^per-engine timing/,/^loop time/p' "$tmp/table_$case"
  if [[ -n ${BASELINE:-} ]]; then
    echo "--- the same, baseline ---"
    sed -n '/^per-engine timing/,/^loop time/p' "$tmp/table_base_$case"
  fi
done
