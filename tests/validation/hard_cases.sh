#!/usr/bin/env bash
# Hard cases: runs that push the solver (fast indentation, deep indentation, fast rotation, large
# tensile strain, a high-speed impact, hot MD, time steps at the stability limit). Each must
# either complete with bounded energy and no NaN, or stop with the watchdog's message (or another
# guard's, exit status 3). A run that completes with absurd physics is FLAGGED; the criterion of
# each case is in the table. Writes docs/hard-cases.md.
#
#   tests/validation/hard_cases.sh            (from the repository root, with the build in build/)
#
# MDSPH=path/to/mdsph and OUT=folder (default: a temporary folder, removed at the end) override
# the defaults; THREADS (default 2) is passed to every run. About 4 minutes on 2 busy cores.
set -uo pipefail
mdsph=${MDSPH:-build/mdsph}
threads=${THREADS:-2}
py=/usr/bin/python3  # with vtk (the VTU files); the system Python, as in viz/
report=docs/hard-cases.md
[[ -x $mdsph ]] || { echo "no $mdsph: build first" >&2; exit 2; }
if [[ -n ${OUT:-} ]]; then
  out=$OUT
  mkdir -p "$out"
else
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
rows=$out/rows.md
: >"$rows"

# run NAME CHECK DESCRIPTION -- SCENE ARGS...: run one case, then judge it with CHECK (see the
# Python below) and append a table row.
run() {
  local name=$1 check=$2 what=$3
  shift 4
  local dir=$out/$name
  rm -rf "$dir"
  mkdir -p "$dir"
  local t0=$SECONDS rc
  "$mdsph" run "$@" --out "$dir" --threads "$threads" >"$dir/stdout" 2>"$dir/stderr"
  rc=$?
  local secs=$((SECONDS - t0))
  echo "$name: exit $rc in ${secs} s" >&2
  "$py" - "$name" "$check" "$what" "$rc" "$secs" "$dir" "mdsph run $*" >>"$rows" <<'PY'
import csv, glob, math, os, re, sys

name, check, what, rc, secs, d, cmd = sys.argv[1:]
rc = int(rc)
KB = 8.617333262e-5      # eV/K
MVV2E = 1.0364269e-4     # amu Å²/ps² -> eV


def history():
    path = os.path.join(d, "history.csv")
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    cols = {h: [] for h in rows[0]}
    for r in rows[1:]:
        for h, v in zip(rows[0], r):
            cols[h].append(float(v))
    return cols


def last_vtu():
    files = sorted(glob.glob(os.path.join(d, "particles_*.vtu")))
    if not files:
        return None
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(files[-1])
    r.Update()
    g = r.GetOutput()
    pd = g.GetPointData()
    a = {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k)) for k in range(pd.GetNumberOfArrays())}
    a["points"] = vtk_to_numpy(g.GetPoints().GetData())
    a["file"] = os.path.basename(files[-1])
    return a


def md_temperature(a, radius=None):
    """Temperature (K) of the free MD atoms (the fixed ones have zero velocity), from their
    velocities relative to their mean velocity (3 degrees of freedom each); with `radius`, only
    those within that distance of the slab's vertical centre line (the indenter's axis)."""
    import numpy as np
    sel = (a["kind"] == 0) & (np.abs(a["velocity"]).sum(1) > 0)
    if radius is not None:
        p = a["points"]
        cx, cz = 0.5 * (p[:, 0].min() + p[:, 0].max()), 0.5 * (p[:, 2].min() + p[:, 2].max())
        sel &= np.hypot(p[:, 0] - cx, p[:, 2] - cz) < radius
    v, m = a["velocity"][sel], a["mass"][sel]
    v = v - (m[:, None] * v).sum(0) / m.sum()
    ke = 0.5 * MVV2E * (m * (v * v).sum(1)).sum()
    return 2 * ke / (3 * sel.sum() * KB), int(sel.sum())


stderr = open(os.path.join(d, "stderr")).read()
failure = re.search(r"numerical failure: (.*)", stderr)
if rc == 0:
    outcome = "completed"
elif rc == 3 and failure and "watchdog:" in failure.group(1):
    outcome = "stopped by watchdog"
elif rc == 3:
    outcome = "stopped by another guard"
else:
    outcome = "other exit"

summary, flag = "", ""
h = history()
if rc != 0:
    msg = failure.group(1) if failure else (stderr.strip().splitlines() or ["(no message)"])[-1]
    msg = msg.replace(d + "/", "OUT/")  # the temporary output folder
    summary = msg
else:
    e = h.get("total[eV]", [])
    ke = h.get("kinetic[eV]", [])
    T = h.get("temperature[K]", [])
    if check == "md_hot":  # free MD atoms: hotter than Al melts?
        a = last_vtu()
        t_md, n = md_temperature(a)
        t_c, nc = md_temperature(a, 20.0)  # the indenter radius
        summary = f"MD-region temperature {t_md:.0f} K ({n} free atoms), contact zone (within " \
                  f"20 Å of the indenter axis) {t_c:.0f} K ({nc} atoms), {a['file']}; " \
                  f"E {e[0]:.2f} -> {e[-1]:.2f} eV"
        if max(t_md, t_c) > 933:
            flag = "FLAGGED: MD atoms above 933 K (the melting point of Al)"
    elif check == "nve":  # conserved energy, a bounded temperature
        n = int(re.search(r": (\d+) particles", stderr).group(1))
        drift = (e[-1] - e[0]) / n
        summary = f"E {e[0]:.4f} -> {e[-1]:.4f} eV ({drift:+.2e} eV/atom), T {T[0]:.0f} -> " \
                  f"{T[-1]:.0f} K (mean {sum(T[len(T)//2:]) / len(T[len(T)//2:]):.0f} K)"
        if abs(drift) > 1e-3:
            flag = "FLAGGED: total energy drifted by more than 1e-3 eV/atom"
    elif check == "ke_bounded":  # SPH, kinetic energy only at t = 0: it may not grow
        peak = max(ke)
        summary = f"kinetic energy {ke[0]:.4g} eV at t = 0, peak {peak:.4g}, final {ke[-1]:.4g} eV"
        if peak > 1.05 * ke[0]:
            flag = "FLAGGED: kinetic energy grew above its initial value (energy from nowhere)"
    elif check == "rotation":  # nothing flung faster than the rim
        a = last_vtu()
        import numpy as np
        r = np.hypot(a["points"][:, 0], a["points"][:, 1])
        speed = np.linalg.norm(a["velocity"], axis=1)
        rim = float(re.search(r"rim=([0-9.eE+-]+)", what).group(1))
        summary = f"fastest particle {speed.max():.1f} Å/ps (rim speed {rim:.1f} Å/ps), " \
                  f"outermost r = {r.max():.1f} Å ({a['file']}); KE {ke[-1]:.4g} eV"
        if speed.max() > 1.5 * rim:
            flag = "FLAGGED: particles faster than 1.5 x the rim speed (flung off)"
    elif check == "tension":  # gauge strain should follow the grips'
        top, bot = h["gauge_top_y[A]"], h["gauge_bottom_y[A]"]
        gauge = (top[-1] - bot[-1]) / (top[0] - bot[0]) - 1
        grip = float(re.search(r"strain=([0-9.]+)", cmd).group(1))
        syy = h.get("mid_yy[GPa]", [float("nan")])
        summary = f"gauge strain {gauge:.3f} at grip strain {grip}; mid sigma_yy {syy[-1]:.2f} " \
                  f"GPa (peak {max(syy):.2f}); KE {ke[-1]:.4g} eV"
        if not (0.5 * grip <= gauge <= 1.5 * grip):
            flag = "FLAGGED: gauge strain outside [0.5, 1.5] x the grip strain (the deformation " \
                   "localised or the block came apart)"
    else:
        summary = f"E {e[0]:.4g} -> {e[-1]:.4g} eV"
    if any(math.isnan(x) for col in h.values() for x in col):
        flag = "FLAGGED: NaN in history.csv"

cell = lambda s: s.replace("|", "\\|")
print(f"| {name} | {cell(what)} | `{cell(cmd)}` | {outcome} | {rc} | {secs} | {cell(summary)} | "
      f"{flag} |")
PY
}

# Nanoindentation (scenes/nanoindent.lua, scheme recommended: TLSPH + bridge B + ghost current;
# since 2026-12-22 with lj_cubic and atom partners, docs/hard-cases.md is of the scheme before),
# an 8 x 8-cell slab. The indenter moves from t = 0; the damped relaxation ends before contact.
nano="scenes/nanoindent.lua --set cells_x=8 --set cells_z=8"
# 500 m/s (5 Å/ps) to 8 Å below the surface (contact at 0.6 ps); the last VTU file holds the
# final state.
run nano_500ms md_hot "indenter at 500 m/s to 8 Å depth" -- $nano --set speed=5 --set gap=3 \
  --set relax=0.5 --set duration=2.2 --set vtk_every=2200 --set history_every=100
# Deep: 26 Å, through the 8 MD layers (16 Å) into the SPH, at 200 m/s (contact at 1.5 ps). An
# atom sputtered off the surface flies up out of the box (before 2026-12-25 the watchdog stopped
# the run at step 8351); the scene shrink-wraps y, so the box grows and the run goes on.
run nano_deep md_hot "indenter at 200 m/s to 26 Å depth (through the MD region)" -- $nano \
  --set speed=2 --set gap=3 --set relax=1 --set duration=14.5 --set vtk_every=14500 \
  --set history_every=500

# The adaptive hybrid (adaptive=true: MD box around the contact, SPH shells, mts) on the 150 Å
# slab under an indenter at 2 km/s (20 Å/ps) to 8 Å: the particles it drives reach 19 Å/ps, past
# the finest level's 8 dt stride (before 2026-12-25 TLSPH's guard stopped it at step 560); the
# strides halve where the speed asks (adapt_strides).
run nano_adaptive_2kms md_hot "adaptive hybrid, 150 Å slab, indenter at 2 km/s to 8 Å depth" -- \
  scenes/nanoindent.lua --set cells_x=20 --set cells_z=20 --set thickness=150 --set radius=30 \
  --set K=10 --set adaptive=true --set speed=20 --set gap=4 --set relax=0.15 --set duration=0.6 \
  --set vtk_every=600 --set history_every=20

# Fast rotation (scenes/rotating_cylinder.lua, driven core, R = 25 Å): the rim at half the
# shear-wave speed (omega R = 0.5 c_s = 32 Å/ps; hoop stress ~ (3 + nu)/8 rho0 omega^2 R^2 =
# 12 GPa, above the 7 GPa yield), then at c_s (dt = 4 fs for the SPH limit at 65 Å/ps).
run rotation_fast rotation "driven cylinder R = 25 Å, rim=32.4 Å/ps (0.5 c_s), 1 revolution" -- \
  scenes/rotating_cylinder.lua --set radius=25 --set core_radius=8 --set rim_ratio=0.5 \
  --set revolutions=1 --set vtk_every=240
run rotation_cs rotation "driven cylinder R = 25 Å, rim=64.8 Å/ps (c_s), 1 revolution" -- \
  scenes/rotating_cylinder.lua --set radius=25 --set core_radius=8 --set rim_ratio=1.0 \
  --set revolutions=1 --set dt=0.004 --set vtk_every=150

# Tension of the SPH block to 30 % strain (scenes/tension_sph.lua), at 0.05/ps.
ten="scenes/tension_sph.lua --set strain=0.3 --set rate=0.05 --set history_every=50"
run tension30 tension "SPH tension to 30 % strain, no artificial stress" -- $ten
run tension30_as tension "SPH tension to 30 % strain, artificial stress" -- $ten \
  --set artificial_stress=true

# An SPH ball (R = 4 spacings) on an SPH slab at 3 km/s (scenes/ball_impact.lua).
run ball_3kms ke_bounded "SPH ball on SPH slab at 3 km/s" -- scenes/ball_impact.lua \
  --set speed=30 --set duration=1
run ball_1kms ke_bounded "SPH ball on SPH slab at 1 km/s" -- scenes/ball_impact.lua \
  --set speed=10 --set duration=1.5

# MD at 900 K: 1800 K initial kinetic temperature, half of it goes into potential energy.
run md_900K nve "LJ crystal (6^3 cells) at ~900 K, 2000 steps of 1 fs" -- scenes/lj_crystal.lua \
  --set temperature=1800 --set steps=2000 --set vtk_every=0

# Time steps at the stability limit. MD (LJ crystal, 600 K initial = ~300 K): velocity Verlet
# runs 1000 steps of 10 fs (with a drift) and blows up within 300 steps of 12 fs.
run md_dt_below nve "LJ crystal at ~300 K, dt = 10 fs (just below the limit)" -- \
  scenes/lj_crystal.lua --set temperature=600 --set dt=0.010 --set steps=1000 --set vtk_every=0
run md_dt_above nve "LJ crystal at ~300 K, dt = 12 fs (just above the limit)" -- \
  scenes/lj_crystal.lua --set temperature=600 --set dt=0.012 --set steps=1000 --set vtk_every=0
# SPH (the cantilever plate, TLSPH, spacing 4 Å: the guard's limit 0.3 h/c_L = 0.011 ps).
run sph_dt_below ke_bounded "plate (TLSPH), dt = 0.0105 ps, just below the SPH limit" -- \
  scenes/plate.lua --set dt=0.0105 --set periods=0.5
run sph_dt_above ke_bounded "plate (TLSPH), dt = 0.0115 ps, just above the SPH limit" -- \
  scenes/plate.lua --set dt=0.0115 --set periods=0.5

{
  echo "# Hard cases"
  echo
  echo "Generated by \`tests/validation/hard_cases.sh\` (run from the repository root with the"
  echo "build in build/; $threads threads). Each case either completes, and is then judged by the"
  echo "criterion of its row, or stops with exit status 3 and the message of the check that"
  echo "stopped it: the watchdog (docs/user-guide.md, \"The watchdog\") or an engine's own guard"
  echo "(the SPH time-step limit, coincident atoms). \`OUT\` is the run's output folder. The"
  echo "state written at a watchdog stop is the state at detection: the step before it passed every"
  echo "check."
  echo
  echo "Criteria of the completed runs: *md_hot* flags MD atoms above 933 K, the melting point of"
  echo "aluminium: the free atoms of the MD region, and those within 20 Å (the indenter radius) of"
  echo "the indenter's axis, temperatures from the last VTU file's velocities relative to their mean;"
  echo "*nve* flags a total-energy drift over 1e-3 eV/atom; *ke_bounded* (SPH scenes whose only"
  echo "energy at t = 0 is kinetic, and whose history has no elastic energy) flags a kinetic energy"
  echo "above 1.05 x its initial value; *rotation* flags particles faster than 1.5 x the rim speed;"
  echo "*tension* flags a gauge strain outside [0.5, 1.5] x the grip strain. Any NaN in"
  echo "history.csv is flagged."
  echo
  echo "| case | what | command | outcome | exit | s | watchdog message / final state | flag |"
  echo "|---|---|---|---|---|---|---|---|"
  cat "$rows"
} >"$report"
echo "wrote $report" >&2
