#!/usr/bin/env bash
# One command from MD to SPH material (docs/results.md "Calibration"): the MD tension curve of
# scenes/tension_md.lua, the J2 fit (`mdsph calibrate`: Table 1 and a Lua material file), the
# SPH tension check run with the fitted material, and the MD-vs-SPH plot. About a minute.
#   bash tests/validation/calibration.sh [OUT] [HARDENING]   (default out/calibration swift)
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=${1:-out/calibration}
HARD=${2:-swift}
mkdir -p "$OUT"
./build/mdsph run scenes/tension_md.lua --out "$OUT/md" --overwrite > "$OUT/md.log" 2>&1
# Both readings of the curve: the paper's (Table 1) and the consistent 3D material.
for conv in paper consistent; do
  mkdir -p "$OUT/$conv"
  ./build/mdsph calibrate "$OUT/md/history.csv" --hardening "$HARD" --convention "$conv" \
    --material "$OUT/$conv/material.lua" | tee "$OUT/$conv/table1.md"
  ./build/mdsph run scenes/tension_sph.lua --out "$OUT/$conv/sph" --overwrite --set strain=0.04 \
    --set material="$OUT/$conv/material.lua" --lua-path "$OUT/$conv" > "$OUT/$conv/sph.log" 2>&1
  /usr/bin/python3 viz/plot_calibration.py "$OUT/md" "$OUT/$conv/sph" "$OUT/$conv/calibration.png" \
    --material "$OUT/$conv/material.lua" | tee -a "$OUT/$conv/table1.md"
done
