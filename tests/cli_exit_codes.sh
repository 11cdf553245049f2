#!/usr/bin/env bash
# The mdsph executable's exit statuses and messages: 0 ok, 2 bad input, 3 numerical failure
# (an engine's guard or the watchdog).
# usage: cli_exit_codes.sh PATH/TO/mdsph SOURCE_DIR
set -uo pipefail
mdsph=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0

# expect STATUS PATTERN -- ARGS...: run mdsph, check the exit status and that stdout+stderr
# match the extended regular expression PATTERN.
expect() {
  local want=$1 pattern=$2
  shift 3
  local out rc
  out=$("$mdsph" "$@" 2>&1)
  rc=$?
  if [[ $rc -eq $want ]] && grep -Eq -- "$pattern" <<<"$out"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: mdsph $* -> status $rc (want $want), output:"
    echo "$out" | head -5
    echo "  (expected to match: $pattern)"
  fi
}

cat >"$tmp/bad_key.lua" <<'LUA'
box { lo = {0, 0, 0}, hi = {10, 10, 10} }
simulation { dt = 0.001, steps = 1 }
engines { ForceReset {}, CellBinner { skim = 1 } }
LUA
cat >"$tmp/bad_levels.lua" <<'LUA'
box { lo = {0, 0, 0}, hi = {10, 12, 10} }
sph_block { lo = {0, 0, 0}, hi = {10, 12, 10}, density = 1.6,
            levels = { { spacing = 1.25, depth = 5 }, { spacing = 2.5 } } }
LUA
cat >"$tmp/coincident.lua" <<'LUA'
box { lo = {0, 0, 0}, hi = {20, 20, 20} }
fcc { a = 10.0, cells = 1, mass = 26.98 }
fcc { a = 10.0, cells = 1, mass = 26.98 }
simulation { dt = 0.001, steps = 3 }
engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {} }
LUA
# The watchdog: one atom at 1e6 Å/ps moves far more than half the skin in the first step.
cat >"$tmp/fast_atom.lua" <<'LUA'
box { lo = {0, 0, 0}, hi = {16.198, 16.198, 16.198} }
fcc { a = 4.0495, cells = 4, mass = 26.98 }
select { region = { lo = {3.9, 3.9, -0.1}, hi = {4.2, 4.2, 0.1} }, group = "kick" }
set_velocity { group = "kick", v = {1e6, 0, 0} }
simulation { dt = 0.001, steps = 5 }
engines { ForceReset {}, CellBinner {}, LJForce { cutoff = 6.55 }, Integrator {} }
LUA
cat >"$tmp/early_watchdog.lua" <<'LUA'
box { lo = {0, 0, 0}, hi = {10, 10, 10} }
fcc { a = 4.05, cells = 2, mass = 27 }
simulation { dt = 0.001, steps = 1 }
engines { ForceReset {},
          Watchdog {}, CellBinner {} }
LUA
# An atom leaving an open box, stopped by the watchdog's box check (the scene lists it to show
# its parameters apply).
cat >"$tmp/leaver.lua" <<'LUA'
box { lo = {0, -3, 0}, hi = {16.198, 17.17, 16.198}, periodic = {true, false, true} }
fcc { a = 4.0495, cells = 4, mass = 26.98 }
select { region = { lo = {-0.1, 14.1, 1.9}, hi = {0.1, 14.3, 2.2} }, group = "leaver" }
set_velocity { group = "leaver", v = {0, 60, 0} }
simulation { dt = 0.001, steps = 200 }
engines { ForceReset {}, CellBinner {}, LJForce { cutoff = 6.55 }, Integrator {},
          Watchdog { box_margin = 0.5 } }
LUA

expect 0 "usage: mdsph run" -- --help
expect 0 "^mdsph [0-9]+\.[0-9]+\.[0-9]+" -- --version
expect 0 "LJForce" -- engines
expect 2 "missing command" --
expect 2 "unknown command 'jump'" -- jump scenes/x.lua
expect 2 "missing scene file" -- run
expect 2 "cannot open scene file 'nope.lua'" -- run nope.lua
expect 2 "--threads 0 is out of range: valid 1\.\.[0-9]+" -- run "$src/scenes/lj_crystal.lua" --threads 0 --out "$tmp/o"
expect 2 "--set expects NAME=VALUE" -- plan "$src/scenes/lj_crystal.lua" --set cells
expect 2 "bad_key.lua:3: CellBinner: unknown parameter 'skim'" -- run "$tmp/bad_key.lua" --out "$tmp/o"
expect 2 "does not declare a parameter 'colour'" -- plan "$src/scenes/lj_crystal.lua" --set colour=red
expect 3 "numerical failure: step 0, particle id 0, engine LJForce" -- run "$tmp/coincident.lua" --out "$tmp/o"
expect 2 "md_from_xyz.lua:[0-9]+: give the input file" -- plan "$src/scenes/md_from_xyz.lua"
expect 2 "nanoindent.lua:[0-9]+: levels = 3: cells_x and cells_z must be multiples of 4" -- plan "$src/scenes/nanoindent.lua" --set levels=3
expect 2 "nanoindent.lua:[0-9]+: levels > 1 and mts need formulation = total" -- plan "$src/scenes/nanoindent.lua" --set levels=2 --set scheme=paper
expect 2 "sph_block: level 2 \(spacing 2.5 Å, lattice cell 2.5 Å\) does not fit" -- plan "$tmp/bad_levels.lua"
expect 0 "particle fields allocated" -- plan "$src/scenes/lj_crystal.lua" --set cells=2
expect 0 "loop time" -- run "$src/scenes/lj_crystal.lua" --set cells=2 --steps 5 --out "$tmp/ok"
expect 3 "step 1, particle id [0-9]+, engine Integrator: watchdog: moved .* \(groups: kick\) .*written to $tmp/wd/watchdog_step000001.vtu" -- run "$tmp/fast_atom.lua" --out "$tmp/wd"
if [[ -s $tmp/wd/watchdog_step000001.vtu ]]; then pass=$((pass + 1)); else
  fail=$((fail + 1)); echo "FAIL: no $tmp/wd/watchdog_step000001.vtu"; fi
expect 3 "engine Integrator: watchdog: left the box: .* margin 0.5 Å" -- run "$tmp/leaver.lua" --out "$tmp/wd2"
expect 2 "early_watchdog.lua:5: Watchdog must be the last engine" -- plan "$tmp/early_watchdog.lua"

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
