#!/usr/bin/env bash
# run.json, the record of a run (docs/outputs.md): written by a run that completes, by one that
# fails at setup (2), numerically (3) or is stopped by SIGTERM (143), with that status and
# message; never over the record of an earlier run whose folder a new run refuses. Its strings
# are escaped (a folder name with a quote, a backslash, a tab and UTF-8). Also the scene lookup
# by name and --version.
# usage: run_record.sh PATH/TO/mdsph SOURCE_DIR
set -uo pipefail
mdsph=$1
src=$2
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() {
  fail=$((fail + 1))
  echo "FAIL: $*"
}

# check NAME JSONFILE PYTHON-EXPRESSION...: each expression (with r = the parsed run.json) true.
check() {
  local name=$1 file=$2
  shift 2
  local e
  for e in "$@"; do
    if "$py" -c 'import json, re, sys
r = json.load(open(sys.argv[1], encoding="utf-8"))
sys.exit(0 if eval(sys.argv[2]) else 1)' "$file" "$e"; then
      ok
    else
      bad "$name: $e does not hold in $file:"
      head -c 3000 "$file"
    fi
  done
}

cd "$tmp" || exit 1
version=$("$mdsph" --version)
if [[ $version =~ ^mdsph\ [0-9]+\.[0-9]+\.[0-9]+\ \(commit\ ([0-9a-f]+(-dirty)?|unknown),\ [A-Za-z]*\)$ ]]; then
  ok
else
  bad "--version printed '$version'"
fi
commit=$(sed -E 's/.*\(commit ([^,]*),.*/\1/' <<<"$version")

# 1. A run that completes. The scene by name: found in the source tree's scenes/.
"$mdsph" run lj_crystal --set cells=2 --steps 5 --out ok >ok.log 2>&1
rc=$?
[[ $rc -eq 0 ]] && ok || bad "lj_crystal run: status $rc: $(tail -3 ok.log)"
check completed ok/run.json \
  'r["status"] == 0 and r["message"] == "completed"' \
  'r["command_line"] == ["mdsph", "run", "lj_crystal", "--set", "cells=2", "--steps", "5", "--out", "ok"]' \
  'r["scene"].endswith("scenes/lj_crystal.lua")' \
  're.fullmatch("[0-9a-f]{16}", r["scene_fnv1a"])' \
  "r[\"commit\"] == \"$commit\" and r[\"version\"] != \"\" and r[\"build_type\"] != \"\"" \
  '{p["name"]: (p["value"], p["source"]) for p in r["params"]}["cells"] == (2, "--set")' \
  '{p["name"]: (p["value"], p["source"]) for p in r["params"]}["dt"] == (0.001, "default")' \
  '{p["name"]: p["unit"] for p in r["params"]}["dt"] == "ps"' \
  'r["first_step"] == 0 and r["last_step"] == 5 and r["steps_run"] == 5 and r["scene_steps"] == 5' \
  'r["particles"] == 32 and r["threads"] >= 1 and r["restart"] is None' \
  '[e["name"] for e in r["engines"]] == ["ForceReset", "CellBinner", "LJForce", "Integrator", "VTKWriter", "History", "Watchdog"]' \
  'all(re.search(r"lj_crystal\.lua:[0-9]+$", e["origin"]) for e in r["engines"][:6])' \
  '[e["calls"] for e in r["engines"]] == [6, 6, 6, 6, 1, 1, 6]' \
  'r["engines"][6]["origin"] == "added by default"' \
  'all(e["seconds"] >= 0 for e in r["engines"]) and r["engines"][2]["seconds"] > 0' \
  'all(re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", r[k]) for k in ("start_time", "end_time"))' \
  'r["start_time"] <= r["end_time"] and r["wall_seconds"] > 0 and r["cpu_seconds"] > 0'

# 2. A folder that an earlier run's files make a fresh run refuse: its run.json stays.
before=$(md5sum <ok/run.json)
"$mdsph" run lj_crystal --set cells=2 --steps 3 --out ok >refused.log 2>&1
rc=$?
[[ $rc -eq 2 ]] && grep -q "holds files of an earlier run" refused.log && ok ||
  bad "refused folder: status $rc: $(tail -2 refused.log)"
[[ $(md5sum <ok/run.json) == "$before" ]] && ok || bad "the refused run replaced ok/run.json"

# 3. A numerical failure (the time step 1000 times too large: the watchdog stops the run at
#    step 1): status 3 and the message.
"$mdsph" run "$src/scenes/lj_crystal.lua" --set cells=2 --set dt=1 --steps 50 --out num \
  >num.log 2>&1
rc=$?
[[ $rc -eq 3 ]] && ok || bad "dt=1: status $rc (want 3): $(tail -2 num.log)"
msg=$(grep -m1 '^mdsph: numerical failure' num.log | sed 's/^mdsph: //')
check numerical num/run.json 'r["status"] == 3' \
  "r[\"message\"] == $("$py" -c 'import json, sys; print(json.dumps(sys.argv[1]))' "$msg")" \
  'r["message"].startswith("numerical failure: step ")' \
  'r["first_step"] == 0 and 1 <= r["last_step"] < 50'

# 4. A failure at setup (ForceReset after the force it would discard): status 2, the message,
#    in a fresh folder; the next run into that folder replaces the lone record.
cat >"order.lua" <<'LUA'
box { lo = {0, 0, 0}, hi = {8.1, 8.1, 8.1} }
fcc { a = 4.05, cells = 2, mass = 26.98 }
simulation { dt = 0.001, steps = 3 }
engines { CellBinner {}, LJForce {}, ForceReset {}, Integrator {} }
LUA
"$mdsph" run order.lua --out setup >setup.log 2>&1
rc=$?
[[ $rc -eq 2 ]] && ok || bad "setup failure: status $rc (want 2): $(tail -2 setup.log)"
check setup setup/run.json 'r["status"] == 2 and "order.lua:4" in r["message"]' \
  'r["first_step"] is None and r["steps_run"] == 0 and r["params"] == []'
"$mdsph" run lj_crystal.lua --set cells=2 --steps 2 --out setup >setup2.log 2>&1
rc=$?
[[ $rc -eq 0 ]] && ok || bad "run after a setup failure: status $rc: $(tail -2 setup2.log)"
check after_setup setup/run.json 'r["status"] == 0 and r["last_step"] == 2'
# ... but not into a folder that holds other files, nor into a restart's folder.
mkdir other && echo notes >other/notes.txt
"$mdsph" run order.lua --out other >other.log 2>&1
rc=$?
[[ $rc -eq 2 && ! -e other/run.json ]] && ok || bad "setup failure into a folder of other files: status $rc, $(ls other)"
"$mdsph" run lj_crystal --restart other/notes.txt >other2.log 2>&1
rc=$?
[[ $rc -eq 2 && ! -e other/run.json ]] && ok || bad "failed restart: status $rc, $(ls other): $(tail -2 other2.log)"

# 5. SIGTERM: status 143 and the step it stopped after.
"$mdsph" run lj_crystal --set cells=2 --steps 100000000 --set vtk_every=0 --out term \
  >term.log 2>&1 &
pid=$!
for _ in $(seq 600); do
  grep -q "output in" term.log 2>/dev/null && break
  sleep 0.1
done
sleep 0.5
kill -TERM "$pid"
wait "$pid"
rc=$?
[[ $rc -eq 143 ]] && ok || bad "SIGTERM: status $rc (want 143): $(tail -2 term.log)"
check sigterm term/run.json 'r["status"] == 143' \
  're.fullmatch(r"stopped by SIGTERM after step [0-9]+ of 100000000", r["message"])' \
  'r["last_step"] == int(r["message"].split()[-3])'

# 6. A restart: its record replaces the first run's, with the checkpoint and the steps from it.
"$mdsph" run lj_crystal --set cells=2 --steps 3 --checkpoint-every 3 --out rs >rs.log 2>&1 &&
  "$mdsph" run lj_crystal --set cells=2 --steps 7 --restart rs/checkpoint.mdsph >>rs.log 2>&1
rc=$?
[[ $rc -eq 0 ]] && ok || bad "restart: status $rc: $(tail -3 rs.log)"
check restart rs/run.json 'r["status"] == 0 and r["restart"] == "rs/checkpoint.mdsph"' \
  'r["first_step"] == 3 and r["last_step"] == 7 and r["steps_run"] == 4'

# 7. Escaping: the output folder's name has a quote, a backslash, a tab and UTF-8.
weird=$'we"ird\\ \t d\xc3\xa9j\xc3\xa0'
"$mdsph" run lj_crystal --set cells=2 --steps 1 --out "$weird" >weird.log 2>&1
rc=$?
[[ $rc -eq 0 ]] && ok || bad "weird folder name: status $rc: $(tail -2 weird.log)"
check escaping "$weird/run.json" \
  "r[\"output_folder\"] == $("$py" -c 'import json, sys; print(json.dumps(sys.argv[1]))' "$weird")" \
  "r[\"command_line\"][-1] == r[\"output_folder\"]"
grep -q $'\t' "$weird/run.json" && bad "a raw tab in run.json" || ok

# 8. A scene that is nowhere: the message lists where mdsph looked.
"$mdsph" run no_such_scene >missing.log 2>&1
rc=$?
[[ $rc -eq 2 ]] && grep -q "cannot open scene file 'no_such_scene': not found (looked for no_such_scene, no_such_scene.lua, .*$src/scenes/no_such_scene.lua" missing.log && ok ||
  bad "missing scene: status $rc: $(cat missing.log)"

echo "run_record: $pass passed, $fail failed"
[[ $fail -eq 0 ]]
