#!/usr/bin/env bash
# `cmake --install` of the build folder into a temporary prefix P, then, from another folder,
# the installed binary: --version, `mdsph scenes`, and a run of a shipped scene by name, which
# must come from P/share/mdsph/scenes (run.json's scene path), with the viz scripts beside it;
# then the Debian package of the build (cpack -G DEB), unpacked and run the same way.
# usage: install.sh BUILD_DIR
set -uo pipefail
build=$1
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
P=$tmp/prefix
fail=0
bad() {
  fail=$((fail + 1))
  echo "FAIL: $*"
}

if ! cmake --install "$build" --prefix "$P" >"$tmp/install.log" 2>&1; then
  cat "$tmp/install.log"
  echo "FAIL: cmake --install"
  exit 1
fi
[[ -x $P/bin/mdsph ]] || bad "no $P/bin/mdsph"
[[ -f $P/share/mdsph/scenes/lj_crystal.lua && -f $P/share/mdsph/scenes/nanoindent.lua ]] ||
  bad "scenes not installed in $P/share/mdsph/scenes"
[[ -f $P/share/mdsph/viz/check_vtu.py ]] || bad "viz scripts not installed in $P/share/mdsph/viz"

mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere" || exit 1
"$P/bin/mdsph" --version | grep -Eq '^mdsph [0-9.]+ \(commit [^,]+, [A-Za-z]*\)$' ||
  bad "--version: $("$P/bin/mdsph" --version 2>&1)"
scenes=$("$P/bin/mdsph" scenes 2>&1)
rc=$?
[[ $rc -eq 0 ]] || bad "mdsph scenes: status $rc: $scenes"
grep -q "from $P/share/mdsph/scenes" <<<"$scenes" || bad "mdsph scenes does not list $P/share: $scenes"
grep -Eq '^  lj_crystal +Periodic Lennard-Jones aluminium fcc crystal' <<<"$scenes" ||
  bad "mdsph scenes: no lj_crystal line with its comment: $scenes"
[[ $(grep -c '^  ' <<<"$scenes") -eq $(ls "$P/share/mdsph/scenes"/*.lua | wc -l) ]] ||
  bad "mdsph scenes lists $(grep -c '^  ' <<<"$scenes") scenes"

"$P/bin/mdsph" run lj_crystal --set cells=2 --steps 3 --out o >run.log 2>&1
rc=$?
[[ $rc -eq 0 ]] || bad "installed run: status $rc: $(tail -3 run.log)"
"$py" -c 'import json, sys
r = json.load(open("o/run.json"))
assert r["status"] == 0 and r["last_step"] == 3, r
assert r["scene"] == sys.argv[1] + "/share/mdsph/scenes/lj_crystal.lua", r["scene"]' "$P" ||
  bad "run.json of the installed run"

# The Debian package (CPack) of the same build: unpacked (no root needed), its binary finds the
# scenes under its own usr/share/mdsph.
if (cd "$build" && cpack -G DEB -B "$tmp/pkg") >"$tmp/cpack.log" 2>&1; then
  deb=$(ls "$tmp"/pkg/mdsph_*.deb 2>/dev/null | head -1)
  if [[ -z $deb ]]; then
    bad "cpack wrote no .deb: $(tail -3 "$tmp/cpack.log")"
  else
    dpkg-deb -f "$deb" Depends | grep -q liblua5.4 || bad "the package does not depend on liblua5.4"
    dpkg-deb -x "$deb" "$tmp/unpacked"
    "$tmp/unpacked/usr/bin/mdsph" run lj_crystal --set cells=2 --steps 3 --out deb >deb.log 2>&1 ||
      bad "run of the packaged binary: $(tail -3 deb.log)"
    "$py" -c 'import json, sys
r = json.load(open("deb/run.json"))
assert r["status"] == 0 and r["scene"] == sys.argv[1] + "/usr/share/mdsph/scenes/lj_crystal.lua", r' \
      "$tmp/unpacked" || bad "run.json of the packaged run"
    [[ -f $tmp/unpacked/usr/share/doc/mdsph/tutorial.md ]] || bad "the package has no docs"
  fi
else
  bad "cpack -G DEB: $(tail -5 "$tmp/cpack.log")"
fi

[[ $fail -eq 0 ]] && echo "install: all checks passed"
[[ $fail -eq 0 ]]
