#!/usr/bin/env bash
# Full disks and other I/O errors stop a run with exit status 4 and a message naming the file
# and the reason — never a crash, never exit 0 — and leave no temporary file behind; the last
# complete checkpoint survives a full disk and still restarts. A small tmpfs is the full disk
# (mounting needs root: without it those cases are reported as skipped); a file-size limit
# (ulimit -f) and /dev/full need nothing.
# usage: disk_full.sh PATH/TO/mdsph SOURCE_DIR
set -uo pipefail
mdsph=$(realpath "$1")
src=$2
tmp=$(mktemp -d)
mounts=()
cleanup() {
  for m in "${mounts[@]}"; do umount "$m" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
pass=0 fail=0 skipped=0
ok() { pass=$((pass + 1)); }
bad() {
  fail=$((fail + 1))
  echo "FAIL: $*"
}
# expect STATUS PATTERN CMD...: exit status and a message matching PATTERN (extended regex).
expect() {
  local want=$1 pattern=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [[ $rc -eq $want ]] && grep -Eq -- "$pattern" <<<"$out"; then ok; else bad "$* -> status $rc (want $want, /$pattern/): $(tail -3 <<<"$out")"; fi
}
no_tmp() { if ls "$1"/*.tmp >/dev/null 2>&1; then bad "temporary files left in $1: $(ls "$1"/*.tmp)"; else ok; fi; }
# small_disk NAME KB: a tmpfs of KB kilobytes at $tmp/NAME (returns 1 when it cannot be mounted).
small_disk() {
  mkdir -p "$tmp/$1"
  if mount -t tmpfs -o size="$2"k tmpfs "$tmp/$1" 2>/dev/null; then
    mounts+=("$tmp/$1")
    return 0
  fi
  echo "skipped: cannot mount a tmpfs at $tmp/$1 (needs root)"
  skipped=$((skipped + 1))
  return 1
}
crystal=("$mdsph" run "$src/scenes/lj_crystal.lua" --threads 2)

# History fills the disk.
if small_disk hist 64; then
  expect 4 "I/O error: cannot write .*history.csv: No space left on device" \
    "${crystal[@]}" --out "$tmp/hist/run" --set steps=3000 --set vtk_every=0 --set history_every=1
  no_tmp "$tmp/hist/run"
  # The run record: written with status 4 if it still fits, else said on stderr; either way the
  # exit status and the first message stay those of the history's error.
  rm -rf "$tmp/hist/run"
  out=$("${crystal[@]}" --out "$tmp/hist/run" --set steps=3000 --set vtk_every=0 \
    --set history_every=1 2>&1)
  rc=$?
  first=$(grep -m1 '^mdsph: I/O error' <<<"$out")
  if [[ $rc -eq 4 && $first == *history.csv* ]] &&
    { grep -q '"status": 4' "$tmp/hist/run/run.json" 2>/dev/null ||
      grep -q "run record run.json could not be written either: .*No space left" <<<"$out"; }; then
    ok
  else
    bad "run record on a full disk: status $rc: $(tail -3 <<<"$out")"
  fi
  no_tmp "$tmp/hist/run"
fi
# A VTU file does not fit (VTK's own file writer crashes here; mdsph writes the file itself).
if small_disk vtu 48; then
  expect 4 "I/O error: cannot write .*particles_000000.vtu.tmp: No space left on device" \
    "${crystal[@]}" --out "$tmp/vtu/run" --set steps=10 --set vtk_every=10
  no_tmp "$tmp/vtu/run"
fi
# The disk fills while a checkpoint is written: the previous checkpoint stays whole and restarts.
"${crystal[@]}" --out "$tmp/ref" --set steps=100 --set vtk_every=0 --set history_every=0 \
  --checkpoint-every 100 >/dev/null 2>&1 || bad "reference checkpoint run failed"
size_kb=$(($(stat -c %s "$tmp/ref/checkpoint.mdsph") / 1024))
if small_disk ckpt $((size_kb * 3 / 2 + 8)); then
  expect 4 "I/O error: cannot write .*checkpoint.mdsph.tmp: No space left on device" \
    "${crystal[@]}" --out "$tmp/ckpt/run" --set steps=300 --set vtk_every=0 --set history_every=0 \
    --checkpoint-every 100
  no_tmp "$tmp/ckpt/run"
  mkdir -p "$tmp/again" && cp "$tmp/ckpt/run/"* "$tmp/again/"
  expect 0 "restarted from .* at step 100 " "${crystal[@]}" --set steps=300 --set vtk_every=0 \
    --set history_every=0 --restart "$tmp/again/checkpoint.mdsph"
fi
# A read-only file system.
if small_disk ro 64; then
  mkdir -p "$tmp/ro/run" && mount -o remount,ro "$tmp/ro"
  # The first write is the output folder's lock (lock.mdsph).
  expect 4 "I/O error: cannot write .*lock.mdsph: Read-only file system" \
    "${crystal[@]}" --out "$tmp/ro/run" --set steps=10
fi
# A file-size limit: write(2) fails with EFBIG (SIGXFSZ is ignored), as on a full disk.
expect 4 "I/O error: cannot write .*history.csv: File too large" \
  bash -c "ulimit -f 20; exec \"\$@\"" _ "${crystal[@]}" --out "$tmp/limit" --set steps=3000 \
  --set vtk_every=0 --set history_every=1
no_tmp "$tmp/limit"
expect 4 "I/O error: cannot write .*particles_000000.vtu.tmp: File too large" \
  bash -c "ulimit -f 20; exec \"\$@\"" _ "${crystal[@]}" --out "$tmp/limit2" --set steps=10 --set vtk_every=10
no_tmp "$tmp/limit2"
# A LAMMPS data file (LAMMPSDataWriter, 33 kB) does not fit.
expect 4 "I/O error: cannot write .*atoms_final.data.tmp: File too large" \
  bash -c "ulimit -f 20; exec \"\$@\"" _ "$mdsph" run "$src/scenes/md_from_lammps_data.lua" \
  --set input="$src/tests/data/lammps/lj_ppp.data" --set vtk_every=0 --steps 0 --out "$tmp/limit3"
no_tmp "$tmp/limit3"
# Standard output that cannot be written (the timing table, a plan, the engine reference).
expect 4 "cannot write standard output" bash -c "\"\$@\" >/dev/full" _ "${crystal[@]}" \
  --out "$tmp/stdout" --set steps=5
expect 4 "cannot write standard output" bash -c "\"\$@\" >/dev/full" _ "$mdsph" engines --markdown
expect 4 "cannot write standard output" bash -c "\"\$@\" >/dev/full" _ "$mdsph" plan "$src/scenes/lj_crystal.lua"
# An output folder that cannot be created: a file stands where it should be.
touch "$tmp/file"
expect 2 "cannot create output folder .*file/sub" "${crystal[@]}" --out "$tmp/file/sub" --set steps=5

echo "disk_full: $pass passed, $fail failed, $skipped skipped"
[[ $fail -eq 0 ]]
