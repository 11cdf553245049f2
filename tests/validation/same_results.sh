#!/usr/bin/env bash
# Same results, to the digit: run short versions of every shipped scene with two mdsph binaries
# and compare what they write (history.csv and every VTU file, byte for byte).
#
#   [OLD_ROOT=DIR] bash tests/validation/same_results.sh OLD_MDSPH NEW_MDSPH [OUT_DIR [CASE...]]
#
# OLD_ROOT is a checkout of the old version (git worktree add DIR REV): the old binary then runs
# the old scene files, so a change of the scenes themselves is compared too. A case is
# "name|arguments" or "name|old arguments|new arguments" (when a parameter was renamed).
#
# A refactor or a move must change no result: run this with the binary before and after the change.
# Every case sets the options it depends on explicitly, so a change of a scene's defaults does not
# show up as a difference. Prints one line per case (same / DIFFERENT) and exits 1 on any difference.
#
# TOL=1e-9 (say): a speed-up that reorders sums changes results at the rounding level; a case whose
# files differ is then compared numerically (compare_outputs.py: worst difference relative to each
# column's or array's magnitude, particles matched by id) and counts as "close" within TOL.
set -uo pipefail
old=$1 new=$2
out=${3:-$(mktemp -d)}
root=$(cd "$(dirname "$0")/../.." && pwd)
old_root=${OLD_ROOT:-$root}
mkdir -p "$out"
export OMP_NUM_THREADS=${THREADS:-1}

cases=(
  "lj_crystal|scenes/lj_crystal.lua --steps 100 --set cells=3 --set vtk_every=50"
  "nanoindent_paper|scenes/nanoindent.lua --steps 300 --set cells_x=4 --set cells_z=4 --set formulation=updated --set ghost=none --set material=saitoh2010 --set bridge=B --set vtk_every=150"
  "nanoindent_tl_consistent|scenes/nanoindent.lua --steps 300 --set cells_x=4 --set cells_z=4 --set formulation=total --set ghost=current --set material=lj_consistent --set atom_partners=false --set bridge=B --set vtk_every=150"
  "nanoindent_recommended|scenes/nanoindent.lua --steps 300 --set cells_x=4 --set cells_z=4 --set formulation=total --set ghost=current --set material=lj_cubic --set atom_partners=true --set bridge=B --set vtk_every=150"
  "nanoindent_initial_c|scenes/nanoindent.lua --steps 200 --set cells_x=4 --set cells_z=4 --set formulation=updated --set ghost=initial --set material=saitoh2010 --set bridge=C --set vtk_every=100"
  "nanoindent_paper_flag|scenes/nanoindent.lua --steps 300 --set cells_x=4 --set cells_z=4 --set vtk_every=150 --set scheme=paper"
  "nanoindent_adaptive|scenes/nanoindent.lua --steps 300 --set adaptive=true --set cells_x=16 --set cells_z=16 --set thickness=80 --set duration=8 --set radius=20 --set vtk_every=150"
  "nanoindent_full_md|scenes/nanoindent.lua --steps 200 --set cells_x=4 --set cells_z=4 --set sph_layers=0 --set md_layers=26 --set vtk_every=100"
  "plate_updated|scenes/plate.lua --steps 200 --set formulation=updated --set vtk_every=100"
  "plate_total|scenes/plate.lua --steps 200 --set formulation=total --set vtk_every=100"
  "rotation_driven_scale|scenes/rotating_cylinder.lua --steps 100 --set radius=20 --set core_radius=8 --set torque=scale --set correction=gradient"
  "rotation_free_corrected|scenes/rotating_cylinder.lua --steps 100 --set radius=20 --set mode=free --set correction=full"
  "rotation_driven_plain|scenes/rotating_cylinder.lua --steps 100 --set radius=20 --set core_radius=8 --set correction=none"
  "rotation_driven_gauss|scenes/rotating_cylinder.lua --steps 100 --set radius=20 --set core_radius=8 --set torque=gauss"
  "rotation_total|scenes/rotating_cylinder.lua --steps 100 --set radius=20 --set core_radius=8 --set formulation=total"
  "wave|scenes/wave.lua --steps 200 --set vtk_every=100"
  "hertz_updated|scenes/hertz.lua --steps 100 --set width=16 --set depth_particles=10 --set formulation=updated"
  "hertz_total|scenes/hertz.lua --steps 100 --set width=16 --set depth_particles=10 --set formulation=total"
  "tension_md|scenes/tension_md.lua --steps 200"
  "tension_sph|scenes/tension_sph.lua --steps 200"
)
if (($#>3)); then
  keep=("${@:4}"); sel=()
  for c in "${cases[@]}"; do for k in "${keep[@]}"; do [[ ${c%%|*} == "$k" ]] && sel+=("$c"); done; done
  cases=("${sel[@]}")
fi

status=0
for c in "${cases[@]}"; do
  IFS='|' read -r name args new_args <<<"$c"
  for side in old new; do
    bin=$old dir=$old_root a=$args
    [[ $side == new ]] && bin=$new dir=$root a=${new_args:-$args}
    rm -rf "$out/$side/$name"; mkdir -p "$out/$side/$name"
    # shellcheck disable=SC2086
    (cd "$dir" && "$bin" run $a --out "$out/$side/$name" >"$out/$side/$name.log" 2>&1)
    echo $? >"$out/$side/$name.rc"
  done
  rc_old=$(cat "$out/old/$name.rc") rc_new=$(cat "$out/new/$name.rc")
  verdict=same
  if [[ $rc_old != "$rc_new" ]]; then
    verdict="DIFFERENT (exit $rc_old vs $rc_new)"
  else
    for f in $(cd "$out/old/$name" && ls); do
      [[ $f == *.pvd ]] && continue       # lists file names only
      [[ $f == run.json ]] && continue    # times, commit and command line differ by design
      if ! cmp -s "$out/old/$name/$f" "$out/new/$name/$f"; then verdict="DIFFERENT ($f)"; break; fi
    done
    if [[ $verdict == DIFFERENT* && -n ${TOL:-} ]]; then
      if report=$(/usr/bin/python3 "$root/tests/validation/compare_outputs.py" "$out/old/$name" \
        "$out/new/$name" "$TOL" | tail -n1); then
        verdict="close: $report"
      else
        verdict="DIFFERENT: $report"
      fi
    fi
    n_old=$(ls "$out/old/$name" | grep -vcx run.json) n_new=$(ls "$out/new/$name" | grep -vcx run.json)
    [[ $verdict == same && $n_old != "$n_new" ]] && verdict="DIFFERENT (files: $n_old vs $n_new)"
  fi
  [[ $verdict == same || $verdict == close* ]] || status=1
  printf '%-26s exit %s  %s\n' "$name" "$rc_new" "$verdict"
done
exit $status
