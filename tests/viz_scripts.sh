#!/usr/bin/env bash
# The visualisation scripts on tiny runs: viz/plot_von_mises_map.py and viz/plot_indent_history.py
# (scenes/nanoindent.lua), viz/plot_rotation.py (scenes/rotating_cylinder.lua) and
# viz/plot_calibration.py (tension_md, mdsph calibrate, tension_sph) must write non-empty PNG files;
# viz/indent_elastic_fit.py, viz/lobe_angle.py, viz/nonaffine.py, viz/slip_zone.py and
# viz/payoff_scaling.py must print their tables;
# viz/paraview_von_mises.py must at least compile (ParaView conflicts with the build packages;
# it was run by hand with ParaView 5.11, docs/results.md).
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

# expect_output NAME PATTERN CMD...: CMD exits 0 and prints PATTERN (else show its output and
# mark the script failed); expect_ok NAME CMD...: CMD exits 0.
expect_output() {
  local name=$1 pattern=$2 out
  shift 2
  if ! out=$("$@" 2>&1); then
    echo "FAIL: $name exited non-zero:"
    echo "$out"
    fail=1
  elif ! grep -q -- "$pattern" <<<"$out"; then
    echo "FAIL: $name printed no '$pattern':"
    echo "$out"
    fail=1
  else
    echo "ok: $name"
  fi
}
expect_ok() {
  local name=$1
  shift
  expect_output "$name" "" "$@"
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

expect_ok "plot_von_mises_map.py (default times)" "$py" "$src/viz/plot_von_mises_map.py" "$run" "$d/map.png"
check_png "$d/map.png"
expect_ok "plot_von_mises_map.py --times 0.2 0.6 --slab 1.5 --vmax 3" \
  "$py" "$src/viz/plot_von_mises_map.py" "$run" "$d/map_t.png" --times 0.2 0.6 --slab 1.5 --vmax 3
check_png "$d/map_t.png"

expect_output "indent_elastic_fit.py" "^run  *C\[eV/A^2.5\]" \
  "$py" "$src/viz/indent_elastic_fit.py" "$run" "$run" --dmin 0 --dmax 1
expect_output "nonaffine.py" "layer alternation" "$py" "$src/viz/nonaffine.py" "$run" --y 0 8
expect_output "slip_zone.py" "step  d\[A\]  slipped" "$py" "$src/viz/slip_zone.py" "$run"
for mode in section cross axisymmetric; do
  expect_output "lobe_angle.py --mode $mode" "largest mean von Mises at" \
    "$py" "$src/viz/lobe_angle.py" "$run" --mode "$mode" --radius 6 --r 0 6
done

expect_output "plot_indent_history.py" "max depth" "$py" "$src/viz/plot_indent_history.py" "$run" "$d/hist"
check_png "$d/hist_stress.png"
check_png "$d/hist_force.png"
expect_ok "plot_indent_history.py --compare" \
  "$py" "$src/viz/plot_indent_history.py" "$run" "$d/cmp" --compare "$run" --label A --other-label B
check_png "$d/cmp_stress.png"
check_png "$d/cmp_force.png"

# Rotation: a tiny driven and a tiny free cylinder, then viz/plot_rotation.py on both.
rot="$d/rotation"
for c in driven_std_scale free_corrected; do
  mode=${c%%_*}
  sets=(--set mode=$mode --set radius=12 --set core_radius=5 --set spacing=4 --set dt=0.01 --set rim_ratio=0.05 --set revolutions=0.2 --set vtk_every=100)
  [[ $c == free_corrected ]] && sets+=(--set correction=full)
  [[ $c == driven_std_scale ]] && sets+=(--set correction=gradient)
  if ! out=$("$mdsph" run "$src/scenes/rotating_cylinder.lua" --out "$rot/$c" --threads 1 "${sets[@]}" 2>&1); then
    echo "FAIL: the tiny rotating-cylinder run $c failed; its output:"
    echo "$out"
    exit 1
  fi
done
expect_output "plot_rotation.py" "| driven_std_scale |" "$py" "$src/viz/plot_rotation.py" "$rot" "$d/rotfig"
for f in rotation_lz_drift rotation_von_mises rotation_ring_omega rotation_snapshots; do
  check_png "$d/rotfig/$f.png"
done

# Calibration: MD tension to 20 %, the fit, a short SPH check run, the plot.
cal="$d/cal"
if ! out=$("$mdsph" run "$src/scenes/tension_md.lua" --out "$cal/md" --threads 1 --set strain=0.04 2>&1) ||
  ! out=$("$mdsph" calibrate "$cal/md/history.csv" --material "$cal/m.lua" 2>&1) ||
  ! out=$("$mdsph" run "$src/scenes/tension_sph.lua" --out "$cal/sph" --threads 1 --set strain=0.01 --set material="$cal/m.lua" --lua-path "$cal" 2>&1); then
  echo "FAIL: the calibration chain (tension_md, calibrate, tension_sph) failed; its output:"
  echo "$out"
  exit 1
fi
expect_ok "plot_calibration.py" \
  "$py" "$src/viz/plot_calibration.py" "$cal/md" "$cal/sph" "$d/cal.png" --material "$cal/m.lua"
check_png "$d/cal.png"

# The indentation modulus (viz/indentation_modulus.py, docs/physics.md §11.4): the script checks
# its isotropic limit (M = E/(1 - nu^2) to 1e-7, exit 1 otherwise); the LJ crystal's value on
# (010), 334.40 GPa, must be the same on (001) (cubic symmetry) and 377.24 GPa on (111).
expect_output "indentation_modulus.py (010)" "M = 334.40 GPa" "$py" "$src/viz/indentation_modulus.py"
expect_output "indentation_modulus.py (001)" "M = 334.40 GPa" "$py" "$src/viz/indentation_modulus.py" \
  --normal 0 0 1
expect_output "indentation_modulus.py (111)" "M = 377.24 GPa" "$py" "$src/viz/indentation_modulus.py" \
  --normal 1 1 1
# viz/plot_hertz.py on a tiny graded Hertz run (its surface column axis_y).
hz=$d/hertz
"$mdsph" run "$src/scenes/hertz.lua" --out "$hz" --set levels=2 --set band_layers=2 --set width=8 \
  --set depth_particles=8 --set radius=20 --set gap=0.1 --set speed=2 --set max_depth=0.9 \
  --set history_every=5 >"$d/hertz.log" 2>&1 || { echo "FAIL: hertz run:"; tail -5 "$d/hertz.log"; fail=1; }
expect_output "plot_hertz.py" "surface approach at the axis" "$py" "$src/viz/plot_hertz.py" "$hz" \
  "$d/hertz.png" --R 20 --fit 0.2 0.8
check_png "$d/hertz.png"

# viz/payoff_scaling.py (hybrid_payoff.sh SIZE=sweep) on tiny full-MD and adaptive runs at two sizes.
sweep=()
for cells in 8 12; do
  for model in md adaptive; do
    name="$d/s${cells}_${model}_r1"
    set_model=(--set full_md=true)
    [[ $model == adaptive ]] && set_model=(--set adaptive=true --set levels=2)
    "$mdsph" run "$src/scenes/nanoindent.lua" --out "$name" --threads 1 --steps 20 --set cells_x=$cells \
      --set cells_z=$cells --set thickness=30 --set md_layers=4 --set radius=6 --set gap=0.2 --set speed=1.0 \
      --set relax=0.1 --set duration=1 --set vtk_every=0 "${set_model[@]}" >"$name.log" 2>&1 ||
      { echo "FAIL: sweep run $name:"; tail -3 "$name.log"; fail=1; }
    sweep+=("$name")
  done
done
expect_output "payoff_scaling.py" "Growth exponents of cost" "$py" "$src/viz/payoff_scaling.py" "${sweep[@]}" \
  --plot "$d/scaling.png"
check_png "$d/scaling.png"

# Compile only (ParaView is not importable here); the byte code goes to the temp dir.
expect_ok "paraview_von_mises.py compiles" "$py" -c \
  'import py_compile, sys; py_compile.compile(sys.argv[1], cfile=sys.argv[2], doraise=True)' \
  "$src/viz/paraview_von_mises.py" "$d/paraview_von_mises.pyc"

if [[ $fail -ne 0 ]]; then
  echo "viz scripts: FAILED"
  exit 1
fi
echo "viz scripts: all passed"
