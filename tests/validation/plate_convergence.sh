#!/usr/bin/env bash
# Plate-period convergence (docs/physics.md §11.2): run scenes/plate.lua at several resolutions
# and print the period of the tip oscillation against Euler-Bernoulli (107.1 ps), with the cost.
# usage: [FORMULATION=total|corrected|standard] [ALPHA=0.2] [HOURGLASS=10] [THREADS=2] [CASES="4 5 ..."] bash tests/validation/plate_convergence.sh [BUILD_DIR] [OUT_DIR]
# Writes OUT_DIR/plate_convergence.csv and one run folder per resolution. Takes ~10 minutes.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/plate_convergence}
mdsph="$build/mdsph"
[[ -x $mdsph ]] || { echo "no mdsph in $build: build it first (bash .ci/build.sh)" >&2; exit 1; }
mkdir -p "$out"
# spacing (Å) -> particles across t = 20 Å; dt from the SPH limit 0.3 h/c_L (h = 1.3 spacing).
cases=("4.0 0.01" "2.857142857142857 0.007" "2.0 0.005" "1.4285714285714286 0.0035" "1.0 0.0025")
# FORMULATION: "total" (TLSPH, total-Lagrangian with hourglass control), "corrected" (updated
# Lagrangian, kernel correction in the velocity gradient and the momentum equation, the
# consistent pair) or "standard" (updated Lagrangian, the paper's eq. 3, uncorrected).
formulation=${FORMULATION:-total}
case $formulation in
  total) sets=(--set formulation=total --set hourglass_stiffness="${HOURGLASS:-10}") ;;
  corrected) sets=(--set formulation=updated --set correction=full) ;;
  standard) sets=(--set formulation=updated --set correction=none) ;;
  *) echo "FORMULATION must be total, corrected or standard" >&2; exit 2 ;;
esac
alpha=${ALPHA:-0.2}  # artificial viscosity of the plate scene
# CASES: which of the resolutions to run (indices 0..4 into `cases`), all by default.
read -r -a pick <<<"${CASES:-0 1 2 3 4}"
hg=$([[ $formulation == total ]] && echo ", hourglass ${HOURGLASS:-10}" || true)
echo "# formulation: $formulation, alpha $alpha$hg; Euler-Bernoulli T1 = 107.1 ps" >"$out/plate_convergence.csv"
echo "spacing_A,particles_across,particles,dt_ps,period_ps,error_pct,wall_s" >>"$out/plate_convergence.csv"
for ci in "${pick[@]}"; do
  c=${cases[$ci]}
  read -r dx dt <<<"$c"
  dir="$out/dx_$dx"
  start=$(date +%s.%N)
  "$mdsph" run "$root/scenes/plate.lua" --out "$dir" --overwrite --threads "${THREADS:-2}" \
    --set spacing="$dx" --set dt="$dt" --set periods=1.35 "${sets[@]}" --set alpha="$alpha" >"$dir.log" 2>&1
  end=$(date +%s.%N)
  /usr/bin/python3 - "$dir" "$dx" "$dt" "$start" "$end" "$out/plate_convergence.csv" <<'PY'
import csv, re, sys
d, dx, dt, t0, t1, table = sys.argv[1:7]
rows = list(csv.DictReader(open(d + "/history.csv")))
t = [float(r["time[ps]"]) for r in rows]
y = [float(r["tip_y[A]"]) for r in rows]
c = []
for k in range(1, len(y)):
    a, b = y[k - 1] - y[0], y[k] - y[0]
    if a * b < 0:
        c.append(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b))
period = c[1] if len(c) > 1 else float("nan")
across = round(20.0 / float(dx))
import re
m = re.search(r": (\d+) particles,", open(d + ".log").read())
n = int(m.group(1)) if m else 0
err = 100 * (period / 107.1 - 1)
line = f"{float(dx):.4f},{across},{n},{dt},{period:.3f},{err:+.2f},{float(t1) - float(t0):.1f}"
print(line)
open(table, "a").write(line + "\n")
PY
done
echo "table: $out/plate_convergence.csv"
