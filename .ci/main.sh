#!/usr/bin/env bash
# The main job: install what is missing, build, run the headline scene (the paper's
# nanoindentation, demo size, with the recommended scheme: scheme=recommended, the default) and
# draw its figures.
# Writes out/nanoindent/: particles.pvd, particles_NNNNNN.vtu, history.csv, von_mises.png,
# figures_stress.png, figures_force.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
bash .ci/build.sh
./build/mdsph run scenes/nanoindent.lua --out out/nanoindent --overwrite
/usr/bin/python3 viz/check_vtu.py out/nanoindent/particles.pvd
scheme="scheme=recommended: bridge B + ghost=current, TLSPH side with atom partners, lj_cubic"
/usr/bin/python3 viz/plot_von_mises_map.py out/nanoindent out/nanoindent/von_mises.png --label "$scheme"
/usr/bin/python3 viz/plot_indent_history.py out/nanoindent out/nanoindent/figures --label "$scheme"
