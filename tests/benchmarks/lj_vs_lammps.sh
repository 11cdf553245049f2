#!/usr/bin/env bash
# Time mdsph against LAMMPS on the same 32,000-atom Lennard-Jones aluminium fcc crystal
# (20x20x20 cells, 200 NVE steps, dt 1 fs, skin 1 Å, single thread). See README.md here.
#
#   bash tests/benchmarks/lj_vs_lammps.sh [BUILD_DIR] [REPEATS]
#
# BUILD_DIR  mdsph build folder (default: <repo>/build; built in Release if it has no mdsph)
# REPEATS    runs of each code, alternating mdsph, lmp, mdsph, lmp, ... (default 3)
# Environment: LMP (LAMMPS executable, default lmp), BENCH_CPU (core to pin both codes to,
# default 0; "none" to not pin), BENCH_CELLS (default 20) and
# BENCH_STEPS (default 200) for quick tries on a smaller system.
set -euo pipefail

die() { echo "lj_vs_lammps: error: $*" >&2; exit 1; }

SCRIPT_DIR=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd -P)
REPO_ROOT=$(cd -- "$SCRIPT_DIR/../.." && pwd -P)
SCENE="$SCRIPT_DIR/bench_lj.lua"
LMP_INPUT="$SCRIPT_DIR/in.bench_lj"

BUILD_DIR=${1:-"$REPO_ROOT/build"}
REPEATS=${2:-3}
CELLS=${BENCH_CELLS:-20}
STEPS=${BENCH_STEPS:-200}
LMP=${LMP:-lmp}
# Both codes run pinned to the same core (BENCH_CPU, default 0): the cores of a shared machine
# can differ in speed, which otherwise dominates the ratio. BENCH_CPU=none disables pinning.
BENCH_CPU=${BENCH_CPU:-0}
PIN=()
if [[ $BENCH_CPU != none ]] && command -v taskset >/dev/null 2>&1; then PIN=(taskset -c "$BENCH_CPU"); fi
[[ $# -le 2 ]] || die "usage: bash $0 [BUILD_DIR] [REPEATS]"
[[ $REPEATS =~ ^[1-9][0-9]*$ ]] || die "REPEATS must be a positive integer, got '$REPEATS'"
[[ $CELLS =~ ^[1-9][0-9]*$ ]] || die "BENCH_CELLS must be a positive integer, got '$CELLS'"
[[ $STEPS =~ ^[1-9][0-9]*$ ]] || die "BENCH_STEPS must be a positive integer, got '$STEPS'"
[[ -f $SCENE && -f $LMP_INPUT ]] || die "missing $SCENE or $LMP_INPUT"
mkdir -p -- "$BUILD_DIR" 2>/dev/null || die "cannot create build folder $BUILD_DIR"
BUILD_DIR=$(cd -- "$BUILD_DIR" && pwd -P)
MDSPH="$BUILD_DIR/mdsph"
NATOMS=$((4 * CELLS * CELLS * CELLS))

# --- programs -------------------------------------------------------------------------------
command -v "$LMP" >/dev/null 2>&1 ||
  die "LAMMPS executable '$LMP' not found (install the Debian package 'lammps' or set LMP=/path/to/lmp)"
LMP=$(command -v "$LMP")
LMP_HELP=$(cd /tmp && "$LMP" -h 2>/dev/null) || true
grep -q 'lj/cut/opt' <<<"$LMP_HELP" ||
  die "$LMP has no pair style lj/cut/opt (the OPT package, needed for '-sf opt')"

if [[ ! -x $MDSPH ]]; then
  echo "lj_vs_lammps: $MDSPH not found; building mdsph (Release) in $BUILD_DIR ..." >&2
  command -v cmake >/dev/null 2>&1 || die "mdsph is not built and cmake is not installed"
  command -v ninja >/dev/null 2>&1 || die "mdsph is not built and ninja is not installed"
  if [[ -f $BUILD_DIR/CMakeCache.txt ]]; then
    ninja -C "$BUILD_DIR" >&2 || die "building mdsph failed"
  else
    { cmake -S "$REPO_ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release &&
      ninja -C "$BUILD_DIR"; } >&2 || die "building mdsph failed"
  fi
  [[ -x $MDSPH ]] || die "the build finished but $MDSPH does not exist"
fi
if [[ -f $BUILD_DIR/CMakeCache.txt ]]; then
  BUILD_TYPE=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")
  [[ $BUILD_TYPE == Release ]] ||
    echo "lj_vs_lammps: warning: $BUILD_DIR is a '${BUILD_TYPE:-no type}' build, not Release" >&2
fi

TMP=$(mktemp -d "${TMPDIR:-/tmp}/lj_vs_lammps.XXXXXX")
cleanup() { rm -rf -- "$TMP"; }
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# --- machine --------------------------------------------------------------------------------
LMP_VERSION=$(sed -n 's/^Large-scale.*Simulator - //p' <<<"$LMP_HELP" | head -n1)
CPU_MODEL=$(lscpu 2>/dev/null | sed -n 's/^Model name:[[:space:]]*//p' | head -n1)
echo "=== mdsph vs LAMMPS: Lennard-Jones Al fcc crystal ==="
echo "date:     $(date '+%Y-%m-%d %H:%M:%S %Z')"
echo "machine:  ${CPU_MODEL:-unknown CPU}, nproc $(nproc), $(uname -sr)"
echo "mdsph:    $("$MDSPH" --version 2>/dev/null | head -n1) ($MDSPH, git $(git -C "$REPO_ROOT" \
  rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$REPO_ROOT" diff --quiet HEAD -- \
  2>/dev/null || echo ', uncommitted changes'))"
echo "LAMMPS:   ${LMP_VERSION:-unknown version} ($LMP -sf opt, pair lj/cut/opt)"
echo "system:   $NATOMS atoms (${CELLS}^3 fcc cells, a0 4.05996 Å, periodic), LJ eps 0.392 eV" \
  "sigma 2.620 Å rc 6.55 Å shifted,"
echo "          300 K start, dt 1 fs, skin 1 Å, $STEPS NVE steps, 1 thread each," \
  "$REPEATS repeats alternating"
echo

# --- runs -----------------------------------------------------------------------------------
# Per-atom-step cost from each program's own timer of its run loop:
#   mdsph: "loop time X s, Y ns per particle-step" (Y = X / (atoms * steps); X times the
#          STEPS steps; setup, the first neighbour list and the step-0 forces not included);
#   LAMMPS: "Loop time of X" (the STEPS steps; setup and the initial forces not included),
#          converted here to X / (atoms * steps).
ns_per_atom_step() { awk -v t="$1" -v n="$NATOMS" -v s="$STEPS" 'BEGIN { printf "%.1f", t * 1e9 / (n * s) }'; }

md_ns=() lmp_ns=() ratios=()
for ((r = 1; r <= REPEATS; ++r)); do
  out="$TMP/mdsph_$r"
  mkdir -p "$out"
  if ! OMP_NUM_THREADS=1 "${PIN[@]}" "$MDSPH" run "$SCENE" --out "$out/run" --overwrite --threads 1 \
      --set cells="$CELLS" --set steps="$STEPS" >"$out/stdout" 2>"$out/stderr"; then
    cat "$out/stdout" "$out/stderr" >&2
    die "mdsph run $r failed"
  fi
  # "loop time X s, Y ns per particle-step (...)"
  read -r wall ns < <(sed -n 's/^loop time \([0-9.eE+-]*\) s, \([0-9.eE+-]*\) ns per particle-step.*/\1 \2/p' \
    "$out/stdout" | tail -n1) || true
  [[ -n ${ns:-} ]] || { cat "$out/stdout" >&2; die "no 'loop time X s, Y ns per particle-step' line in mdsph's output"; }
  md_ns+=("$ns")
  echo "repeat $r  mdsph   $(printf '%8.3f' "$wall") s  ${md_ns[-1]} ns/atom-step"

  out="$TMP/lmp_$r"
  mkdir -p "$out"
  if ! (cd "$out" && OMP_NUM_THREADS=1 "${PIN[@]}" "$LMP" -sf opt -nocite -log none -in "$LMP_INPUT" \
      -var cells "$CELLS" -var steps "$STEPS" >stdout 2>stderr); then
    cat "$out/stdout" "$out/stderr" >&2
    die "LAMMPS run $r failed"
  fi
  loop=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on 1 procs for .*/\1/p' "$out/stdout" | tail -n1)
  [[ -n $loop ]] || { cat "$out/stdout" >&2; die "no 'Loop time of X on 1 procs' line in LAMMPS' output"; }
  lmp_ns+=("$(ns_per_atom_step "$loop")")
  ratio=$(awk -v a="${md_ns[-1]}" -v b="${lmp_ns[-1]}" 'BEGIN { printf "%.2f", a / b }')
  ratios+=("$ratio")
  echo "repeat $r  LAMMPS  $(printf '%8.3f' "$loop") s  ${lmp_ns[-1]} ns/atom-step" \
    "  ratio mdsph/LAMMPS $ratio"
done

median() { printf '%s\n' "$@" | sort -g | awk -v fmt="${MEDIAN_FMT:-%.1f}" '{ v[NR] = $1 } END {
  printf fmt, NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
md_med=$(median "${md_ns[@]}")
lmp_med=$(median "${lmp_ns[@]}")
echo
echo "median of $REPEATS:  mdsph $md_med ns/atom-step   LAMMPS $lmp_med ns/atom-step" \
  "  ratio mdsph/LAMMPS $(awk -v a="$md_med" -v b="$lmp_med" 'BEGIN { printf "%.2f", a / b }')"
echo "median of the per-repeat ratios (each pair ran back to back): $(MEDIAN_FMT=%.2f median "${ratios[@]}")"

# --- details of one run each (the repeat closest to the median) --------------------------------
closest() {  # index (1-based) of the value closest to $1 among the rest
  local target=$1; shift
  printf '%s\n' "$@" | awk -v t="$target" '{ d = $1 - t; d = d < 0 ? -d : d
    if (NR == 1 || d < best) { best = d; k = NR } } END { print k }'
}
rm_=$(closest "$md_med" "${md_ns[@]}")
rl_=$(closest "$lmp_med" "${lmp_ns[@]}")
echo
echo "--- mdsph timing of repeat $rm_ ---"
sed -n '/^per-engine timing/,/^loop time/p' "$TMP/mdsph_$rm_/stdout"
echo
echo "--- LAMMPS timing of repeat $rl_ ---"
sed -n '/^Loop time of/,/^Other/p' "$TMP/lmp_$rl_/stdout"
grep -E '^(Total # of neighbors|Ave neighs/atom|Neighbor list builds|Dangerous builds)' \
  "$TMP/lmp_$rl_/stdout" || true

# --- sanity check: the same physics -----------------------------------------------------------
# mdsph: last row of history.csv (step,time,kinetic,potential,total,temperature,...).
# LAMMPS: the thermo row of the last step (step temp pe ke etotal press, extensive).
hist="$TMP/mdsph_$rm_/run/history.csv"
[[ -f $hist ]] || die "mdsph wrote no $hist"
read -r md_step md_e md_t < <(tail -n1 "$hist" |
  awk -F, -v n="$NATOMS" '{ printf "%s %.8f %.3f\n", $1, $5 / n, $6 }')
md_e0=$(sed -n 2p "$hist" | awk -F, -v n="$NATOMS" '{ printf "%.8f", $5 / n }')
read -r l_step l_e l_t < <(awk -v s="$STEPS" -v n="$NATOMS" '
  /^ *Step +Temp +PotEng/ { on = 1; next }  /^Loop time/ { on = 0 }
  on && $1 == s { printf "%s %.8f %.3f\n", $1, $5 / n, $2 }' "$TMP/lmp_$rl_/stdout")
l_e0=$(awk -v n="$NATOMS" '/^ *Step +Temp +PotEng/ { getline; printf "%.8f", $5 / n; exit }' \
  "$TMP/lmp_$rl_/stdout")
[[ -n ${l_e:-} && -n ${md_e:-} ]] || die "could not read the final energies"
echo
echo "--- sanity check at step $STEPS (per atom; the two codes' random velocities differ) ---"
printf '%-8s  E_total(0) %.6f eV/atom  E_total(%s) %.6f eV/atom  T(%s) %.2f K\n' \
  mdsph "$md_e0" "$md_step" "$md_e" "$md_step" "$md_t"
printf '%-8s  E_total(0) %.6f eV/atom  E_total(%s) %.6f eV/atom  T(%s) %.2f K\n' \
  LAMMPS "$l_e0" "$l_step" "$l_e" "$l_step" "$l_t"
awk -v a="$md_e" -v b="$l_e" -v ta="$md_t" -v tb="$l_t" 'BEGIN {
  d = a - b; ad = d < 0 ? -d : d
  if (ad < 1e-3) verdict = "OK (energies agree within 1e-3 eV/atom)"
  else verdict = "WARNING: energies differ by more than 1e-3 eV/atom; the codes do not simulate the same system"
  printf "difference mdsph-LAMMPS: %+.2e eV/atom, %+.2f K  ->  %s\n", d, ta - tb, verdict
}'
