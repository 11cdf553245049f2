#!/usr/bin/env bash
# Plate-period convergence (docs/PHYSICS.md §11.2): run scenes/plate.lua at several resolutions
# and print the period of the tip oscillation against Euler-Bernoulli (107.1 ps), with the cost.
# usage: [FORMULATION=corrected|standard] [ALPHA=0.2] [THREADS=2] bash tests/validation/plate_convergence.sh [BUILD_DIR] [OUT_DIR]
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
cases=("4.0 0.01" "2.857142857142857 0.007" "2.0 0.005" "1.4285714285714286 0.0035")
# FORMULATION: "corrected" (kernel correction in the velocity gradient and the momentum equation,
# the consistent pair) or "standard" (seed eq. 3, uncorrected).
formulation=${FORMULATION:-corrected}
corr=$([[ $formulation == corrected ]] && echo true || echo false)
alpha=${ALPHA:-0.2}  # artificial viscosity of the plate scene
echo "# formulation: $formulation, alpha $alpha; Euler-Bernoulli T1 = 107.1 ps" >"$out/plate_convergence.csv"
echo "spacing_A,particles_across,particles,dt_ps,period_ps,error_pct,wall_s" >>"$out/plate_convergence.csv"
for c in "${cases[@]}"; do
  read -r dx dt <<<"$c"
  dir="$out/dx_$dx"
  start=$(date +%s.%N)
  "$mdsph" run "$root/scenes/plate.lua" --out "$dir" --threads "${THREADS:-2}" \
    --set spacing="$dx" --set dt="$dt" --set periods=1.35 --set correction="$corr" --set alpha="$alpha" >"$dir.log" 2>&1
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
