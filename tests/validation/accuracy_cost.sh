#!/usr/bin/env bash
# What accuracy costs in time (issue 17): runs every study of viz/accuracy_cost/study_*.py with
# `mdsph batch`, and writes the report with its figures and the recommendations table.
# usage: bash tests/validation/accuracy_cost.sh [--quick] [--only STUDY,...] [--build DIR] [--out DIR]
#   full (default): docs/accuracy-cost.md and docs/figures/accuracy-cost/*.png; runs in out/accuracy-cost
#   --quick: small sizes (a few minutes, CI): OUT/accuracy-cost.md and OUT/figures/, OUT default
#            out/accuracy-cost-quick; docs/ is not touched
#   --only: a comma-separated list of study names (md_dt, ...); in full mode the report of a
#           part of the studies goes to OUT/accuracy-cost.md and OUT/figures/, not docs/ (the
#           report in docs/ always holds every study, all from one invocation)
#   --build: the build folder holding mdsph (default build)
#   --out: the folder of the runs (OUT/STUDY/SERIES/row_NNN, OUT/STUDY/points.csv)
# Exit status: 0 when every check passed, 1 when a check failed, 2 for bad arguments.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root"
quick=0 only="" build=build out=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --quick) quick=1 ;;
    --only) only=${2:?--only needs a list of studies}; shift ;;
    --build) build=${2:?--build needs a folder}; shift ;;
    --out) out=${2:?--out needs a folder}; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "accuracy_cost.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
mdsph="$build/mdsph"
[[ -x $mdsph ]] || { echo "accuracy_cost.sh: no mdsph in $build: build it first (bash .ci/build.sh)" >&2; exit 2; }
py=/usr/bin/python3
[[ -x $py ]] || { echo "accuracy_cost.sh: needs $py with numpy and matplotlib" >&2; exit 2; }
args=(--mdsph "$mdsph")
if [[ $quick == 1 ]]; then
  out=${out:-out/accuracy-cost-quick}
  args+=(--quick --out "$out" --report "$out/accuracy-cost.md" --figures "$out/figures")
elif [[ -n $only ]]; then
  out=${out:-out/accuracy-cost}
  args+=(--out "$out" --report "$out/accuracy-cost.md" --figures "$out/figures")
else
  out=${out:-out/accuracy-cost}
  args+=(--out "$out" --report docs/accuracy-cost.md --figures docs/figures/accuracy-cost)
fi
[[ -n $only ]] && args+=(--only "$only")
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
exec nice -n "${NICE:-0}" "$py" viz/accuracy_cost/run.py "${args[@]}"
