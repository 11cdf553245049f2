#!/usr/bin/env bash
# Hertz contact validation run (docs/physics.md §11.4): scenes/hertz.lua, then the force-depth
# curve against P = (4/3) E* R^(1/2) d^(3/2) as a table and a PNG.
# usage: [THREADS=2] bash tests/validation/hertz.sh [BUILD_DIR] [OUT_DIR] [--set k=v ...]
# Takes ~4 minutes on 2 cores at the scene's defaults. Writes OUT_DIR/hertz.png.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/hertz}
shift $(($# > 2 ? 2 : $#))
mdsph="$build/mdsph"
[[ -x $mdsph ]] || { echo "no mdsph in $build: build it first (bash .ci/build.sh)" >&2; exit 1; }
"$mdsph" run "$root/scenes/hertz.lua" --out "$out" --overwrite --threads "${THREADS:-2}" "$@"
/usr/bin/python3 "$root/viz/plot_hertz.py" "$out" "$out/hertz.png"
