#!/usr/bin/env bash
# Nothing written where it does not belong (docs/outputs.md, "The output folder"): a symbolic
# link at any name a run writes (its files, their temporary NAME.tmp, run.json, the checkpoint,
# the manifest, the lock) is refused with exit 2 and its target left byte for byte as it was; a
# user's file at a name the run would write is refused, with or without --overwrite; --overwrite
# removes exactly the files of the manifest; a second run on a folder in use exits 2 at once
# naming the first one's PID and command; the lock of a run killed with -9 is taken over.
# (The restart cases are in restart.sh, the batch cases in tests/batch.sh.)
# usage: output_safety.sh PATH/TO/mdsph SOURCE_DIR
set -uo pipefail
mdsph=$(realpath "$1")
src=$(realpath "$2")
tmp=$(mktemp -d)
[[ -n ${KEEP:-} ]] || trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() {
  fail=$((fail + 1))
  echo "FAIL: $*"
}
expect() { # WANT PATTERN COMMAND...: exit status and a line of the output
  local want=$1 pattern=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [[ $rc -eq $want ]] && grep -Eq -- "$pattern" <<<"$out"; then ok; else bad "$* -> status $rc (want $want, /$pattern/): $(head -3 <<<"$out")"; fi
}
untouched() { # WHAT: the victim is as it was, and the link still points at it
  if cmp -s "$tmp/victim" "$tmp/victim.orig"; then ok; else bad "$1: the link's target was written"; fi
}
cd "$tmp" || exit 1
echo "a file of the user's, outside every output folder" >victim
cp victim victim.orig
lj=("$mdsph" run "$src/scenes/lj_crystal.lua" --threads 1 --set cells=2 --set history_every=1
  --set vtk_every=5 --set steps=10)

# 1. A link at each name a fresh run writes, or at the temporary name of one.
for name in history.csv particles.pvd particles_000000.vtu particles_000010.vtu run.json \
  checkpoint.mdsph manifest.mdsph lock.mdsph history.csv.tmp particles.pvd.tmp \
  particles_000005.vtu.tmp run.json.tmp checkpoint.mdsph.tmp; do
  d=$tmp/link_${name//./_}
  mkdir -p "$d" && ln -s "$tmp/victim" "$d/$name"
  expect 2 "$name is a symbolic link: mdsph writes only regular files and never through a link" \
    "${lj[@]}" --out "$d" --checkpoint-every 5
  untouched "link at $name"
  [[ -L $d/$name && $(readlink "$d/$name") == "$tmp/victim" ]] && ok || bad "link at $name: the link itself was replaced"
  [[ -e $d/history.csv && ! -L $d/history.csv ]] && bad "link at $name: the run wrote history.csv anyway" || ok
done
# A dangling link is a link too (it would create the file it points to).
d=$tmp/dangling && mkdir -p "$d" && ln -s "$tmp/created_through_a_link" "$d/history.csv"
expect 2 "history.csv is a symbolic link" "${lj[@]}" --out "$d"
[[ -e $tmp/created_through_a_link ]] && bad "a dangling link's target was created" || ok
# A History file of another name (not *.csv), a link and a user's file.
scene=$tmp/notes.lua
cat >"$scene" <<'EOF'
box { lo = { 0, 0, 0 }, hi = { 8.12, 8.12, 8.12 } }
fcc { a = 4.06, cells = 2, mass = 26.98 }
simulation { dt = 0.001, steps = 4 }
engines { ForceReset {}, CellBinner {}, LJForce { epsilon = 0.4, sigma = 2.62, cutoff = 3.9 }, Integrator {}, History { every = 1, file = "notes.txt" } }
EOF
d=$tmp/notes_link && mkdir -p "$d" && ln -s "$tmp/victim" "$d/notes.txt"
expect 2 "notes.txt is a symbolic link" "$mdsph" run "$scene" --out "$d"
untouched "History{file = notes.txt} at a link"
d=$tmp/notes_mine && mkdir -p "$d" && cp victim "$d/notes.txt"
for extra in "" --overwrite; do
  expect 2 "notes.txt is a file this run would write \(notes.txt\), but it is not one mdsph wrote there" \
    "$mdsph" run "$scene" --out "$d" $extra
  cmp -s "$d/notes.txt" victim.orig && ok || bad "a user's notes.txt ${extra:-without --overwrite}: overwritten"
done
# ... and a history of the run's own is rewritten by --overwrite.
d=$tmp/notes_own
expect 0 "" "$mdsph" run "$scene" --out "$d"
expect 2 "holds files of an earlier run \(history|notes.txt" "$mdsph" run "$scene" --out "$d"
expect 0 "" "$mdsph" run "$scene" --out "$d" --overwrite
[[ $(wc -l <"$d/notes.txt") -eq 6 ]] && ok || bad "--overwrite: notes.txt has $(wc -l <"$d/notes.txt") lines, not 6"

# 2. --overwrite removes exactly the manifest's files: a user's measurements beside the run, of
#    any name (*.csv, checkpoint*, *.vtu, *.tmp), stay byte for byte.
d=$tmp/beside
expect 0 "" "${lj[@]}" --out "$d" --checkpoint-every 5
mine=(my_measurements.csv checkpoint_notes.txt reference_000003.vtu draft.tmp watchdog_notes.txt)
for f in "${mine[@]}"; do cp victim "$d/$f"; done
expect 0 "" "${lj[@]}" --out "$d" --overwrite --set steps=5
for f in "${mine[@]}"; do cmp -s "$d/$f" victim.orig && ok || bad "--overwrite removed or changed a user's $f"; done
[[ ! -e $d/checkpoint.mdsph && ! -e $d/particles_000010.vtu && -e $d/particles_000005.vtu ]] && ok ||
  bad "--overwrite left the old run's files: $(ls "$d")"
grep -qx "my_measurements.csv" "$d/manifest.mdsph" && bad "the manifest lists a user's file" || ok
# A user's file at a name the new run would write: refused before the earlier run's files go.
cp victim "$d/particles_000020.vtu"
expect 2 "particles_000020.vtu is a file this run would write \(particles_NNNNNN.vtu\), but it is not one mdsph wrote there" \
  "${lj[@]}" --out "$d" --overwrite --set steps=20
cmp -s "$d/particles_000020.vtu" victim.orig && ok || bad "a user's particles_000020.vtu was changed"
[[ -e $d/particles_000005.vtu && -e $d/history.csv ]] && ok || bad "a refused --overwrite removed the earlier run's files"

# 3. One run per folder: a second run exits 2 at once, naming the first one; the first goes on
#    (stopped by SIGTERM here, with complete files and its record).
d=$tmp/busy
"$mdsph" run "$src/scenes/lj_crystal.lua" --threads 1 --set cells=3 --set vtk_every=0 \
  --steps 100000000 --out "$d" >"$tmp/first.log" 2>&1 &
pid=$!
for _ in $(seq 1 300); do
  [[ -s $d/lock.mdsph ]] && break
  sleep 0.02
done
start=$(date +%s%N)
expect 2 "busy is in use by another mdsph PID $pid \(mdsph run .*lj_crystal.lua .*--out $d\), since 20[0-9-]+T" \
  "${lj[@]}" --out "$d" --overwrite
took=$((($(date +%s%N) - start) / 1000000))
((took < 3000)) && ok || bad "the second run took $took ms to give up"
kill -0 $pid 2>/dev/null && ok || bad "the first run did not survive the second one's refusal"
kill -TERM $pid
wait $pid
rc=$?
[[ $rc -eq 143 ]] && ok || bad "the first run, next to a refused second one, ended with $rc: $(tail -2 "$tmp/first.log")"
[[ -e $d/run.json ]] && grep -q '"status": 143' "$d/run.json" && ok || bad "the first run's run.json is missing or not status 143"
grep -q "history.csv" "$d/manifest.mdsph" && ! grep -q "in use" "$d/run.json" && ok || bad "the refused run touched the first one's record or manifest"
[[ -s $d/lock.mdsph ]] && bad "the lock file still names a holder after the run ended" || ok
# A run killed with -9 leaves its lock file; the next run takes the lock over, with a note.
d=$tmp/killed
"$mdsph" run "$src/scenes/lj_crystal.lua" --threads 1 --set cells=3 --set vtk_every=0 \
  --steps 100000 --out "$d" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 300); do
  [[ -s $d/lock.mdsph ]] && break
  sleep 0.02
done
sleep 0.2
kill -9 $pid
wait $pid 2>/dev/null
expect 0 "took over the lock of .*killed left by PID $pid \(mdsph run .*\), .*which ended without releasing it" \
  "${lj[@]}" --out "$d" --overwrite

echo "output_safety: $pass passed, $fail failed"
[[ $fail -eq 0 ]]
