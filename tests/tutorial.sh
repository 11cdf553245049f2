#!/usr/bin/env bash
# docs/tutorial.md cannot rot: every line of its ```sh blocks runs, in order, as one bash script
# (set -euo pipefail) in a scratch folder that looks like the repository root (build/ is this
# build, scenes/ and viz/ the source tree's). Then the outputs the tutorial promises are checked:
# the single run's files (history, VTU series, XYZ series with von_mises, run.json, figures), the
# sweep's summary (three radii, ok, collected depth and force equal to the rows' histories), the
# second batch skipping all three rows, and the force-depth plot.
# usage: tutorial.sh PATH/TO/mdsph SOURCE_DIR
set -uo pipefail
mdsph=$(readlink -f "$1")
src=$(readlink -f "$2")
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
ln -s "$(dirname "$mdsph")" build
ln -s "$src/scenes" scenes
ln -s "$src/viz" viz

# The script: the lines of every ```sh block, in order.
awk '/^```sh$/ {on = 1; next} /^```$/ {on = 0} on' "$src/docs/tutorial.md" >tutorial_commands.sh
n=$(grep -cv '^\s*$' tutorial_commands.sh)
if [[ $n -lt 10 ]]; then
  echo "FAIL: only $n commands found in docs/tutorial.md"
  exit 1
fi
echo "tutorial: running $n commands from docs/tutorial.md"
# Each command echoed before it runs (set -x), so a failure shows which one.
if ! bash -euo pipefail -x tutorial_commands.sh >tutorial.log 2>&1; then
  echo "FAIL: a command of docs/tutorial.md failed:"
  tail -30 tutorial.log
  exit 1
fi

pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() {
  fail=$((fail + 1))
  echo "FAIL: $*"
}
for f in out/tutorial/r12/history.csv out/tutorial/r12/particles.pvd out/tutorial/r12/run.json \
  out/tutorial/r12/particles_008000.vtu out/tutorial/r12/particles_000000.xyz \
  out/tutorial/r12/particles_008000.xyz out/tutorial/r12/figures_force.png \
  out/tutorial/r12/figures_stress.png out/tutorial/r12/von_mises.png out/tutorial/force_depth.png \
  out/tutorial/radii/summary.csv; do
  [[ -s $f ]] && ok || bad "$f missing or empty"
done
grep -q "skipped row(s) 1 2 3:" tutorial.log && ok || bad "the second batch did not skip rows 1 2 3"
# The XYZ header: box, periodicity, time, and the von_mises column.
"$py" - <<'PY' && ok || bad "particles_008000.xyz header"
import re, sys
lines = open("out/tutorial/r12/particles_008000.xyz").read().splitlines()
n, head = int(lines[0]), lines[1]
assert len(lines) == n + 2, (len(lines), n)
assert re.search(r'Lattice="[^"]+"', head) and re.search(r'pbc="T F T"', head), head
assert "von_mises:R:1" in head and "species:S:1:pos:R:3" in head, head
t = float(re.search(r'Time=([0-9.eE+-]+)', head).group(1))
assert abs(t - 8.0) < 1e-9, t
PY
# The sweep: three radii finished; the collected values are the rows' last history values; the
# force at the final depth grows with the radius (Hertz: F ∝ √R at equal depth).
"$py" - <<'PY' && ok || bad "summary.csv of the sweep"
import csv
rows = list(csv.DictReader(open("out/tutorial/radii/summary.csv")))
assert [r["radius"] for r in rows] == ["8", "10", "12"], rows
assert all(r["result"] == "ok" and r["status"] == "0" for r in rows), rows
for r in rows:
    last = list(csv.DictReader(open("out/tutorial/radii/%s/history.csv" % r["folder"])))[-1]
    assert r["indenter_force[eV/A]"] == last["indenter_force[eV/A]"], (r, last)
    assert r["indenter_depth[A]"] == last["indenter_depth[A]"], (r, last)
    assert float(r["indenter_depth[A]"]) > 2.0, r
f = [float(r["indenter_force[eV/A]"]) for r in rows]
assert f[0] < f[1] < f[2], f
print("forces at the final depth (eV/A):", f)
PY
echo "tutorial: $pass passed, $fail failed"
[[ $fail -eq 0 ]]
