#!/usr/bin/env bash
# mdsph batch: a small sweep of the LJ crystal with one bad row (cells = 0, refused by the scene),
# two rows at a time. Checks summary.csv (parameters, result, status, wall time, collected final
# history values equal to the rows' own history.csv, the bad row's message), that --set applies
# to every row, resume (finished rows skipped, the failed one run again, a mended table runs only
# the mended row), a changed table refused, bad tables and a --collect typo refused (exit 2), and
# SIGTERM passed on to the running rows (exit 143, rows marked interrupted); no batch file written
# through a link or over a user's file, and two batches on one folder: one runs, one exits 2.
# usage: batch.sh PATH/TO/mdsph SOURCE_DIR
set -uo pipefail
mdsph=$(readlink -f "$1")
src=$(readlink -f "$2")
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() {
  fail=$((fail + 1))
  echo "FAIL: $*"
}
expect_status() { # NAME WANT GOT LOG
  if [[ $3 -eq $2 ]]; then ok; else bad "$1: exit status $3, expected $2: $(tail -5 "$4")"; fi
}
expect_in() { # NAME PATTERN FILE
  if grep -Eq -- "$2" "$3"; then ok; else bad "$1: no /$2/ in $3: $(tail -5 "$3")"; fi
}
# summary_check NAME PYTHON-EXPRESSION...: each true with rows = the summary's rows (dicts),
# hist(k) = the last row of row_00k/history.csv (dict) and B = the batch folder.
summary_check() {
  local name=$1
  shift
  local e
  for e in "$@"; do
    if "$py" -c 'import csv, json, sys
B = sys.argv[1]
rows = list(csv.DictReader(open(B + "/summary.csv")))
def hist(k):
    return list(csv.DictReader(open("%s/row_%03d/history.csv" % (B, k))))[-1]
def record(k):
    return json.load(open("%s/row_%03d/run.json" % (B, k)))
sys.exit(0 if eval(sys.argv[2]) else 1)' "$B" "$e"; then
      ok
    else
      bad "$name: $e does not hold in $B/summary.csv:"
      cat "$B/summary.csv"
    fi
  done
}

cd "$tmp" || exit 1
scene=$src/scenes/lj_crystal.lua
B=$tmp/sweep
printf '# two good rows and one the scene refuses\ncells temperature\n2 10\n0 10\n2   30\n' >table.txt
run_batch() { # LOG ARGS...
  local log=$1
  shift
  "$mdsph" batch "$scene" --table table.txt --out "$B" --jobs 2 --set steps=20 \
    --set history_every=10 --set vtk_every=0 --collect temperature,total,step "$@" >"$log" 2>&1
}

# 1. The sweep: one bad row, exit 1, the others finished.
run_batch first.log
expect_status "sweep with a bad row" 1 $? first.log
expect_in "sweep names the failed row" "failed: 2" first.log
summary_check "summary" \
  'len(rows) == 3' \
  '[r["result"] for r in rows] == ["ok", "failed", "ok"]' \
  '[r["status"] for r in rows] == ["0", "2", "0"]' \
  '[r["cells"] for r in rows] == ["2", "0", "2"] and [r["temperature"] for r in rows] == ["10", "10", "30"]' \
  '[r["folder"] for r in rows] == ["row_001", "row_002", "row_003"]' \
  'all(float(rows[k]["wall[s]"]) > 0 for k in (0, 2))' \
  '"cells must be at least 1" in rows[1]["message"]' \
  'rows[0]["temperature[K]"] == hist(1)["temperature[K]"] and rows[2]["total[eV]"] == hist(3)["total[eV]"]' \
  'rows[0]["step"] == "20" == hist(1)["step"] and rows[1]["temperature[K]"] == ""' \
  'float(rows[2]["temperature[K]"]) > float(rows[0]["temperature[K]"])' \
  '"steps=20" in record(1)["command_line"] and "temperature=30" in record(3)["command_line"]' \
  'record(1)["status"] == 0 and float(rows[0]["wall[s]"]) == round(record(1)["wall_seconds"], 3)'
sum1=$(md5sum "$B/row_001/run.json" "$B/row_003/history.csv")

# 2. Again: rows 1 and 3 are skipped (their files untouched), row 2 runs again and fails again.
run_batch second.log
expect_status "resume" 1 $? second.log
expect_in "resume says what it skipped" "skipped row\(s\) 1 3:" second.log
expect_in "resume runs the failed row" "row 2 \(cells=0 temperature=10\) started" second.log
if grep -q "row 1 (" second.log || grep -q "row 3 (" second.log; then bad "resume ran a finished row"; else ok; fi
[[ $(md5sum "$B/row_001/run.json" "$B/row_003/history.csv") == "$sum1" ]] && ok || bad "resume touched a finished row"
summary_check "summary after resume" '[r["result"] for r in rows] == ["ok", "failed", "ok"]' \
  'rows[0]["temperature[K]"] == hist(1)["temperature[K]"]'

# 3. The bad row mended: only it runs; exit 0.
printf 'cells temperature\n2 10\n2 20\n2 30\n' >table.txt
run_batch third.log
expect_status "mended table" 0 $? third.log
expect_in "mended table skips the rest" "skipped row\(s\) 1 3:" third.log
summary_check "summary of the mended table" '[r["result"] for r in rows] == ["ok"] * 3' \
  'rows[1]["total[eV]"] == hist(2)["total[eV]"] and rows[1]["message"] == "completed"'

# 3b. A row whose folder holds a failed run with other settings (a row that failed after its
#     scene loaded, then mended in the table): it runs again, nothing is refused.
"$py" -c 'import json, sys
r = json.load(open(sys.argv[1]))
r["status"] = 3
r["message"] = "numerical failure: made up for the test"
r["command_line"] = [a.replace("temperature=20", "temperature=99") for a in r["command_line"]]
json.dump(r, open(sys.argv[1], "w"))' "$B/row_002/run.json"
run_batch failed_other.log
expect_status "failed row with other settings" 0 $? failed_other.log
expect_in "failed row with other settings runs again" "row 2 \(cells=2 temperature=20\) started" failed_other.log
summary_check "summary after the failed row ran again" '[r["result"] for r in rows] == ["ok"] * 3' \
  '"temperature=20" in record(2)["command_line"] and record(2)["status"] == 0'

# 4. A changed row with a finished run in its folder: refused before anything runs.
printf 'cells temperature\n3 10\n2 20\n2 30\n' >table.txt
run_batch changed.log
expect_status "changed table" 2 $? changed.log
expect_in "changed table message" "row_001 holds a run with .*temperature=10.* row 1 \(table.txt:2\) is cells=3 temperature=10" changed.log
# ... and --overwrite runs every row again.
run_batch overwrite.log --overwrite
expect_status "--overwrite" 0 $? overwrite.log
if grep -q skipped overwrite.log; then bad "--overwrite skipped rows"; else ok; fi
summary_check "summary after --overwrite" '[r["cells"] for r in rows] == ["3", "2", "2"]' \
  'record(1)["particles"] == 108'

# 5. Bad tables and options: exit 2 with the table's file:line.
printf 'cells temperature\n2 10\n2\n' >ragged.txt
"$mdsph" batch "$scene" --table ragged.txt --out "$tmp/r" >ragged.log 2>&1
expect_status "ragged table" 2 $? ragged.log
expect_in "ragged table message" "ragged.txt:3: 1 value\(s\) for 2 parameter\(s\) \(cells temperature\)" ragged.log
printf 'cells cells\n2 2\n' >twice.txt
"$mdsph" batch "$scene" --table twice.txt --out "$tmp/r" >twice.log 2>&1
expect_status "name twice" 2 $? twice.log
expect_in "name twice message" "twice.txt:1: parameter 'cells' is named twice" twice.log
printf '# nothing\n' >empty.txt
"$mdsph" batch "$scene" --table empty.txt --out "$tmp/r" >empty.log 2>&1
expect_status "empty table" 2 $? empty.log
"$mdsph" batch "$scene" --table missing.txt >missing.log 2>&1
expect_status "missing table" 2 $? missing.log
expect_in "missing table message" "cannot read the table missing.txt" missing.log
printf 'cells\n2\n' >one.txt
"$mdsph" batch "$scene" --table one.txt --set cells=3 --out "$tmp/r" >both.log 2>&1
expect_status "--set and a column" 2 $? both.log
expect_in "--set and a column message" "'cells' is both in --set and a column" both.log
"$mdsph" batch "$scene" --table one.txt --jobs 0 >jobs.log 2>&1
expect_status "--jobs 0" 2 $? jobs.log
"$mdsph" batch "$scene" --table one.txt --out "$tmp/c" --set steps=2 --collect temprature >collect.log 2>&1
expect_status "--collect typo" 2 $? collect.log
expect_in "--collect typo message" "'temprature' is not a column of .*history.csv; its columns are step, time\[ps\]" collect.log

# 6. SIGTERM to the batch: passed on once to each running row, which stops with complete files;
#    the batch exits 143, the rows are marked interrupted, the rest not run.
printf 'cells\n3\n3\n3\n' >long.txt
"$mdsph" batch "$scene" --table long.txt --out "$tmp/long" --jobs 2 --threads 1 --set steps=100000000 \
  --set vtk_every=0 >term.log 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [[ $(grep -c started term.log) -ge 2 ]] && break
  sleep 0.1
done
sleep 1
kill -TERM "$pid"
wait "$pid"
expect_status "SIGTERM" 143 $? term.log
expect_in "SIGTERM passed on" "SIGTERM: passed on to 2 running row" term.log
B=$tmp/long summary_check "summary after SIGTERM" \
  '[r["result"] for r in rows] == ["interrupted", "interrupted", "not_run"]' \
  '[r["status"] for r in rows] == ["143", "143", ""]'

# 7. Output safety: nothing written through a link, two batches on one folder, a user's file.
printf 'cells\n2\n2\n' >two.txt
echo "a file of the user's" >victim.txt
cp victim.txt victim.orig
for name in summary.csv.tmp summary.csv row_001.log; do
  rm -rf "$tmp/links" && mkdir -p "$tmp/links" && ln -s "$tmp/victim.txt" "$tmp/links/$name"
  "$mdsph" batch "$scene" --table two.txt --out "$tmp/links" --set steps=2 >link.log 2>&1
  expect_status "link at $name" 2 $? link.log
  expect_in "link at $name message" "links/$name is a symbolic link: mdsph writes only regular files and never through a link" link.log
  cmp -s victim.txt victim.orig && ok || bad "link at $name: the link's target was written"
done
rm -rf "$tmp/mine" && mkdir -p "$tmp/mine" && cp victim.txt "$tmp/mine/summary.csv"
"$mdsph" batch "$scene" --table two.txt --out "$tmp/mine" --set steps=2 >mine.log 2>&1
expect_status "a user's summary.csv" 2 $? mine.log
expect_in "a user's summary.csv message" "mine/summary.csv is in the output folder but is not a file mdsph wrote there" mine.log
cmp -s "$tmp/mine/summary.csv" victim.orig && ok || bad "a user's summary.csv was overwritten"
# Two batches started together on one folder: one runs, the other exits 2 at once naming it.
printf 'cells temperature\n2 10\n2 20\n2 30\n2 40\n' >four.txt
both=("$mdsph" batch "$scene" --table four.txt --out "$tmp/shared" --jobs 1 --threads 1 --set steps=2000 --set vtk_every=0)
"${both[@]}" >a.log 2>&1 &
pa=$!
"${both[@]}" >b.log 2>&1 &
pb=$!
wait $pa
ra=$?
wait $pb
rb=$?
if [[ $ra -eq 0 && $rb -eq 2 ]]; then loser=b.log; elif [[ $ra -eq 2 && $rb -eq 0 ]]; then loser=a.log; else
  loser=a.log
  bad "two batches on one folder: exit statuses $ra and $rb, expected 0 and 2: $(tail -2 a.log) / $(tail -2 b.log)"
fi
expect_in "two batches: the second names the holder" "shared is in use by another mdsph PID [0-9]+ \\(mdsph batch .*four.txt" $loser
grep -q "started" $loser && bad "two batches: the refused one started a row" || ok
B=$tmp/shared summary_check "two batches: the folder is consistent" \
  '[r["result"] for r in rows] == ["ok"] * 4' \
  'all(record(k)["status"] == 0 for k in (1, 2, 3, 4))' \
  'all(int(hist(k)["step"]) == 2000 for k in (1, 2, 3, 4))'

echo "batch: $pass passed, $fail failed"
[[ $fail -eq 0 ]]
