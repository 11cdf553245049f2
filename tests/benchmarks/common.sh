# Shared by the mdsph benchmark scripts (sourced; needs `here` = this folder and `root` = the
# repository). bench_init BUILD_DIR sets `mdsph`, a temp dir `tmp` (removed on exit) and `pin`
# (taskset to core BENCH_CPU, default 0; BENCH_CPU=none to not pin). bench_header prints date,
# machine and version. bench_best REPEATS CMD... runs CMD (one thread) REPEATS times and sets
# `best` to the smallest "ns per particle-step" of its output, keeping that output in $tmp/best.
bench_init() {
  mdsph="$1/mdsph"
  [[ -x $mdsph ]] || { echo "no mdsph in $1: build it first (bash .ci/build.sh)" >&2; exit 1; }
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  pin=()
  if [[ ${BENCH_CPU:-0} != none ]] && command -v taskset >/dev/null 2>&1; then
    pin=(taskset -c "${BENCH_CPU:-0}")
  fi
}

bench_header() {
  echo "=== $1 ==="
  echo "date:    $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), nproc $(nproc)"
  echo "mdsph:   $("$mdsph" --version) (git $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo ?))"
}

bench_best() {
  local repeats=$1 r ns
  shift
  best=""
  for ((r = 1; r <= repeats; ++r)); do
    OMP_NUM_THREADS=1 "${pin[@]}" "$@" >"$tmp/out" 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
    ns=$(sed -n 's/^loop time [0-9.]* s, \([0-9.]*\) ns per particle-step.*/\1/p' "$tmp/out")
    if [[ -z $best ]] || awk -v a="$ns" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$ns
      cp "$tmp/out" "$tmp/best"
    fi
  done
}
