#!/usr/bin/env bash
# The nanoindentation visualisation scripts on a tiny run of scenes/nanoindent.lua:
# viz/plot_von_mises_map.py and viz/plot_indent_history.py must write non-empty PNG files;
# viz/paraview_von_mises.py (ParaView, not installed here) must at least compile.
# usage: viz_scripts.sh PATH/TO/mdsph SOURCE_DIR      (Python: $PYTHON, default /usr/bin/python3,
# which needs python3-vtk9, numpy and matplotlib)
set -uo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: $0 PATH/TO/mdsph SOURCE_DIR" >&2
  exit 2
fi
mdsph=$1
src=$2
py=${PYTHON:-/usr/bin/python3}
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail=0

die() {
  echo "FAIL: $*"
  exit 1
}

# check_png FILE: exists, non-empty, starts with the PNG signature.
check_png() {
  if [[ ! -s $1 ]]; then
    echo "FAIL: $1 missing or empty"
    fail=1
  elif [[ $(head -c 8 "$1" | od -An -tx1 | tr -d ' \n') != 89504e470d0a1a0a ]]; then
    echo "FAIL: $1 is not a PNG file"
    fail=1
  else
    echo "ok: $(basename "$1") ($(wc -c <"$1") bytes)"
  fi
}

[[ -x $mdsph ]] || die "mdsph binary '$mdsph' not found or not executable"
[[ -f $src/scenes/nanoindent.lua ]] || die "no $src/scenes/nanoindent.lua"
"$py" -c "import vtk, numpy, matplotlib" 2>/dev/null || die "$py lacks vtk (python3-vtk9), numpy or matplotlib"

run="$d/run"
# Output (stdout and stderr) kept only to show it if the run fails.
if ! out=$("$mdsph" run "$src/scenes/nanoindent.lua" --out "$run" --threads 1 --set cells_x=3 --set cells_z=3 \
  --set md_layers=4 --set sph_layers=4 --set fixed_layers=2 --set radius=6 --set gap=0.2 --set speed=1.0 --set relax=0.1 \
  --set duration=0.6 --set vtk_every=200 --set history_every=50 2>&1); then
  echo "FAIL: the tiny nanoindentation run ($mdsph run .../scenes/nanoindent.lua) failed; its output:"
  echo "$out"
  exit 1
fi
[[ -f $run/particles.pvd && -f $run/history.csv ]] || die "the run wrote no particles.pvd or history.csv in $run"

if ! out=$("$py" "$src/viz/plot_von_mises_map.py" "$run" "$d/map.png" 2>&1); then
  echo "FAIL: plot_von_mises_map.py (default times) exited non-zero:"
  echo "$out"
  fail=1
fi
check_png "$d/map.png"
if ! out=$("$py" "$src/viz/plot_von_mises_map.py" "$run" "$d/map_t.png" --times 0.2 0.6 --slab 1.5 --vmax 3 2>&1); then
  echo "FAIL: plot_von_mises_map.py --times 0.2 0.6 --slab 1.5 --vmax 3 exited non-zero:"
  echo "$out"
  fail=1
fi
check_png "$d/map_t.png"

if ! out=$("$py" "$src/viz/plot_indent_history.py" "$run" "$d/hist" 2>&1); then
  echo "FAIL: plot_indent_history.py exited non-zero:"
  echo "$out"
  fail=1
elif ! grep -q "max depth" <<<"$out"; then
  echo "FAIL: plot_indent_history.py printed no summary:"
  echo "$out"
  fail=1
fi
check_png "$d/hist_stress.png"
check_png "$d/hist_force.png"
if ! out=$("$py" "$src/viz/plot_indent_history.py" "$run" "$d/cmp" --compare "$run" --label A --other-label B 2>&1); then
  echo "FAIL: plot_indent_history.py --compare exited non-zero:"
  echo "$out"
  fail=1
fi
check_png "$d/cmp_stress.png"
check_png "$d/cmp_force.png"

# Compile only (ParaView is not importable here); the byte code goes to the temp dir.
if ! out=$("$py" -c 'import py_compile, sys; py_compile.compile(sys.argv[1], cfile=sys.argv[2], doraise=True)' \
  "$src/viz/paraview_von_mises.py" "$d/paraview_von_mises.pyc" 2>&1); then
  echo "FAIL: viz/paraview_von_mises.py does not compile:"
  echo "$out"
  fail=1
else
  echo "ok: paraview_von_mises.py compiles"
fi

if [[ $fail -ne 0 ]]; then
  echo "viz scripts: FAILED"
  exit 1
fi
echo "viz scripts: all passed"
