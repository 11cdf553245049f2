#!/usr/bin/env bash
# The main job: install what is missing, build, and run the headline scene.
# Writes out/lj_crystal/: particles.pvd, particles_NNNNNN.vtu, history.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
bash .ci/build.sh
./build/mdsph run scenes/lj_crystal.lua --out out/lj_crystal
/usr/bin/python3 viz/check_vtu.py out/lj_crystal/particles.pvd
