#!/usr/bin/env bash
# The bad-input corpus: every case runs mdsph on a bad scene, file or command line and checks the
# exit status and that stdout+stderr match an extended regular expression.
# usage: tests/bad_input/run.sh PATH/TO/mdsph SOURCE_DIR [--pending]
#   --pending also runs the cases of the pending list (known failures waiting for a fix elsewhere)
#
# The case table is at the end of this file, one case per line:
#   STATUS ;; PATTERN ;; ARGUMENTS ;; INLINE SCENE (optional)
# ARGUMENTS are mdsph's arguments, split like a shell command line, with these variables:
#   $S  tests/bad_input/scenes     $D  tests/bad_input/data     $SRC  the source tree
#   $O  an output folder of this case (not created)              $T    the case's temp folder
#   $W  a copy of tests/bad_input/data in the case's temp folder (made only for a case that
#       names $W), for runs that are to find files in their output folder and may write there
#   $L  the inline scene, written to $T/inline.lua (lines separated by \n; $D, $S, $T expanded;
#       $MD expands to 3 lines: a periodic box, a 256-atom fcc crystal, simulation{}; $SPH to 4:
#       a closed box, a 64-particle SPH block, sph{}, simulation{}), so engines{} is on line 4/5
# Lines after "pending:" are listed but skipped unless --pending is given. Further tables, one
# per family of cases, are the files cases_*.txt beside this script (read after this one).
set -uo pipefail
# Absolute paths: every case runs in its own folder.
if [[ $1 == */* ]]; then mdsph=$(realpath -- "$1"); else mdsph=$(command -v -- "$1"); fi
src=$(realpath -- "$2")
run_pending=${3:-}
here=$src/tests/bad_input
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}  # (mdsph would restart itself to set it)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0 pending=0 n=0
pending_section=0
md_base='box { lo = { 0, 0, 0 }, hi = { 16.24, 16.24, 16.24 } }\nfcc { a = 4.06, cells = 4, mass = 26.98 }\nsimulation { dt = 0.001, steps = 2 }'
sph_base='box { lo = { 0, 0, 0 }, hi = { 40, 40, 40 }, periodic = { false, false, false } }\nblock { lo = { 10, 10, 10 }, hi = { 20, 20, 20 }, spacing = 2.5, density = 2.7 }\nsph { spacing = 2.5, rho0 = 2.7 }\nsimulation { dt = 0.001, steps = 1 }'

run_case() {
  local want=$1 pattern=$2 args=$3 inline=$4
  n=$((n + 1))
  local T=$tmp/case$n
  mkdir -p "$T"
  local S=$here/scenes D=$here/data SRC=$src O=$T/out L=$T/inline.lua W=$T/data
  [[ $args == *'$W'* ]] && cp -r "$D" "$W"
  if [[ -n $inline ]]; then
    inline=${inline//\$MD/"$md_base"}
    inline=${inline//\$SPH/"$sph_base"}
    inline=${inline//\$D/"$D"}
    inline=${inline//\$S/"$S"}
    inline=${inline//\$T/"$T"}
    printf '%b\n' "$inline" >"$L"
  fi
  local argv
  eval "argv=($args)"
  local out rc
  out=$(cd "$T" && timeout 120 "$mdsph" "${argv[@]}" 2>&1)
  rc=$?
  if [[ $rc -eq $want ]] && grep -Eq -- "$pattern" <<<"$out"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL (case $n, line: $want ;; $pattern ;; $args): status $rc, output:"
    echo "$out" | head -6
  fi
}

while IFS= read -r line; do
  [[ -z ${line//[[:space:]]/} || $line == \#* ]] && continue
  if [[ $line == pending:* ]]; then
    pending_section=1
    continue
  fi
  if [[ $line == resume:* ]]; then
    pending_section=0
    continue
  fi
  # Split on " ;; " (the pattern and the Lua code may contain anything else).
  rest=${line% ;;}
  fields=()
  while [[ $rest == *" ;; "* ]]; do
    fields+=("${rest%%" ;; "*}")
    rest=${rest#*" ;; "}
  done
  fields+=("$rest")
  while ((${#fields[@]} < 4)); do fields+=(""); done
  if ((pending_section)) && [[ $run_pending != --pending ]]; then
    pending=$((pending + 1))
    echo "pending: ${fields[1]} ;; ${fields[2]} ;; ${fields[3]}"
    continue
  fi
  run_case "${fields[0]// /}" "${fields[1]}" "${fields[2]}" "${fields[3]}"
done < <(
  sed -n '/^__CASES__$/,$p' "$0" | tail -n +2
  # More case tables, one per family (cases_*.txt beside this file, the same format; a file's own
  # "pending:" line starts its pending section).
  for f in "$here"/cases_*.txt; do
    [[ -e $f ]] || continue
    echo "resume:"
    cat "$f"
  done
)

echo "$pass passed, $fail failed, $pending pending (not run)"
[[ $fail -eq 0 ]]
exit

__CASES__
# ---- command line ----------------------------------------------------------------------------
2 ;; missing command ;;
2 ;; unknown command 'jump' ;; jump x.lua
2 ;; missing scene file ;; run
2 ;; unrecogni[sz]ed option '--frobnicate' ;; run $SRC/scenes/lj_crystal.lua --frobnicate
2 ;; too many positional ;; run $SRC/scenes/lj_crystal.lua $SRC/scenes/wave.lua
2 ;; cannot open scene file 'nope.lua' ;; run nope.lua
2 ;; scene file '.*scenes' is a directory; give the path of a scene script ;; run $S
2 ;; is a directory ;; plan $T
2 ;; --steps must be >= 0 ;; run $SRC/scenes/lj_crystal.lua --steps -1 --out $O
2 ;; the argument \('abc'\) for option '--steps' is invalid ;; run $SRC/scenes/lj_crystal.lua --steps abc --out $O
2 ;; --threads 0 is out of range: valid 1\.\.[0-9]+ \(4 x the [0-9]+ cores ;; run $SRC/scenes/lj_crystal.lua --threads 0 --out $O
2 ;; --threads 100000 is out of range: valid 1\.\.[0-9]+ ;; run $SRC/scenes/lj_crystal.lua --threads 100000 --out $O
2 ;; --threads -3 is out of range ;; run $SRC/scenes/lj_crystal.lua --threads -3 --out $O
2 ;; the argument \('abc'\) for option '--threads' is invalid ;; run $SRC/scenes/lj_crystal.lua --threads abc --out $O
2 ;; for option '--threads' is invalid ;; run $SRC/scenes/lj_crystal.lua --threads 99999999999 --out $O
2 ;; --threads 100000 is out of range ;; plan $SRC/scenes/lj_crystal.lua --threads 100000
2 ;; --set expects NAME=VALUE, got 'cells' ;; plan $SRC/scenes/lj_crystal.lua --set cells
2 ;; --set expects NAME=VALUE, got '=3' ;; plan $SRC/scenes/lj_crystal.lua --set =3
2 ;; does not declare a parameter 'colour'; declared parameters: cells ;; plan $SRC/scenes/lj_crystal.lua --set colour=red
2 ;; --set cells=abc: expected an integer ;; plan $SRC/scenes/lj_crystal.lua --set cells=abc
2 ;; --set cells=2.5: expected an integer ;; plan $SRC/scenes/lj_crystal.lua --set cells=2.5
2 ;; --set temperature=nan: NaN and infinite values are not allowed; give a finite number in K ;; plan $SRC/scenes/lj_crystal.lua --set temperature=nan
2 ;; --set dt=inf: NaN and infinite values are not allowed ;; plan $SRC/scenes/lj_crystal.lua --set dt=inf
2 ;; --set shift=maybe: expected true or false ;; plan $SRC/scenes/lj_crystal.lua --set shift=maybe
2 ;; lj_crystal.lua:[0-9]+: simulation: dt must be in \(0, 1\] ps ;; plan $SRC/scenes/lj_crystal.lua --set dt=0
2 ;; lj_crystal.lua:[0-9]+: simulation: parameter 'dt' = -1 ps is below its minimum 0 ps ;; plan $SRC/scenes/lj_crystal.lua --set dt=-1
2 ;; parameter 'dt' = 2 ps is above its maximum 1 ps ;; plan $SRC/scenes/lj_crystal.lua --set dt=2
2 ;; lj_crystal.lua:14: cells must be at least 1 ;; plan $SRC/scenes/lj_crystal.lua --set cells=0
2 ;; lj_crystal.lua:[0-9]+: fcc: cells = \{1000, 1000, 1000\} adds 4e\+09 particles, more than the limit of 5e\+07 particles ;; plan $SRC/scenes/lj_crystal.lua --set cells=1000
2 ;; lj_crystal.lua:[0-9]+: velocities: parameter 'temperature' = -5 K is below its minimum ;; plan $SRC/scenes/lj_crystal.lua --set temperature=-5
2 ;; nanoindent.lua:[0-9]+: levels > 1 and mts need formulation = total ;; plan $SRC/scenes/nanoindent.lua --set levels=2 --set scheme=paper
2 ;; bridge_patch.lua:[0-9]+: md_layers and sph_layers must be even and >= 10 ;; plan $SRC/scenes/bridge_patch.lua --set md_layers=11
2 ;; bridge_patch.lua:[0-9]+: strain_time must be in \(0, duration\) ;; plan $SRC/scenes/bridge_patch.lua --set strain_time=5
2 ;; bridge_pulse.lua:[0-9]+: v0 >= 0 and half_width > 0 are needed ;; plan $SRC/scenes/bridge_pulse.lua --set v0=-1
2 ;; bridge_pulse.lua:[0-9]+: md_layers \(even, >= 60\) ;; plan $SRC/scenes/bridge_pulse.lua --set md_layers=40
2 ;; Integrator: moving_until = 0.3.* ps needs `moving` groups ;; run $L --out $O ;; $MD\nengines { Integrator { moving_until = 0.3 } }
2 ;; md_from_xyz.lua:[0-9]+: give the input file ;; plan $SRC/scenes/md_from_xyz.lua
2 ;; md_from_lammps_data.lua:[0-9]+: give the input file ;; plan $SRC/scenes/md_from_lammps_data.lua
2 ;; md_from_lammps_data.lua:[0-9]+: read_lammps_data: boundary must be three LAMMPS boundary letters.*got "xyz" ;; plan $SRC/scenes/md_from_lammps_data.lua --set input=$SRC/tests/data/lammps/lj_ppp.data --set boundary=xyz
2 ;; lmp_triclinic\.data:9: triclinic boxes \('xy xz yz' tilt factors\) are not supported ;; plan $SRC/scenes/md_from_lammps_data.lua --set input=$D/lmp_triclinic.data
2 ;; lmp_full_style\.data:14: the Atoms section is of style 'full'; only atom_style atomic is supported ;; plan $SRC/scenes/md_from_lammps_data.lua --set input=$D/lmp_full_style.data
2 ;; lmp_bonds\.data:19: the Bonds section belongs to another atom style ;; plan $SRC/scenes/md_from_lammps_data.lua --set input=$D/lmp_bonds.data
2 ;; lmp_nan\.data:17: y \(Å\) must be finite, got 'nan' ;; plan $SRC/scenes/md_from_lammps_data.lua --set input=$D/lmp_nan.data
2 ;; lmp_duplicate_id\.data:13: atom id 1 appears twice \(first at line 12\) ;; plan $SRC/scenes/md_from_lammps_data.lua --set input=$D/lmp_duplicate_id.data
2 ;; cannot open LAMMPS data file 'nope\.data' ;; plan $SRC/scenes/md_from_lammps_data.lua --set input=nope.data
# ---- Lua syntax and run-time errors ----------------------------------------------------------
2 ;; inline\.lua:[0-9]+: '\}' expected \(to close '\{' at line 1\) ;; plan $L ;; box { lo = { 0, 0, 0 }
2 ;; inline\.lua:2: .*(unexpected symbol|expected) ;; plan $L ;; local x = 1\nlocal y = = 2
2 ;; inline\.lua:1: .*unfinished string ;; plan $L ;; local s = "abc
2 ;; inline\.lua:2: .*attempt to perform arithmetic on a nil value ;; plan $L ;; local t = {}\nlocal a = t.x + 1
2 ;; inline\.lua:1: .*attempt to call a string value ;; plan $L ;; local s = ("x")()
2 ;; inline\.lua:1: .*attempt to index a number value ;; plan $L ;; local n = 3; local m = n.field
2 ;; inline\.lua:1: unknown name 'foo' \(not a local variable, an mdsph function or an engine ;; plan $L ;; foo()
2 ;; inline\.lua:4: unknown engine 'LJForc'; valid engines: .*LJForce ;; plan $L ;; $MD\nengines { ForceReset {}, CellBinner {}, LJForc {} }
2 ;; inline\.lua:1: unknown name 'os' ;; plan $L ;; os.execute("true")
2 ;; inline\.lua:1: unknown name 'io' ;; plan $L ;; io.open("x", "w")
2 ;; inline\.lua:1: unknown name 'require' ;; plan $L ;; require("socket")
2 ;; inline\.lua:2: something is wrong here ;; plan $L ;; local x = 1\nerror("something is wrong here")
2 ;; error_table\.lua:2: the scene raised an error with a table instead of a message; write error ;; plan $S/error_table.lua
2 ;; error_nil\.lua:2: the scene raised an error with nil instead of a message ;; plan $S/error_nil.lua
2 ;; inline\.lua:1: the scene raised an error with a number instead of a message.*\(the value was 42\) ;; plan $L ;; error(42)
2 ;; inline\.lua:1: the scene raised an error with a boolean ;; plan $L ;; error(false)
2 ;; stack overflow ;; plan $L ;; local function f() return f() + 1 end\nf()
# ---- missing pieces --------------------------------------------------------------------------
2 ;; inline\.lua: the scene never calls simulation\{ ;; plan $L ;; -- an empty scene
2 ;; inline\.lua: the scene never calls engines\{ ;; plan $L ;; $MD
2 ;; inline\.lua: the scene defines no box ;; plan $L ;; simulation { dt = 0.001, steps = 1 }\nengines { ForceReset {} }
2 ;; the scene lists no engines ;; plan $L ;; $MD\nengines {}
2 ;; inline\.lua:4: LJForce is created but not listed in engines ;; plan $L ;; $MD\nlocal lj = LJForce {}\nengines { ForceReset {}, CellBinner {} }
# ---- scene functions: types, ranges, unknown keys --------------------------------------------
2 ;; inline\.lua:1: box: lo must be a list of 3 numbers \(Å\), got an integer ;; plan $L ;; box { lo = 1, hi = { 1, 1, 1 } }
2 ;; inline\.lua:1: box: hi must be a list of 3 numbers ;; plan $L ;; box { hi = { 1, 2 } }
2 ;; inline\.lua:1: box: give exactly one of hi or size ;; plan $L ;; box { lo = { 0, 0, 0 } }
2 ;; inline\.lua:1: box: hi must exceed lo along every axis ;; plan $L ;; box { hi = { -1, 1, 1 } }
2 ;; inline\.lua:1: box: periodic must be a list of 3 booleans ;; plan $L ;; box { hi = { 1, 1, 1 }, periodic = { true, true } }
2 ;; inline\.lua:1: box: periodic must be a list of 3 booleans ;; plan $L ;; box { hi = { 1, 1, 1 }, periodic = { 1, 1, 1 } }
2 ;; inline\.lua:1: box: unknown parameter 'colour'; valid parameters: lo, hi, size, periodic ;; plan $L ;; box { hi = { 1, 1, 1 }, colour = "red" }
2 ;; inline\.lua:1: box expects one table argument ;; plan $L ;; box("big")
2 ;; inline\.lua:1: box takes named keys only ;; plan $L ;; box { { 1, 2, 3 } }
2 ;; inline\.lua:1: box: lo must contain numbers only ;; plan $L ;; box { lo = { 0, 0/0, 0 }, hi = { 1, 1, 1 } }
2 ;; box_twice\.lua:3: box\{\} is called a second time; the box was already set at .*box_twice\.lua:1 ;; plan $S/box_twice.lua
2 ;; simulation_twice\.lua:4: simulation\{\} is called a second time; it was already called at .*simulation_twice\.lua:3 ;; plan $S/simulation_twice.lua
2 ;; inline\.lua:1: simulation: parameter 'dt' must be a number in ps, got a string ;; plan $L ;; simulation { dt = "fast", steps = 1 }
2 ;; inline\.lua:1: simulation: parameter 'dt' is NaN: NaN and infinite values are not allowed; give a finite number in \[0, 1\] ps ;; plan $L ;; simulation { dt = 0/0, steps = 1 }
2 ;; inline\.lua:1: simulation: parameter 'dt' is inf: NaN and infinite values are not allowed ;; plan $L ;; simulation { dt = 1/0, steps = 1 }
2 ;; inline\.lua:1: simulation: parameter 'steps' = -1 is below its minimum 0 ;; plan $L ;; simulation { dt = 0.001, steps = -1 }
2 ;; inline\.lua:1: simulation: parameter 'steps' must be an integer ;; plan $L ;; simulation { dt = 0.001, steps = 1.5 }
2 ;; inline\.lua:1: simulation: parameter 'steps' \(integer\) is required ;; plan $L ;; simulation { dt = 0.001 }
2 ;; inline\.lua:1: simulation: parameter 'dt' = 5 ps is above its maximum 1 ps ;; plan $L ;; simulation { dt = 5, steps = 1 }
2 ;; inline\.lua:2: fcc: parameter 'a' = -1 Å is below its minimum ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = -1, cells = 1, mass = 1 }
2 ;; inline\.lua:2: fcc: cells must be at least 1 along every axis, got 0 ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = 0, mass = 1 }
2 ;; inline\.lua:2: fcc: cells must be at least 1 along every axis, got -2 ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = { 1, -2, 1 }, mass = 1 }
2 ;; inline\.lua:2: fcc: cells must be a list of 3 numbers ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = { 2, 2 }, mass = 1 }
2 ;; inline\.lua:2: fcc: cells must be integers ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = { 2.5, 2, 2 }, mass = 1 }
2 ;; inline\.lua:2: fcc: cells must be a list of 3 numbers, got a string ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = "many", mass = 1 }
2 ;; inline\.lua:2: fcc: parameter 'kind' is "quark"; valid values: md, sph ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = 1, mass = 1, kind = "quark" }
2 ;; inline\.lua:2: fcc: parameter 'mass' \(number\) is required ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = 1 }
2 ;; fcc_cap\.lua:2: fcc: cells = \{1000, 1000, 1000\} adds 4e\+09 particles, more than the limit of 5e\+07 ;; plan $S/fcc_cap.lua
2 ;; inline\.lua:2: fcc: cells = \{300, 300, 300\} adds 1\.08e\+08 particles ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = { 300, 300, 300 }, mass = 1 }
2 ;; inline\.lua:2: fcc: cells must be at most 1000000 along every axis ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 4, cells = { 1e12, 1, 1 }, mass = 1 }
2 ;; inline\.lua:3: fcc: cells = \{200, 200, 200\} adds 3\.2e\+07 particles to the 32000000 already built \(6\.4e\+07 in all\), more than the limit ;; plan $L ;; box { hi = { 10, 10, 10 } }\nfcc { a = 0.05, cells = 200, mass = 1 }\nfcc { a = 0.05, cells = 200, mass = 1 }
2 ;; block_cap\.lua:3: block: 1000 x 1000 x 1000 sites adds 1e\+09 particles ;; plan $S/block_cap.lua
2 ;; inline\.lua:2: block: spacing and density must be positive ;; plan $L ;; box { hi = { 10, 10, 10 } }\nblock { lo = { 0, 0, 0 }, hi = { 4, 4, 4 }, spacing = 0, density = 1 }
2 ;; inline\.lua:2: block: hi - lo must hold at least one spacing ;; plan $L ;; box { hi = { 10, 10, 10 } }\nblock { lo = { 4, 4, 4 }, hi = { 0, 0, 0 }, spacing = 1, density = 1 }
2 ;; inline\.lua:2: block: hi - lo must be a whole number of spacings ;; plan $L ;; box { hi = { 10, 10, 10 } }\nblock { lo = { 0, 0, 0 }, hi = { 4.5, 4, 4 }, spacing = 1, density = 1 }
2 ;; inline\.lua:2: block: where must return true or false ;; plan $L ;; box { hi = { 10, 10, 10 } }\nblock { lo = { 0, 0, 0 }, hi = { 4, 4, 4 }, spacing = 1, density = 1, where = function(x, y, z) return 1 end }
2 ;; inline\.lua:2: block: where failed: .*attempt to perform arithmetic ;; plan $L ;; box { hi = { 10, 10, 10 } }\nblock { lo = { 0, 0, 0 }, hi = { 4, 4, 4 }, spacing = 1, density = 1, where = function(x, y, z) return x + nil end }
2 ;; inline\.lua:2: block: where excluded every lattice site ;; plan $L ;; box { hi = { 10, 10, 10 } }\nblock { lo = { 0, 0, 0 }, hi = { 4, 4, 4 }, spacing = 1, density = 1, where = function(x, y, z) return false end }
2 ;; inline\.lua:3: sph\{\.\.\.\} may be called only once ;; plan $L ;; box { hi = { 10, 10, 10 } }\nsph { spacing = 1, rho0 = 2.7 }\nsph { spacing = 1, rho0 = 2.7 }
2 ;; inline\.lua:1: sph: h_factor = 3 is outside the admissible range \[1\.2, 1\.5\] of the cubic_spline kernel ;; plan $L ;; sph { spacing = 1, rho0 = 2.7, h_factor = 3 }
2 ;; inline\.lua:1: sph: parameter 'kernel' is "gauss"; valid values: cubic_spline, wendland_c2 ;; plan $L ;; sph { spacing = 1, rho0 = 2.7, kernel = "gauss" }
2 ;; inline\.lua:1: sph: spacing must be positive ;; plan $L ;; sph { spacing = 0, rho0 = 2.7 }
2 ;; inline\.lua:4: unknown group 'nope'; defined groups: all ;; plan $L ;; $MD\nvelocities { temperature = 300, seed = 1, group = "nope" }
2 ;; inline\.lua:4: select: give layers = \{from, to\}, region ;; plan $L ;; $MD\nselect { group = "g" }
2 ;; inline\.lua:4: select: give kind = ;; plan $L ;; $MD\nselect { layers = { 0, 1 } }
2 ;; inline\.lua:4: select: region must be \{ lo = \{x, y, z\}, hi = \{x, y, z\} \} ;; plan $L ;; $MD\nselect { region = { lo = { 0, 0, 0 } }, group = "g" }
2 ;; inline\.lua:4: set_velocity: give exactly one of v = ;; plan $L ;; $MD\nset_velocity { v = { 1, 0, 0 }, fn = function(x, y, z) return 0, 0, 0 end }
2 ;; inline\.lua:4: set_velocity: fn must return three finite numbers ;; plan $L ;; $MD\nset_velocity { fn = function(x, y, z) return 0/0, 0, 0 end }
2 ;; inline\.lua:4: shuffle: parameter 'seed' = -1 is below its minimum 0 ;; plan $L ;; $MD\nshuffle { seed = -1 }
# ---- scene parameters ------------------------------------------------------------------------
2 ;; inline\.lua:1: .*type = "float" is not valid; valid types: boolean, integer, number, string ;; plan $L ;; local p = params { n = { 1, type = "float" } }
2 ;; inline\.lua:1: .*NaN and infinite values are not allowed ;; plan $L ;; local p = params { x = 0/0 }
2 ;; c = z is not valid; valid values: a, b ;; plan $L --set c=z ;; local p = params { c = { "a", choices = { "a", "b" } } }\n$MD\nengines { ForceReset {} }
2 ;; old.*new ;; plan $L --set old=2 ;; local p = params { new = 1, renamed = { old = "new" } }\n$MD\nengines { ForceReset {} }
# ---- engine parameters -----------------------------------------------------------------------
2 ;; inline\.lua:4: CellBinner: unknown parameter 'skim'; valid parameters: ;; plan $L ;; $MD\nengines { ForceReset {}, CellBinner { skim = 1 } }
2 ;; inline\.lua:4: LJForce: parameter 'cutoff' = -1 Å is below its minimum ;; plan $L ;; $MD\nengines { ForceReset {}, CellBinner {}, LJForce { cutoff = -1 } }
2 ;; inline\.lua:4: LJForce: parameter 'epsilon' must be a number in eV, got a string ;; plan $L ;; $MD\nengines { ForceReset {}, CellBinner {}, LJForce { epsilon = "big" } }
2 ;; inline\.lua:4: LJForce: parameter 'sigma' is NaN: NaN and infinite values are not allowed; give a finite number in \[1e-06, inf\] Å ;; plan $L ;; $MD\nengines { ForceReset {}, CellBinner {}, LJForce { sigma = 0/0 } }
2 ;; inline\.lua:4: History: file must be a non-empty file name without '/' ;; plan $L ;; $MD\nengines { ForceReset {}, History { file = "a/b.csv" } }
2 ;; inline\.lua:4: History: parameter 'every' = -1 steps is below its minimum ;; plan $L ;; $MD\nengines { ForceReset {}, History { every = -1 } }
2 ;; inline\.lua:4: VTKWriter: prefix must be a non-empty file name ;; plan $L ;; $MD\nengines { ForceReset {}, VTKWriter { prefix = "" } }
2 ;; inline\.lua:4: .*nonsense.*valid ;; plan $L ;; $MD\nengines { ForceReset {}, VTKWriter { fields = { "nonsense" } } }
2 ;; inline\.lua:4: XYZWriter: species entry 'Al' must be "Name=mass" ;; plan $L ;; $MD\nengines { ForceReset {}, XYZWriter { species = { "Al" } } }
2 ;; inline\.lua:4: XYZWriter: fields: unknown field 'nonsense'; valid fields: id, ;; plan $L ;; $MD\nengines { ForceReset {}, XYZWriter { fields = { "nonsense" } } }
2 ;; XYZWriter: group name 'top layer' cannot be listed in the Groups key ;; plan $L ;; $MD\nselect { region = { lo = { 0, 0, 0 }, hi = { 5, 5, 5 } }, group = "top layer" }\nengines { ForceReset {}, XYZWriter {} }
2 ;; inline\.lua:4: .*nope.*valid ;; plan $L ;; $MD\nengines { ForceReset {}, Probe { name = "p", field = "nope" } }
2 ;; inline\.lua:4: Probe: parameter 'name' \(string\) is required ;; plan $L ;; $MD\nengines { ForceReset {}, Probe { field = "velocity" } }
2 ;; integrator_unknown_group\.lua:8: Integrator: unknown group 'nope'; defined groups: all ;; plan $S/integrator_unknown_group.lua
2 ;; inline\.lua:4: .*(engine|table) ;; plan $L ;; $MD\nengines { "ForceReset" }
# ---- wiring: two engines on one field, file or pair set; order --------------------------------
2 ;; two_integrators\.lua:9: Integrator writes 'position', which Integrator \(.*two_integrators\.lua:8\) already writes: two time integrators would kick and drift the particles twice per step ;; plan $S/two_integrators.lua
2 ;; two_lj\.lua:8: LJForce computes the LJ forces of the MD-MD pairs, which LJForce \(.*two_lj\.lua:7\) already computes: those forces would count twice ;; plan $S/two_lj.lua
2 ;; two_history\.lua:10: History writes the output file 'history\.csv', which History \(.*two_history\.lua:9\) also writes ;; plan $S/two_history.lua
2 ;; two_vtk\.lua:10: VTKWriter writes the output file 'particles\.pvd', which VTKWriter \(.*two_vtk\.lua:9\) also writes ;; plan $S/two_vtk.lua
2 ;; history_on_pvd\.lua:10: History writes the output file 'particles\.pvd', which VTKWriter \(.*history_on_pvd\.lua:9\) also writes ;; plan $S/history_on_pvd.lua
2 ;; two_force_reset\.lua:8: ForceReset writes 'force', which ForceReset \(.*two_force_reset\.lua:5\) already writes ;; plan $S/two_force_reset.lua
2 ;; reset_after_lj\.lua:6: LJForce reads 'force', which is written only by ForceReset \(.*reset_after_lj\.lua:7\), listed after it ;; plan $S/reset_after_lj.lua
2 ;; lj_before_binner\.lua:6: LJForce reads 'neighbors', which is written only by CellBinner \(.*lj_before_binner\.lua:7\) ;; plan $S/lj_before_binner.lua
2 ;; history_before_probe\.lua:9: History reads 'observables', which is written only by Probe ;; plan $S/history_before_probe.lua
2 ;; no_binner\.lua:6: LJForce reads 'neighbors', which neither the scene nor any engine in the list writes ;; plan $S/no_binner.lua
2 ;; inline\.lua:5: SPHForce computes the SPH forces of the SPH-SPH pairs, which SPHForce \(.*inline\.lua:5\) already computes ;; plan $L ;; $SPH\nengines { ForceReset {}, CellBinner {}, SPHDensity {}, SPHStress(materials.saitoh2010), SPHForce {}, SPHForce {}, Integrator {} }
2 ;; inline\.lua:5: TLSPH writes '(deviatoric_stress|stress|pressure|plastic_strain|yielded)', which SPHStress \(.*inline\.lua:5\) already writes ;; plan $L ;; $SPH\nengines { ForceReset {}, CellBinner {}, SPHDensity {}, SPHStress(materials.saitoh2010), SPHForce {}, TLSPH(materials.saitoh2010), Integrator {} }
2 ;; inline\.lua:5: SPHDensity writes 'density', which SPHDensity \(.*inline\.lua:5\) already writes ;; plan $L ;; $SPH\nengines { ForceReset {}, CellBinner {}, SPHDensity {}, SPHDensity {}, Integrator {} }
2 ;; inline\.lua:4: .*SPHDensity.*needs the SPH settings: call sph\{ ;; plan $L ;; $MD\nengines { ForceReset {}, CellBinner {}, SPHDensity {} }
# ---- wiring: particles at setup ----------------------------------------------------------------
2 ;; outside_box\.lua: particle id 0 at \(0, -2, 0\) Å is outside the box .* along y, which is not periodic, .*created by fcc\{\} at .*outside_box\.lua:3 ;; plan $S/outside_box.lua
2 ;; wrap_overlap\.lua: atoms id [0-9]+ at .* and id 256 at \(16\.3, 0, 0\) Å are 0\.06 Å apart once wrapped into the box .*id 256 lies outside the periodic box.*created by fcc\{\} at .*wrap_overlap\.lua:4 ;; plan $S/wrap_overlap.lua
2 ;; inline\.lua: particle id 1 at \(5, 5, 13\) Å is outside the box \(0, 0, 0\) to \(10, 10, 10\) Å, periodic xy: along z, which is not periodic, it must lie in \[0, 10\] Å, created by block\{\} at .*inline\.lua:2 ;; plan $L ;; box { hi = { 10, 10, 10 }, periodic = { true, true, false } }\nblock { lo = { 4, 4, 4 }, hi = { 6, 6, 14 }, spacing = 2, density = 1, kind = "md", where = function(x, y, z) return z < 6 or z > 11 end }\nsimulation { dt = 0.001, steps = 1 }\nengines { ForceReset {} }
# ---- wiring: setup errors carry the engine's file:line ----------------------------------------
2 ;; inline\.lua:4: BoxDeform needs a box periodic along x, y and z ;; plan $L ;; box { hi = { 16.24, 16.24, 16.24 }, periodic = { true, true, false } }\nfcc { a = 4.06, cells = 4, mass = 26.98 }\nsimulation { dt = 0.001, steps = 2 }\nengines { ForceReset {}, CellBinner {}, LJForce {}, BoxDeform { rate = 0.001 }, Integrator {} }
2 ;; inline\.lua:4: LJForce: atomic_volume = 0 \(box volume per atom\) needs a box periodic ;; plan $L ;; box { hi = { 16.24, 16.24, 16.24 }, periodic = { true, true, false } }\nfcc { a = 4.06, cells = 4, mass = 26.98 }\nsimulation { dt = 0.001, steps = 2 }\nengines { ForceReset {}, CellBinner {}, LJForce { atomic_volume = 0 }, Integrator {} }
2 ;; inline\.lua:5: TorqueScaling reads 'sph_pair_forces', which neither the scene nor any engine in the list writes.*provided by SPHForce ;; run $L --out $O --steps 1 ;; $SPH\nengines { ForceReset {}, CellBinner {}, SPHDensity {}, SPHStress(materials.saitoh2010), TorqueScaling {}, Integrator {} }
# ---- numerical failures at the first step (exit status 3): the time-step guard's advice -------
3 ;; engine SPHForce: time step 0\.5 ps exceeds the SPH limit .*; use dt <= [0-9.e-]+ ps \(cfl h/c_L of the material at rest ;; run $L --out $O --steps 0 ;; box { lo = { 0, 0, 0 }, hi = { 40, 40, 40 }, periodic = { false, false, false } }\nblock { lo = { 10, 10, 10 }, hi = { 20, 20, 20 }, spacing = 2.5, density = 2.7 }\nsph { spacing = 2.5, rho0 = 2.7 }\nsimulation { dt = 0.5, steps = 1 }\nengines { ForceReset {}, CellBinner {}, SPHDensity {}, SPHStress(materials.saitoh2010), SPHForce {}, Integrator {} }
3 ;; engine SPHForce: time step 0\.001 ps exceeds .*\|v\| = 1e\+06.*dt is within the limit of the material at rest .*the state blew up before this step ;; run $L --out $O --steps 0 ;; $SPH\nset_velocity { group = "all", v = { 1e6, 0, 0 } }\nengines { ForceReset {}, CellBinner {}, SPHDensity {}, SPHStress(materials.saitoh2010), SPHForce {}, Integrator {} }
3 ;; numerical failure: step 0, particle id 0, engine LJForce ;; run $L --out $O --steps 0 ;; box { hi = { 20, 20, 20 } }\nfcc { a = 10.0, cells = 1, mass = 26.98 }\nfcc { a = 10.0, cells = 1, mass = 26.98 }\nsimulation { dt = 0.001, steps = 3 }\nengines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {} }
# ---- extended-XYZ input ----------------------------------------------------------------------
2 ;; cannot open.*nothere\.xyz ;; plan $L ;; read_xyz { file = "$D/nothere.xyz" }
2 ;; inline\.lua:2: read_xyz sets the box from the file, but the box was already set at .*inline\.lua:1 ;; plan $L ;; box { hi = { 20, 20, 20 } }\nread_xyz { file = "$D/too_many_atoms.xyz" }
2 ;; inline\.lua:2: box\{\} is called a second time; the box was already set at .*inline\.lua:1 ;; plan $L ;; read_xyz { file = "$D/wraps_onto_atom.xyz" }\nbox { hi = { 20, 20, 20 } }
2 ;; read_xyz\{\} at .*inline\.lua:1 ;; plan $L ;; read_xyz { file = "$D/wraps_onto_atom.xyz" }\nsimulation { dt = 0.001, steps = 0 }\nengines { ForceReset {} }
2 ;; missing_count\.xyz:1 ;; plan $L ;; read_xyz { file = "$D/missing_count.xyz" }
2 ;; count_not_a_number\.xyz:1 ;; plan $L ;; read_xyz { file = "$D/count_not_a_number.xyz" }
2 ;; coordinate_not_a_number\.xyz:4 ;; plan $L ;; read_xyz { file = "$D/coordinate_not_a_number.xyz" }
2 ;; missing_coordinate\.xyz:4 ;; plan $L ;; read_xyz { file = "$D/missing_coordinate.xyz" }
2 ;; no_lattice\.xyz:2.*Lattice ;; plan $L ;; read_xyz { file = "$D/no_lattice.xyz" }
2 ;; Unobtainium ;; plan $L ;; read_xyz { file = "$D/unknown_species.xyz" }
2 ;; empty\.xyz:1: empty file, expected the atom count ;; plan $L ;; read_xyz { file = "$D/empty.xyz" }
2 ;; negative_count\.xyz:1: line 1 must be the number of atoms, got "-2" ;; plan $L ;; read_xyz { file = "$D/negative_count.xyz" }
2 ;; nan_coordinate\.xyz:4: column 4 is not a number: 'nan' ;; plan $L ;; read_xyz { file = "$D/nan_coordinate.xyz" }
2 ;; bad_lattice\.xyz:2: Lattice lengths must be positive ;; plan $L ;; read_xyz { file = "$D/bad_lattice.xyz" }
2 ;; too_few_atoms\.xyz ;; plan $L ;; read_xyz { file = "$D/too_few_atoms.xyz" }
2 ;; outside_box\.xyz.*|particle id 1 at \(2, 2, 30\) Å is outside the box ;; plan $L ;; read_xyz { file = "$D/outside_box.xyz" }\nsimulation { dt = 0.001, steps = 0 }\nengines { ForceReset {} }
# ---- calibration CSV -------------------------------------------------------------------------
2 ;; calibrate: cannot open '.*nothere\.csv' ;; calibrate $D/nothere.csv
2 ;; calibrate: '.*empty\.csv' is empty ;; calibrate $D/empty.csv
2 ;; has no column 'strain_yy' ;; calibrate $D/no_columns.csv
2 ;; not_a_number\.csv:3: .*'abc' is not a finite number ;; calibrate $D/not_a_number.csv
2 ;; short_row\.csv:3: short row ;; calibrate $D/short_row.csv
2 ;; empty_cell\.csv:7: .*'' is not a finite number ;; calibrate $D/empty_cell.csv
2 ;; needs at least 10 strained points ;; calibrate $D/too_few_points.csv
2 ;; needs at least 10 strained points ;; calibrate $D/header_only.csv
2 ;; calibrate: mode must be uniaxial_strain or uniaxial_stress, got 'sideways' ;; calibrate $D/too_few_points.csv --mode sideways
2 ;; calibrate: hardening must be swift, ludwik or linear ;; calibrate $D/too_few_points.csv --hardening soft
2 ;; calibrate: convention must be paper or consistent ;; calibrate $D/too_few_points.csv --convention mine
2 ;; for option '--max-strain' is invalid ;; calibrate $D/too_few_points.csv --max-strain lots
# ---- output folder, checkpoints and restarts (the full-disk cases are tests/robustness/disk_full.sh)
2 ;; cannot create output folder /proc/x ;; run $SRC/scenes/lj_crystal.lua --set cells=2 --steps 1 --out /proc/x
2 ;; cannot create output folder .*README\.md: Not a directory ;; run $SRC/scenes/lj_crystal.lua --set cells=2 --steps 1 --out $SRC/README.md
2 ;; --checkpoint-every must be 0 \(off\) or a number of steps, got -5 ;; run $SRC/scenes/lj_crystal.lua --set cells=2 --steps 1 --checkpoint-every -5 --out $T/ck
2 ;; for option '--checkpoint-every' is invalid ;; run $SRC/scenes/lj_crystal.lua --checkpoint-every often --out $T/ck
2 ;; --restart: .*nothere\.mdsph is not a checkpoint file \(it does not exist\) ;; run $SRC/scenes/lj_crystal.lua --restart $T/nothere.mdsph
2 ;; --restart: .*is not a checkpoint file ;; run $SRC/scenes/lj_crystal.lua --restart $SRC/scenes
2 ;; --restart: .*lj_crystal\.lua is not a valid mdsph checkpoint: it does not start with the checkpoint signature ;; run $SRC/scenes/lj_crystal.lua --restart $SRC/scenes/lj_crystal.lua --out $T/ck2
2 ;; cannot be combined with --overwrite ;; run $SRC/scenes/lj_crystal.lua --restart $T/x.mdsph --overwrite
2 ;; holds files of an earlier run \(history\.csv, particles\.pvd, particles_000000\.vtu\): give --overwrite ;; run $SRC/scenes/lj_crystal.lua --set cells=2 --steps 0 --out $W/earlier_run
# ---- readers: values that used to be accepted silently
2 ;; too_many_atoms\.xyz:5: .*(more|extra|count) ;; plan $L ;; read_xyz { file = "$D/too_many_atoms.xyz" }
2 ;; trailing_garbage\.csv:7: .*'0\.010x' is not a finite number ;; calibrate $D/trailing_garbage.csv
2 ;; nan_value\.csv:7: .*nan ;; calibrate $D/nan_value.csv
2 ;; inf_value\.csv:7: .*inf ;; calibrate $D/inf_value.csv
2 ;; long_row\.csv:7: .*(long|cells|columns) ;; calibrate $D/long_row.csv
pending:
# Pending: known failures waiting for a fix by another change; run them with --pending.
