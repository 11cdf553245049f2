#!/usr/bin/env bash
# Checkpoint and restart are bit-identical: N steps, a checkpoint, kill -9, a restart from the
# checkpoint, N more steps give the same files, byte for byte, as 2N uninterrupted steps — the
# history, the VTU series and its collection, and the final checkpoint, which holds every
# particle field and every engine's state. Also: checkpointing does not change the run; SIGTERM
# ends a run with exit 143, complete files and a checkpoint to continue from; a restart with
# other parameters, a damaged checkpoint and a fresh run into an old run's folder are refused;
# a restart touches only the files of the run's manifest (an edited history, a planted link or
# file, no step left, no manifest: refused).
# usage: restart.sh PATH/TO/mdsph SOURCE_DIR
set -uo pipefail
mdsph=$(realpath "$1")
src=$2
tmp=$(mktemp -d)
[[ -n ${KEEP:-} ]] || trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() {
  fail=$((fail + 1))
  echo "FAIL: $*"
}
# same A B WHAT: the two files are byte-identical.
same() { if cmp -s "$1" "$2"; then ok; else bad "$3: $1 and $2 differ ($(cmp "$1" "$2" 2>&1 | head -1))"; fi; }
last_vtu() { ls "$1"/*.vtu | sort | tail -1; }

# bit_identical NAME N SCENE SETS...: the kill -9 test of one scene (path from the source
# folder), 2N steps.
bit_identical() {
  local name=$1 n=$2 scene=$3
  shift 3
  local sets=("$@") steps=$((2 * n))
  local d=$tmp/$name
  mkdir -p "$d"
  local run=("$mdsph" run "$src/$scene" --threads 2 --steps "$steps" "${sets[@]}")
  "${run[@]}" --out "$d/whole" --checkpoint-every "$n" >"$d/whole.log" 2>&1 || bad "$name: uninterrupted run failed: $(tail -2 "$d/whole.log")"
  "${run[@]}" --out "$d/plain" >"$d/plain.log" 2>&1 || bad "$name: run without checkpoints failed"
  # The interrupted run: killed with SIGKILL as soon as its first checkpoint exists.
  "${run[@]}" --out "$d/cut" --checkpoint-every "$n" >"$d/cut.log" 2>&1 &
  local pid=$! waited=0
  until [[ -e $d/cut/checkpoint.mdsph ]] || ! kill -0 $pid 2>/dev/null; do
    sleep 0.02
    waited=$((waited + 1))
  done
  kill -9 $pid 2>/dev/null
  wait $pid
  local rc=$?
  if [[ $rc -ne 137 ]]; then
    bad "$name: the run to kill ended by itself (status $rc) before kill -9; make it longer"
    return
  fi
  cp "$d/cut/checkpoint.mdsph" "$d/first_checkpoint"
  "$mdsph" run "$src/$scene" --threads 2 --steps "$steps" "${sets[@]}" \
    --restart "$d/cut/checkpoint.mdsph" --checkpoint-every "$n" >"$d/restart.log" 2>&1 ||
    bad "$name: restart failed: $(tail -3 "$d/restart.log")"
  grep -q "restarted from .* at step $n " "$d/restart.log" || bad "$name: restart did not start at step $n: $(grep restarted "$d/restart.log")"
  for f in history.csv particles.pvd checkpoint.mdsph; do
    same "$d/whole/$f" "$d/cut/$f" "$name: $f after kill -9 and restart"
  done
  same "$(last_vtu "$d/whole")" "$(last_vtu "$d/cut")" "$name: last VTU after kill -9 and restart"
  [[ $(ls "$d/whole"/*.vtu | wc -l) -eq $(ls "$d/cut"/*.vtu | wc -l) ]] && ok || bad "$name: VTU counts differ"
  # XYZWriter's frames (nanoindent.lua xyz_every): the same files, none left from after the kill.
  local xyz
  for xyz in "$d/whole"/*.xyz; do
    [[ -e $xyz ]] || continue
    same "$xyz" "$d/cut/${xyz##*/}" "$name: ${xyz##*/} after kill -9 and restart"
  done
  [[ $(ls "$d/whole" | grep -c '\.xyz$') -eq $(ls "$d/cut" | grep -c '\.xyz$') ]] && ok || bad "$name: XYZ counts differ"
  ls "$d/cut"/*.tmp >/dev/null 2>&1 && bad "$name: temporary files left behind" || ok
  # Checkpointing itself changes nothing.
  same "$d/whole/history.csv" "$d/plain/history.csv" "$name: history with and without checkpoints"
  same "$(last_vtu "$d/whole")" "$(last_vtu "$d/plain")" "$name: last VTU with and without checkpoints"
  echo "$name: 2 x $n steps, kill -9 after the checkpoint of step $n, restart: $(wc -l <"$d/cut/history.csv") history lines, $(ls "$d/cut"/*.vtu | wc -l) VTU files"
}

# MDSPH_SANITIZER_PASS=1 (.ci/sanitize.sh): the instrumented binary is ~10x slower, so only the
# hybrid nanoindentation case, on fewer steps, and the refusals run; the Release pass runs all.
quick=${MDSPH_SANITIZER_PASS:-0}
indent=(--set cells_x=6 --set cells_z=6 --set md_layers=6 --set sph_layers=8 --set radius=8
  --set gap=0.3 --set speed=5 --set relax=0.05 --set vtk_every=40 --set map_average=10
  --set history_every=10 --set xyz_every=40)
if ((quick)); then
  bit_identical nanoindent 60 scenes/nanoindent.lua "${indent[@]}"
else
bit_identical nanoindent 300 scenes/nanoindent.lua "${indent[@]}"
# The graded slab with multiple time stepping, checkpointed between two element updates (step 290
# is not a multiple of the strides 8 and 16).
bit_identical nanoindent_graded_mts 290 scenes/nanoindent.lua "${indent[@]}" --set cells_x=8 \
  --set cells_z=8 --set levels=2 --set mts=true --set thickness=40
bit_identical rotating_cylinder 200 scenes/rotating_cylinder.lua --set vtk_every=50 --set history_every=10
bit_identical sorted_crystal 190 tests/robustness/sorted_crystal.lua

# kill -9 at random moments (a checkpoint every 7 steps: often in the middle of writing one),
# each time restarted from whatever checkpoint survived; after 8 kills the run may end: still the
# same files.
d=$tmp/random
"$mdsph" run "$src/tests/robustness/sorted_crystal.lua" --threads 2 --steps 600 --out "$d/whole" \
  >/dev/null 2>&1 || bad "random kills: uninterrupted run failed"
kills=0 restarts=0
for ((k = 0; k < 9; ++k)); do
  if [[ -e $d/cut/checkpoint.mdsph ]]; then
    extra=(--restart "$d/cut/checkpoint.mdsph")
    restarts=$((restarts + 1))
  else
    rm -rf "$d/cut"
    extra=(--out "$d/cut")
  fi
  "$mdsph" run "$src/tests/robustness/sorted_crystal.lua" --threads 2 --steps 600 \
    --checkpoint-every 7 "${extra[@]}" >"$d/log" 2>&1 &
  pid=$!
  if ((k < 8)); then
    sleep "0.$((RANDOM % 4 + 1))$((RANDOM % 10))"
    if kill -9 $pid 2>/dev/null; then kills=$((kills + 1)); fi
  fi
  wait $pid
  rc=$?
  [[ $rc -eq 0 ]] && break
  [[ $rc -eq 137 ]] || { bad "random kills: run ended with status $rc: $(tail -2 "$d/log")"; break; }
done
if [[ $rc -eq 0 ]]; then
  same "$d/whole/history.csv" "$d/cut/history.csv" "random kills: history"
  same "$d/whole/particles.pvd" "$d/cut/particles.pvd" "random kills: collection"
  same "$(last_vtu "$d/whole")" "$(last_vtu "$d/cut")" "random kills: last VTU"
  echo "random kills: $kills kill -9, $restarts restarts, then the run ended; files identical"
else
  bad "random kills: the run did not finish"
fi

# SIGTERM: finishes the step, writes a checkpoint and complete files, exit 143; the restart from
# that checkpoint ends where the uninterrupted run does.
d=$tmp/term
"$mdsph" run "$src/scenes/nanoindent.lua" --threads 2 --steps 600 "${indent[@]}" --out "$d" \
  --checkpoint-every 1000 >"$d.log" 2>&1 &
pid=$!
until [[ $(ls "$d"/*.vtu 2>/dev/null | wc -l) -ge 2 ]] || ! kill -0 $pid 2>/dev/null; do sleep 0.02; done
kill -TERM $pid
wait $pid
rc=$?
if [[ $rc -eq 143 ]] && grep -q "stopped by SIGTERM after step" "$d.log" && [[ -e $d/checkpoint.mdsph ]]; then ok; else bad "SIGTERM: status $rc, $(tail -2 "$d.log")"; fi
tail -c 1 "$d/history.csv" | od -c | grep -q '\\n' && ok || bad "SIGTERM: history.csv does not end with a complete row"
/usr/bin/python3 - "$d/particles.pvd" <<'PY' && ok || bad "SIGTERM: particles.pvd is not complete XML"
import sys, xml.etree.ElementTree as ET
ET.parse(sys.argv[1])
PY
"$mdsph" run "$src/scenes/nanoindent.lua" --threads 2 --steps 600 "${indent[@]}" \
  --restart "$d/checkpoint.mdsph" --checkpoint-every 1000 >"$d.restart.log" 2>&1 || bad "SIGTERM: restart failed: $(tail -2 "$d.restart.log")"
"$mdsph" run "$src/scenes/nanoindent.lua" --threads 2 --steps 600 "${indent[@]}" --out "$tmp/term_whole" \
  >/dev/null 2>&1 || bad "SIGTERM: uninterrupted run failed"
same "$tmp/term_whole/history.csv" "$d/history.csv" "SIGTERM: history after restart"
same "$(last_vtu "$tmp/term_whole")" "$(last_vtu "$d")" "SIGTERM: last VTU after restart"

fi  # quick

# Refusals (exit 2, with the reason).
ck=$tmp/nanoindent/first_checkpoint
expect() {
  local want=$1 pattern=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [[ $rc -eq $want ]] && grep -Eq -- "$pattern" <<<"$out"; then ok; else bad "$* -> status $rc (want $want): $(head -3 <<<"$out")"; fi
}
expect 2 "parameter 'radius' was 8 at the checkpoint, now 9" \
  "$mdsph" run "$src/scenes/nanoindent.lua" --steps 600 "${indent[@]}" --set radius=9 --restart "$ck" --out "$tmp/r1"
expect 2 "taken from scene nanoindent.lua, not rotating_cylinder.lua" \
  "$mdsph" run "$src/scenes/rotating_cylinder.lua" --restart "$ck" --out "$tmp/r2"
cp "$ck" "$tmp/damaged"
printf 'X' | dd of="$tmp/damaged" bs=1 seek=2000 conv=notrunc status=none
expect 2 "checksum does not match" "$mdsph" run "$src/scenes/nanoindent.lua" --steps 600 "${indent[@]}" --restart "$tmp/damaged" --out "$tmp/r3"
head -c 100 "$ck" >"$tmp/short"
expect 2 "not a valid mdsph checkpoint" "$mdsph" run "$src/scenes/nanoindent.lua" "${indent[@]}" --restart "$tmp/short" --out "$tmp/r4"
expect 2 "is not a checkpoint file \(it does not exist\)" "$mdsph" run "$src/scenes/nanoindent.lua" --restart "$tmp/none" --out "$tmp/r5"
expect 2 "holds files of an earlier run \(checkpoint.mdsph, history.csv" \
  "$mdsph" run "$src/scenes/nanoindent.lua" --steps 10 "${indent[@]}" --out "$tmp/nanoindent/whole"
expect 0 "" "$mdsph" run "$src/scenes/nanoindent.lua" --steps 10 "${indent[@]}" --out "$tmp/nanoindent/whole" --overwrite
if [[ ! -e $tmp/nanoindent/whole/checkpoint.mdsph && $(ls "$tmp/nanoindent/whole"/*.vtu | wc -l) -eq 1 ]]; then ok; else bad "--overwrite did not clear the old series"; fi
expect 2 "cannot be combined with --overwrite" "$mdsph" run "$src/scenes/nanoindent.lua" --restart "$ck" --overwrite

# What a restart may touch: only the files the run's manifest lists. A history edited since the
# checkpoint, a link planted at an output name, a user's file at a name of the series, a restart
# with no step left, and a folder without a manifest are refused (exit 2), the planted files
# untouched; a user's files beside the run survive the restart and --overwrite.
lj=("$mdsph" run "$src/scenes/lj_crystal.lua" --threads 2 --set cells=2 --set history_every=1
  --set vtk_every=5)
d=$tmp/own
"${lj[@]}" --steps 20 --checkpoint-every 10 --out "$d" >"$tmp/own.log" 2>&1 || bad "own: first run failed: $(tail -2 "$tmp/own.log")"
echo "a file of the user's" >"$tmp/victim"
cp "$tmp/victim" "$tmp/victim.orig"
fresh() { rm -rf "$tmp/$1" && cp -a "$d" "$tmp/$1" && echo "$tmp/$1"; }
e=$(fresh edited)
sed -i '3s/^1,/7,/' "$e/history.csv"  # the row of step 1, same length
expect 2 "the first [0-9]+ bytes of .*history.csv are not the ones the run had written at the checkpoint" \
  "${lj[@]}" --steps 30 --restart "$e/checkpoint.mdsph"
e=$(fresh nostep)
expect 2 "the checkpoint is of step 20 and this run ends at step 20 .*give --steps above 20" \
  "${lj[@]}" --steps 20 --restart "$e/checkpoint.mdsph"
expect 2 "the checkpoint is of step 20 and this run ends at step 5" \
  "${lj[@]}" --steps 5 --restart "$e/checkpoint.mdsph"
cmp -s "$d/history.csv" "$e/history.csv" && ok || bad "a refused restart changed history.csv"
e=$(fresh linked)
mv "$e/history.csv" "$tmp/victim_history"
cp "$tmp/victim_history" "$tmp/victim_history.orig"
ln -s "$tmp/victim_history" "$e/history.csv"
expect 2 "linked/history.csv is a symbolic link: mdsph writes only regular files and never through a link" \
  "${lj[@]}" --steps 30 --restart "$e/checkpoint.mdsph"
same "$tmp/victim_history" "$tmp/victim_history.orig" "restart through a link: the link's target"
e=$(fresh planted)
cp "$tmp/victim" "$e/particles_000025.vtu"  # a frame the restarted run would write
expect 2 "planted/particles_000025.vtu is in the output folder but is not a file mdsph wrote there" \
  "${lj[@]}" --steps 30 --restart "$e/checkpoint.mdsph"
same "$e/particles_000025.vtu" "$tmp/victim.orig" "restart: a user's file named like a frame"
e=$(fresh beside)
for f in notes.csv checkpoint_mine.mdsph mine.tmp particles_000030.vtu.bak; do cp "$tmp/victim" "$e/$f"; done
expect 0 "restarted from .* at step 20 " "${lj[@]}" --steps 30 --restart "$e/checkpoint.mdsph"
expect 0 "" "${lj[@]}" --steps 10 --out "$e" --overwrite
for f in notes.csv checkpoint_mine.mdsph mine.tmp particles_000030.vtu.bak; do
  same "$e/$f" "$tmp/victim.orig" "restart and --overwrite: a user's $f beside the run"
done
if [[ ! -e $e/checkpoint.mdsph && ! -e $e/particles_000030.vtu && -e $e/particles_000010.vtu ]]; then ok; else
  bad "--overwrite: the old run's files were not all removed: $(ls "$e")"
fi
e=$(fresh nomanifest)
rm "$e/manifest.mdsph"
expect 2 "nomanifest has no manifest.mdsph, the list of the files the checkpointed run wrote there" \
  "${lj[@]}" --steps 30 --restart "$e/checkpoint.mdsph"
e=$(fresh outside)
echo "../victim" >>"$e/manifest.mdsph"
expect 2 "manifest.mdsph:[0-9]+: '../victim' is not a file name of this folder" \
  "${lj[@]}" --steps 10 --out "$e" --overwrite
same "$tmp/victim" "$tmp/victim.orig" "a manifest listing ../victim: the file outside"

echo "restart: $pass passed, $fail failed"
[[ $fail -eq 0 ]]
