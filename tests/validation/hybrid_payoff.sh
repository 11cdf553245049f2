#!/usr/bin/env bash
# Hybrid pay-off study (docs/hybrid-payoff.md): what the graded hybrid buys against full MD. The
# nanoindentation of scenes/nanoindent.lua, run once per case; the cases differ only in the model:
#   md          full MD (full_md=true)
#   l1          hybrid, one SPH particle per atom (levels=1)
#   graded      hybrid, SPH particles graded over 3 levels (levels=3)
#   graded_mts  the same with multiple time stepping (levels=3, mts=true)
# Sizes (the same for every case):
#   SIZE=paper20 (default)  20 x 20 cells, thickness 150 Å, R = 30 Å, K = 10 eV/Å³, 0.5 Å/ps,
#                           DURATION ps (default 20, 22 reaches the first load drop; the demo preset's gap 2 Å and relax 3 ps apply,
#                           so contact is at 4 ps and the depth at the end is 0.5 (DURATION - 4) Å)
#   SIZE=scale              80 x 80 cells, thickness 300 Å, R = 100 Å; the md case runs only MD_STEPS
#                           steps (default 200; 0 = the whole DURATION) to time it, and the costs are
#                           compared per step
#   SIZE=demo               the scene's demo slab (10 x 10 cells, no thickness set): quick checks
# VTU output is off (VTK_EVERY=0) so that the loop times are the model's cost. Each case writes
# OUT_DIR/<case>/ (history.csv), OUT_DIR/<case>.log (the run log), OUT_DIR/<case>.cmd (the exact
# mdsph command) and OUT_DIR/<case>.loadavg (/proc/loadavg before and after), and
# OUT_DIR/hybrid_payoff.cmd keeps this script's command line for the report. Then
# viz/hybrid_payoff.py writes the pay-off report REPORT (default OUT_DIR/hybrid-payoff.md) and the
# force-depth plot PLOT (default OUT_DIR/hybrid_payoff.png), and says whether the goal
# "graded_mts wall time <= 0.2 of md with |dC| <= 5 %" is met.
# Trailing arguments (--set k=v, --steps N) go to every case after the script's own (the last
# --set wins). The runs of docs/hybrid-payoff.md (2026-12-16, about 35 minutes on 2 cores):
#   REPORT=docs/hybrid-payoff.md PLOT=docs/figures/hybrid_payoff.png DURATION=11 CASES=l1 \
#     bash tests/validation/hybrid_payoff.sh build out/hybrid_payoff
#   REPORT=docs/hybrid-payoff.md PLOT=docs/figures/hybrid_payoff.png DURATION=22 \
#     CASES="md graded_mts graded" bash tests/validation/hybrid_payoff.sh build out/hybrid_payoff
#   SIZE=scale CASES="md graded_mts" bash tests/validation/hybrid_payoff.sh build \
#     out/hybrid_payoff_scale --steps 300
# Those runs used the recommended scheme of that date, lj_consistent without atom partners; to
# repeat them now, add --set material=lj_consistent --set atom_partners=false (the scheme since
# 2026-12-22 is lj_cubic with atom partners: docs/results.md, "The cubic SPH solid under the
# indenter").
#   adaptive    the adaptive hybrid (adaptive=true: the MD region bounded in x and z too, SPH
#               shells graded in all three directions, mts; docs/user-guide.md "An adaptive
#               hybrid slab")
# SIZE=sweep measures cost against size instead: full MD and the adaptive hybrid at four sizes
# (20 x 20 cells / 150 Å / R = 30 Å, 40 x 40 / 200 / 50, 60 x 60 / 250 / 75, 80 x 80 / 300 / 100),
# each model timed over STEPS steps (default 300; the first steps of the run, before contact: a
# model's cost per step does not depend on the contact) with the MD region sized for the whole
# DURATION, the two models alternating, ROUNDS rounds (default 2, the best round counts), then
# viz/payoff_scaling.py writes the table and the log-log plot of cost against size with the
# fitted growth exponents (REPORT, PLOT: default OUT_DIR/payoff-scaling.md, .png). SIZES="..."
# picks sizes by index (1-4).
# usage: [THREADS=2] [CASES="md l1 graded graded_mts adaptive"] [SIZE=paper20|scale|demo|sweep] [DURATION=20]
#        [MD_STEPS=200] [VTK_EVERY=0] [REPORT=...] [PLOT=...] (CASES="" only redoes the report)
#        bash tests/validation/hybrid_payoff.sh [BUILD_DIR] [OUT_DIR] [--set k=v ...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
# The command that regenerates the report: the variables set here, the script and its arguments.
invocation=""
for v in THREADS CASES SIZE DURATION MD_STEPS VTK_EVERY REPORT PLOT STEPS ROUNDS SIZES; do
  [[ -v $v ]] && invocation+="$v=$(printf %q "${!v}") "
done
invocation+=$(printf '%q ' bash "$0" "$@")
invocation=${invocation% }
build=${1:-$root/build}
out=${2:-$root/out/hybrid_payoff}
shift $(($# > 2 ? 2 : $#))
mdsph="$build/mdsph"
scene="$root/scenes/nanoindent.lua"
[[ -x $mdsph ]] || { echo "no mdsph in $build: build it first (bash .ci/build.sh)" >&2; exit 1; }
threads=${THREADS:-2}
cases=${CASES-md l1 graded graded_mts}
size=${SIZE:-paper20}
duration=${DURATION:-20}
md_steps=${MD_STEPS:-200}
report=${REPORT:-$out/hybrid-payoff.md}
plot=${PLOT:-$out/hybrid_payoff.png}
mkdir -p "$out"
# A report-only call (CASES="") keeps the command of the call that made the runs.
if [[ -n $cases ]]; then
  echo "$invocation" >"$out/hybrid_payoff.cmd"
elif [[ -f $out/hybrid_payoff.cmd ]]; then
  invocation=$(<"$out/hybrid_payoff.cmd")
fi

# The model of each case and the size common to all, as k=v lists.
declare -A model=(
  [md]="full_md=true"
  [l1]="levels=1"
  [graded]="levels=3"
  [graded_mts]="levels=3 mts=true"
  [adaptive]="adaptive=true"
)
common="K=10 speed=0.5 duration=$duration vtk_every=${VTK_EVERY:-0}"
case $size in
  paper20) common="cells_x=20 cells_z=20 thickness=150 radius=30 $common" ;;
  scale) common="cells_x=80 cells_z=80 thickness=300 radius=100 $common" ;;
  demo | sweep) ;;
  *) echo "unknown SIZE '$size'; valid: paper20 scale demo sweep" >&2; exit 2 ;;
esac

if [[ $size == sweep ]]; then
  sizes=("20 150 30" "40 200 50" "60 250 75" "80 300 100")
  steps=${STEPS:-300}
  rounds=${ROUNDS:-2}
  report=${REPORT:-$out/payoff-scaling.md}
  plot=${PLOT:-$out/payoff_scaling.png}
  picks=${SIZES:-1 2 3 4}
  runs=()
  for k in $picks; do
    read -r cells thick radius <<<"${sizes[$((k - 1))]}"
    for ((r = 1; r <= rounds; r++)); do
      for c in md adaptive; do
        name="s${cells}_${c}_r$r"
        args=(run "$scene" --out "$out/$name" --overwrite --threads "$threads" --steps "$steps")
        for kv in cells_x=$cells cells_z=$cells thickness=$thick radius=$radius $common ${model[$c]}; do
          args+=(--set "$kv")
        done
        args+=("$@")
        printf '%q ' "$mdsph" "${args[@]}" >"$out/$name.cmd"; echo >>"$out/$name.cmd"
        cat /proc/loadavg >"$out/$name.loadavg"
        "$mdsph" "${args[@]}" >"$out/$name.log" 2>&1 || { echo "$name failed: see $out/$name.log"; exit 1; }
        cat /proc/loadavg >>"$out/$name.loadavg"
        echo "$name: $(grep -E '^loop time' "$out/$name.log")"
        runs+=("$out/$name")
      done
    done
  done
  mkdir -p "$(dirname "$report")" "$(dirname "$plot")"
  /usr/bin/python3 "$root/viz/payoff_scaling.py" "${runs[@]}" --out "$report" --plot "$plot" \
    --command "$invocation"
  exit
fi

for c in $cases; do
  [[ -v "model[$c]" ]] || { echo "unknown case '$c'; valid: ${!model[*]}" >&2; exit 2; }
  args=(run "$scene" --out "$out/$c" --overwrite --threads "$threads")
  for kv in $common ${model[$c]}; do args+=(--set "$kv"); done
  # Full MD at scale is timed over MD_STEPS steps, unless the command line gives --steps.
  [[ $size == scale && $c == md && $md_steps != 0 && " $* " != *" --steps "* ]] && args+=(--steps "$md_steps")
  args+=("$@")
  printf '%q ' "$mdsph" "${args[@]}" >"$out/$c.cmd"; echo >>"$out/$c.cmd"
  cat /proc/loadavg >"$out/$c.loadavg"
  "$mdsph" "${args[@]}" >"$out/$c.log" 2>&1 || { echo "case $c failed (exit $?): see $out/$c.log"; tail -3 "$out/$c.log"; continue; }
  cat /proc/loadavg >>"$out/$c.loadavg"
  echo "$c: $(grep -E '^loop time' "$out/$c.log")"
done

runs=()
for c in md l1 graded graded_mts; do [[ -f $out/$c/history.csv ]] && runs+=("$out/$c"); done
((${#runs[@]})) || { echo "no runs in $out to report on" >&2; exit 1; }
mkdir -p "$(dirname "$report")" "$(dirname "$plot")"
/usr/bin/python3 "$root/viz/hybrid_payoff.py" "${runs[@]}" --reference md --out "$report" --plot "$plot" \
  --command "$invocation"
