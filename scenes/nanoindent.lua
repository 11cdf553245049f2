-- Nanoindentation of an fcc Al slab, MD over SPH (Saitoh, Akagi, Okada; docs/physics.md §7, §10,
-- §13). The (010) surface faces +y; counted from the bottom, sph_layers (010) atomic layers of SPH
-- particles (the same fcc lattice, one particle per atom: mass 26.9815 amu, volume a0³/4) carry
-- md_layers layers of LJ atoms; the bottom fixed_layers are fixed; periodic in x and z. A rigid
-- sphere (Indenter, K (R - r)²) descends along -y at constant speed. MD-SPH pairs interact
-- through BridgeForce (option `bridge`). sph_layers = 0 with md_layers = 26 is the same slab in
-- full MD.
--
-- The model knobs (docs/user-guide.md, "A graded hybrid slab"), so that two command lines differ
-- only in the model: thickness (Å, the whole slab, rounded to whole cells), full_md = true (the
-- same slab, every particle an atom), levels = 1 (one SPH particle per atom, the paper's), 2 (a
-- band of fine_layers atomic-spacing SPH layers under the MD region, then SPH at 2x the spacing
-- to the bottom) or 3 (2x to mid_depth, then 4x), and mts = true (each SPH level on its own
-- power-of-two multiple of dt, TLSPH{mts}). levels > 1 and mts need formulation = total.
-- adaptive = true (docs/user-guide.md, "An adaptive hybrid slab") bounds the MD region in x and z
-- too, around the contact at the deepest indentation, with SPH shells of levels on every side
-- but the top (levels 3 and mts by default); `mdsph plan` prints what it derived.
--
-- Two presets, each filling only the parameters not given with --set (`mdsph plan` shows the
-- values a run uses and where each came from):
--   run = demo (default): 10 x 10 cells, 0.5 Å/ps (50 m/s), 2 Å gap, 22 ps, the first 3 ps damped
--         (the free surface and the interface settle before contact); minutes on 2 cores.
--         run = paper: the paper's run, 20 x 20 cells, 5 m/s, 10 Å gap, 600 ps (hours).
--   scheme = recommended (default): the force-based ghost correction (ghost = current), the
--         total-Lagrangian SPH side (formulation = total) with the atoms next to the interface
--         in its deformation gradient (atom_partners), and the cubic SPH material of the LJ
--         crystal (lj_cubic): it follows full MD within 5 % in the elastic branch and carries
--         full MD's stress below the interface within 10 % at d = 1 and 2 Å (at 3 Å too with
--         md_layers = 12; docs/results.md, "The cubic SPH solid under the indenter").
--         scheme = paper: the paper's options exactly (bridge B, no ghost correction,
--         updated-Lagrangian SPH, Table 1 material saitoh2010, no atom partners).
--
-- History: indenter_y, indenter_depth [A], indenter_force [eV/A]; control volumes under the
-- axis, 3 layers thick, above (MD) and below (SPH) the interface: cv_md_*, cv_sph_* [GPa]
-- (stress components and von Mises; MD averaged over `cv_window` steps).
local al = lj_aluminium
local p = params {
  run = { "demo", choices = { "demo", "paper" }, doc = "problem size: demo (minutes) or paper (the paper's run, hours)" },
  scheme = { "recommended", choices = { "recommended", "paper" }, doc = "recommended (ghost = current, formulation = total with atom partners, material = lj_cubic) or paper (bridge B, ghost none, updated SPH, saitoh2010)" },
  cells_x = { unset, type = "integer", doc = "fcc cells along x (run: demo 10, paper 20)" },
  cells_z = { unset, type = "integer", doc = "fcc cells along z (run: demo 10, paper 20)" },
  md_layers = { 8, doc = "(010) atomic layers of MD atoms on top" },
  sph_layers = { 18, doc = "(010) layers of SPH particles below (0 = full MD); thickness, when set, replaces it" },
  thickness = { unset, type = "number", unit = "Å", doc = "the whole slab's thickness, rounded to whole fcc cells (unset: md_layers + sph_layers layers)" },
  full_md = { false, doc = "true: the same slab with every particle an MD atom" },
  adaptive = { false, doc = "true: the MD region bounded in x and z as well, around the contact (radius at the deepest indentation + md_margin), inside shells of graded SPH (levels, fine_layers, mid_depth) on every side (formulation = total; docs/user-guide.md, \"An adaptive hybrid slab\")" },
  md_margin = { 8.0, unit = "Å", doc = "adaptive: the MD region's half width in x and z beyond the contact radius sqrt(R d) at the deepest indentation d (rounded up to whole cells)" },
  md_halfwidth = { unset, type = "number", unit = "Å", doc = "adaptive: the MD region's half width in x and z (unset: contact radius at the deepest indentation + md_margin)" },
  levels = { unset, type = "integer", doc = "SPH resolution levels: 1 = one SPH particle per atom (the paper's), 2 adds a level at 2x the spacing beyond fine_layers, 3 also a 4x level beyond mid_depth (formulation = total) (unset: 3 with adaptive, 1 otherwise)" },
  fine_layers = { unset, type = "integer", doc = "levels >= 2: (010) layers of SPH at the atomic spacing under (adaptive: around) the MD region (even; unset: 6, 4 with adaptive; 6 and 10 gave the same elastic branch within 0.1 %, and adaptive 4 and 6 within 0.2 %, docs/results.md)" },
  mid_depth = { 40.0, unit = "Å", doc = "levels = 3: depth of the 2x level (rounded to whole 2x cells)" },
  mts = { unset, type = "boolean", doc = "multiple time stepping: each SPH level on its own power-of-two multiple of dt (TLSPH{mts}, formulation = total) (unset: true with adaptive, false otherwise)" },
  mts_cfl = { unset, type = "number", doc = "mts: Courant factor that sets each level's step, s dt <= mts_cfl h / c_L with c_L the material's fastest wave (TLSPH{mts_cfl}; 0.3: with lj_consistent 8 dt at the atomic spacing, 16 dt at 2x and 4x (max_stride), with lj_cubic 4, 8, 16 dt; 0.36: with lj_cubic 8, 16, 16 dt at the same elastic branch within 0.1 %, docs/results.md) (unset: 0.36 with adaptive, 0.3 otherwise)" },
  cfl = { unset, type = "number", doc = "formulation = total: TLSPH's time-step guard, exit 3 when a particle's step (s dt with mts) exceeds cfl h / (c_L + |v|); at least mts_cfl (unset: the larger of 0.3 and mts_cfl)" },
  fixed_layers = { 4, doc = "bottom layers held fixed" },
  radius = { 20.0, unit = "Å", doc = "indenter radius R" },
  speed = { unset, type = "number", unit = "Å/ps", doc = "indenter speed (run: demo 0.5, paper 0.05 = 5 m/s)" },
  gap = { unset, type = "number", unit = "Å", doc = "initial gap between sphere and surface (run: demo 2, paper 10)" },
  K = { 10.0, unit = "eV/Å³", doc = "indenter force constant" },
  duration = { unset, type = "number", unit = "ps", doc = "simulated time (run: demo 22, paper 600)" },
  dt = { 0.001, unit = "ps", doc = "time step" },
  relax = { unset, type = "number", unit = "ps", doc = "damped relaxation of the free surface and the interface before contact, 0 = none (run: demo 3, paper 150)" },
  damping = { 2.0, unit = "1/ps", doc = "viscous damping rate during the relaxation" },
  bridge = { unset, choices = { "A", "B", "C" }, doc = "MD-SPH bridging option: A (LJ across), B (SPH form), C (mean) (scheme: B)" },
  bridge_core = { 0.0, unit = "Å", doc = "hard core of MD-SPH pairs (0 = off, the paper's B; 2.5 lets the deep updated-SPH run to 40 ps finish, docs/results.md)" },
  ghost = { unset, choices = { "none", "initial", "current" }, doc = "ghost-force correction of the bridge: none (the paper's), initial (dead load that balances the unstrained interface) or current (force-based: transition atoms feel the SPH particles as atoms) (scheme: recommended current, paper none)" },
  material = { unset, type = "string", doc = "SPH material: saitoh2010 (the paper's Table 1), lj_consistent (isotropic, elastically matched to the LJ crystal along [010]), lj_cubic (cubic: the LJ crystal's C11, C12, C44) or a .lua file from mdsph calibrate (scheme: recommended lj_cubic, paper saitoh2010)" },
  formulation = { unset, choices = { "updated", "total" }, doc = "SPH side: updated (SPHDensity + SPHStress + SPHForce, the paper's) or total (TLSPH, total-Lagrangian with hourglass control) (scheme: recommended total, paper updated)" },
  plasticity = { true, doc = "J2 plasticity of the SPH side (the material's hardening law); false: the SPH side stays elastic, as the dislocation-free crystal it replaces does until dislocations reach it" },
  atom_partners = { unset, type = "boolean", doc = "formulation = total: the SPH particles next to the MD region take the atoms within 2h as neighbours of their deformation gradient (TLSPH{atom_partners}: F at the interface centred, not one-sided) (unset: true under scheme = recommended with formulation = total, false otherwise)" },
  hourglass_damping = { 0.0, unit = "1/ps", doc = "SPHForce zero-energy-mode damping (formulation = updated; 0 = off, the paper's)" },
  hourglass_stiffness = { 10.0, doc = "TLSPH hourglass-control coefficient (formulation = total)" },
  cv_halfwidth = { 6.0, unit = "Å", doc = "half width in x and z of the control volumes" },
  cv_window = { unset, type = "integer", doc = "steps of the MD stress time average (unset: history_every)" },
  vtk_every = { unset, type = "integer", doc = "steps between VTU files, 0 = none (run: demo 2000, paper 20000)" },
  map_average = { unset, type = "integer", doc = "steps of the stress time average in each VTU file (run: demo 200, paper 1000)" },
  shrink_wrap = { true, doc = "the box grows along y to hold an atom that leaves the slab (sputtered by a deep or fast indentation; logged) instead of the watchdog stopping the run" },
  xyz_every = { 0, type = "integer", doc = "steps between extended-XYZ files particles_NNNNNN.xyz for OVITO (id, kind, group, velocity, force, stress and von_mises averaged as the VTU files), 0 = none" },
  history_every = { unset, type = "integer", doc = "steps between history rows (run: demo 100, paper 1000)" },
  presets = {
    run = {
      demo = { cells_x = 10, cells_z = 10, speed = 0.5, gap = 2.0, duration = 22.0, vtk_every = 2000,
               history_every = 100, map_average = 200, relax = 3.0 },
      paper = { cells_x = 20, cells_z = 20, speed = 0.05, gap = 10.0, duration = 600.0,
                vtk_every = 20000, history_every = 1000, map_average = 1000, relax = 150.0 },
    },
    scheme = {
      recommended = { bridge = "B", ghost = "current", formulation = "total", material = "lj_cubic" },
      paper = { bridge = "B", ghost = "none", formulation = "updated", material = "saitoh2010" },
    },
  },
  renamed = {
    tl_hourglass = "hourglass_stiffness (TLSPH's coefficient, formulation = total)",
    hourglass = "hourglass_damping (SPHForce, 1/ps, formulation = updated) or hourglass_stiffness (TLSPH, formulation = total)",
  },
}
p.cv_window = p.cv_window or p.history_every
if p.levels == nil then p.levels = p.adaptive and 3 or 1 end
if p.fine_layers == nil then p.fine_layers = p.adaptive and 4 or 6 end
if p.mts_cfl == nil then p.mts_cfl = p.adaptive and 0.36 or 0.3 end
if p.cfl == nil then p.cfl = math.max(0.3, p.mts_cfl) end
if p.mts == nil then p.mts = p.adaptive end
if p.atom_partners == nil then p.atom_partners = p.scheme == "recommended" and p.formulation == "total" end
if p.xyz_every < 0 then error("xyz_every must be >= 0 steps (0 = no XYZ files), got " .. p.xyz_every) end
if p.relax * p.speed >= p.gap then
  error(string.format("relax = %g ps must end before contact (gap / speed = %g ps)", p.relax, p.gap / p.speed))
end
local m = load_material(p.material)
if p.mts and p.mts_cfl > p.cfl then
  error(string.format("mts_cfl = %g exceeds cfl = %g: TLSPH's guard would stop the run at its first step; give cfl >= %g", p.mts_cfl, p.cfl, p.mts_cfl))
end
if p.formulation == "total" and p.hourglass_damping > 0 then
  error("hourglass_damping (SPHForce) applies to formulation = updated; TLSPH takes hourglass_stiffness")
end
local a = al.a0
local dl = a / 2                    -- (010) layer spacing
-- The slab: `layers` (010) atomic layers (whole cells), the top md_layers of them MD atoms.
local layers = p.md_layers + p.sph_layers
if p.thickness ~= nil then layers = 2 * math.floor(p.thickness / a + 0.5) end
local md_hybrid = p.md_layers       -- the MD layers of the hybrid (the control volumes' place)
if p.full_md then p.md_layers = layers end
p.sph_layers = layers - p.md_layers
if layers % 2 ~= 0 or p.md_layers < 0 or p.sph_layers < 0 or layers < 4 then
  error("md_layers + sph_layers must be even and >= 4 (whole fcc cells), got " .. layers)
end
if p.levels < 1 or p.levels > (p.adaptive and 4 or 3) then
  error("levels must be 1, 2 or 3 (4 with adaptive = true: an 8x level beyond 2 mid_depth), got " .. p.levels)
end
local graded = p.levels > 1 and p.sph_layers > 0
local adaptive = p.adaptive and not p.full_md
if p.adaptive and p.formulation ~= "total" then
  error("adaptive = true needs formulation = total (TLSPH: the graded shells around the MD region); got formulation = " .. p.formulation)
end
if p.atom_partners and p.formulation ~= "total" then
  error("atom_partners = true needs formulation = total (TLSPH's deformation gradient); got formulation = " .. p.formulation)
end
if (graded or p.mts) and p.formulation ~= "total" then
  error("levels > 1 and mts need formulation = total (TLSPH); the updated-Lagrangian engines use one smoothing length")
end
if p.fixed_layers < 0 or p.fixed_layers >= layers then
  error("fixed_layers must be in 0 .. " .. layers - 1 .. ", got " .. p.fixed_layers)
end

local W, D = p.cells_x * a, p.cells_z * a
local top = (layers - 1) * dl       -- y of the surface layer (the lowest layer is at y = 0)
local yc = top + p.radius + p.gap   -- initial indenter centre
box { lo = { 0, -a, 0 }, hi = { W, yc + p.radius + a, D }, periodic = { true, false, true },
      shrink_wrap = { false, p.shrink_wrap, false } }
if adaptive then
  -- Adaptive: the MD region is a box of whole cells around the axis, md_layers deep, wide enough
  -- for the contact at the deepest indentation plus md_margin; SPH shells around it on every
  -- side but the top (docs/user-guide.md, "An adaptive hybrid slab"): fine_layers layers at the
  -- atomic spacing, then mid_depth at 2x, then 4x to the slab's sides and bottom (levels = 3).
  -- The lattices are counted from the surface; the cells the coarsest level cannot fill at the
  -- bottom (the slab is whole atomic cells) are a band of finer cells there.
  if p.md_layers % 2 ~= 0 or p.md_layers < 2 or p.fine_layers % 2 ~= 0 or p.fine_layers < 4 then
    error("adaptive: md_layers (>= 2) and fine_layers (>= 4) must be even (whole cells), got " .. p.md_layers .. " and " .. p.fine_layers)
  end
  local f = 2 ^ (p.levels - 1)                  -- the coarsest cell, in atomic cells
  if p.cells_x % f ~= 0 or p.cells_z % f ~= 0 then
    error(string.format("adaptive, levels = %d: cells_x and cells_z must be multiples of %d (whole cells of the coarsest level), got %d x %d",
                        p.levels, f, p.cells_x, p.cells_z))
  end
  local dmax = p.speed * p.duration - p.gap     -- the deepest indentation (Å)
  local ac = 0.0                                -- its contact radius (Hertz: a² = R d)
  if dmax > 0 then ac = math.sqrt(p.radius * math.min(dmax, p.radius)) end
  local hw = p.md_halfwidth or ac + p.md_margin
  if hw < ac + al.cutoff then
    error(string.format("adaptive: md_halfwidth = %g Å leaves less than an LJ cutoff (%g Å) between the contact (radius %.3g Å at the deepest indentation d = %.3g Å) and the SPH; give md_halfwidth >= %.3g",
                        hw, al.cutoff, ac, dmax, ac + al.cutoff))
  end
  if dmax + al.cutoff > p.md_layers * dl then
    error(string.format("adaptive: the indenter reaches d = %.3g Å (speed x duration - gap), within an LJ cutoff (%g Å) of the SPH below the %d MD layers (%.3g Å); give md_layers >= %d or a shorter run",
                        dmax, al.cutoff, p.md_layers, p.md_layers * dl, 2 * math.ceil((dmax + al.cutoff) / a)))
  end
  local nx, ny, nz = p.cells_x, layers // 2, p.cells_z
  local i0 = math.floor((W / 2 - hw) / a)       -- the MD region's first cell along x (and z)
  local k0 = math.floor((D / 2 - hw) / a)
  if i0 < 1 or k0 < 1 then
    error(string.format("adaptive: the MD region (half width %.3g Å = contact radius %.3g Å + md_margin) does not fit in the slab (%g x %g Å) with SPH beside it; give cells_x and cells_z >= %d, or a smaller md_margin, radius or indentation",
                        hw, ac, W, D, f * math.ceil(2 * (math.ceil(hw / a) + 1) / f)))
  end
  local y_md = (layers - p.md_layers) * dl      -- the lowest MD layer
  local md = fcc { a = a, cells = { nx - 2 * i0, p.md_layers / 2, nz - 2 * k0 }, mass = al.mass,
                   origin = { i0 * a, y_md, k0 * a } }
  local core = { lo = { i0 * a - a / 4, y_md - dl / 2, k0 * a - a / 4 },
                 hi = { (nx - i0) * a - a / 4, top + dl / 2, (nz - k0) * a - a / 4 } }
  local lv = { { spacing = al.spacing, width = p.fine_layers * dl } }
  if p.levels >= 2 then lv[2] = { spacing = 2 * al.spacing, width = p.mid_depth } end
  if p.levels >= 3 then lv[3] = { spacing = 4 * al.spacing, width = 2 * p.mid_depth } end
  if p.levels >= 4 then lv[4] = { spacing = 8 * al.spacing } end
  lv[#lv].width = nil
  local r = ny % f                              -- bottom cells left over by the coarsest level
  local bottom = -dl / 2 + r * a
  if r > 0 then
    local band, c = {}, f // 2
    while c >= 1 do                              -- the larger cells on top, next to the coarsest level
      if r & c ~= 0 then band[#band + 1] = { spacing = c * al.spacing, depth = c * a } end
      c = c // 2
    end
    sph_block { lo = { -a / 4, -dl / 2, -a / 4 }, hi = { W - a / 4, bottom, D - a / 4 }, lattice = "fcc",
                density = al.rho0, h_factor = 1.3, levels = band }
  end
  local ok, n, info = pcall(sph_shells, { lo = { -a / 4, bottom, -a / 4 }, hi = { W - a / 4, top + dl / 2, D - a / 4 },
                                          core = core, anchor = { "lo", "hi", "lo" }, lattice = "fcc",
                                          density = al.rho0, h_factor = 1.3, levels = lv })
  if not ok then
    error(string.format("adaptive: the slab (%d x %d cells, %.4g Å thick) cannot hold levels = %d around the MD region (fine_layers = %d, mid_depth = %g Å): %s; give a larger slab or fewer levels",
                        nx, nz, layers * dl, p.levels, p.fine_layers, p.mid_depth, (tostring(n):gsub("^.-sph_shells: ", ""):gsub("; give fewer levels or a larger block$", ""))))
  end
  note(string.format("adaptive: deepest indentation %.3g Å (speed x duration - gap), contact radius %.3g Å", dmax, ac))
  note(string.format("MD region: x %.4g .. %.4g, y %.4g .. %.4g, z %.4g .. %.4g Å (%d x %d cells, %d layers): %d atoms",
                     core.lo[1], core.hi[1], core.lo[2], core.hi[2], core.lo[3], core.hi[3], nx - 2 * i0, nz - 2 * k0, p.md_layers, md))
  for k, l in ipairs(info) do
    note(string.format("SPH level %d (spacing %.4g Å): box x %.4g .. %.4g, y %.4g .. %.4g, z %.4g .. %.4g Å less level %d's: %d particles",
                       k, lv[k].spacing, l.lo[1], l.hi[1], l.lo[2], l.hi[2], l.lo[3], l.hi[3], k - 1, l.count))
  end
  if r > 0 then note(string.format("bottom band (%d atomic cells of finer SPH under the coarsest level): y %.4g .. %.4g Å", r, -dl / 2, bottom)) end
  if p.fixed_layers > 0 then
    select { region = { lo = { -a, -a, -a }, hi = { W + a, (p.fixed_layers - 0.5) * dl, D + a } }, group = "fixed" }
  end
elseif not graded then
  fcc { a = a, cells = { p.cells_x, layers / 2, p.cells_z }, mass = al.mass }
  if p.sph_layers > 0 then
    select { layers = { 0, p.sph_layers - 1 }, kind = "sph" }
  end
  if p.fixed_layers > 0 then
    select { layers = { 0, p.fixed_layers - 1 }, group = "fixed" }
  end
else
  -- Graded: MD atoms on top, then SPH in levels (docs/user-guide.md, "A graded hybrid slab"):
  -- fine_layers layers at the atomic spacing, 2x cells to mid_depth (levels = 3), then 4x cells
  -- (or 2x, levels = 2) to the bottom, the same physical slab as the uniform one (bottom face at
  -- -dl/2). The cell counts are whole cells of each level that add up to the slab's.
  if p.md_layers % 2 ~= 0 or p.fine_layers % 2 ~= 0 or p.fine_layers < 4 then
    error("levels > 1: md_layers and fine_layers must be even (whole cells), fine_layers >= 4")
  end
  local coarse = 2 ^ (p.levels - 1)
  if p.cells_x % coarse ~= 0 or p.cells_z % coarse ~= 0 then
    error(string.format("levels = %d: cells_x and cells_z must be multiples of %d (whole cells of the coarsest level), got %d x %d",
                        p.levels, coarse, p.cells_x, p.cells_z))
  end
  local fine = p.fine_layers / 2                -- cells at the atomic spacing
  local rest = layers / 2 - p.md_layers / 2 - fine
  local c2, c3 = rest // 2, 0                    -- cells of the 2x and 4x levels (in their own size)
  if p.levels == 3 then
    c2 = math.max(1, math.floor(p.mid_depth / (2 * a) + 0.5))
    c3 = (rest - 2 * c2) // 4
    local left = rest - 2 * c2 - 4 * c3
    if left >= 2 then c2, left = c2 + 1, left - 2 end
    fine = fine + left
    if c3 < 1 then error("levels = 3: the slab is too thin for a 4x level below mid_depth; make thickness larger") end
  else
    fine = fine + rest - 2 * c2
  end
  if c2 < 1 then error("levels >= 2: the slab is too thin for a 2x level below fine_layers; make thickness larger") end
  local y_md = (layers - p.md_layers) * dl      -- the lowest MD layer
  fcc { a = a, cells = { p.cells_x, p.md_layers / 2, p.cells_z }, mass = al.mass, origin = { 0, y_md, 0 } }
  local lv = { { spacing = al.spacing, depth = fine * a }, { spacing = 2 * al.spacing, depth = c2 * 2 * a } }
  if p.levels == 3 then lv[3] = { spacing = 4 * al.spacing, depth = c3 * 4 * a } end
  sph_block { lo = { -a / 4, -dl / 2, -a / 4 }, hi = { W - a / 4, y_md - dl / 2, D - a / 4 },
              lattice = "fcc", density = al.rho0, h_factor = 1.3, levels = lv }
  if p.fixed_layers > 0 then
    select { region = { lo = { -a, -a, -a }, hi = { W + a, (p.fixed_layers - 0.5) * dl, D + a } }, group = "fixed" }
  end
end
-- Control volumes on the indenter axis, 3 layers thick: the SPH layers just below the MD/SPH
-- interface, and the first 3 MD layers above the transition region (the 3 MD layers nearest the
-- interface are bridged: their virial stress carries the interface relaxation, see
-- docs/results.md). In full MD the same layers, so the two runs compare like for like.
local s = p.sph_layers > 0 and p.sph_layers or (p.full_md and layers - md_hybrid or 18)
local cx, cz, hw = W / 2, D / 2, p.cv_halfwidth
select { region = { lo = { cx - hw, (s + 2.5) * dl, cz - hw }, hi = { cx + hw, (s + 5.5) * dl, cz + hw } },
         group = "cv_md" }
select { region = { lo = { cx - hw, (s - 3.5) * dl, cz - hw }, hi = { cx + hw, (s - 0.5) * dl, cz + hw } },
         group = "cv_sph" }
if p.sph_layers > 0 then
  sph { spacing = al.spacing, h_factor = 1.3, rho0 = al.rho0 }
end
simulation { dt = p.dt, steps = math.floor(p.duration / p.dt + 0.5) }

local coupled = {}
if p.sph_layers > 0 then
  local hardening = not p.plasticity and "none" or nil
  local bridge = { option = p.bridge, core = p.bridge_core, ghost_correction = p.ghost }
  if p.formulation == "updated" then
    coupled = sph_solid { formulation = "updated", material = m, correction = "none", hardening = hardening,
                          hourglass_damping = p.hourglass_damping, bridge = bridge }
  else
    -- TLSPH gives the SPH particles their stress, density and SPH-SPH forces; sph_solid adds
    -- SPHDensity for the atoms' densities (their volumes in the bridge).
    coupled = sph_solid { formulation = "total", material = m, alpha = 1.0, beta = 1.0, hardening = hardening,
                          hourglass_stiffness = p.hourglass_stiffness, bridge = bridge,
                          mts = p.mts, mts_cfl = p.mts and p.mts_cfl or nil, cfl = p.cfl,
                          atom_density = (graded or adaptive) and "near_sph" or nil,
                          atom_partners = p.atom_partners }
  end
end
local every, window = p.history_every, math.min(p.cv_window, p.history_every)
engines {
  ForceReset {},
  -- TLSPH keeps its own SPH pairs: the list holds the MD-MD and MD-SPH pairs only.
  CellBinner { skin = 1.0, sph_pairs = p.formulation ~= "total" },
  LJForce { epsilon = al.epsilon, sigma = al.sigma, cutoff = al.cutoff, shift = true },
  coupled,
  Indenter { radius = p.radius, K = p.K, x = cx, y = yc, z = cz, vy = -p.speed },
  Integrator { fixed = { "fixed" }, damping = p.relax > 0 and p.damping or 0.0, damping_until = p.relax },
  Probe { name = "cv_md", group = "cv_md", field = "stress", every = every, window = window },
  Probe { name = "cv_md_vm", group = "cv_md", field = "von_mises", every = every, window = window },
  Probe { name = "cv_sph", group = "cv_sph", field = "stress", every = every },
  Probe { name = "cv_sph_vm", group = "cv_sph", field = "von_mises", every = every },
  VTKWriter { every = p.vtk_every, average = math.min(p.map_average, math.max(p.vtk_every, 1)) },
  p.xyz_every > 0 and XYZWriter { every = p.xyz_every, average = math.min(p.map_average, p.xyz_every),
                                  fields = { "velocity", "force", "stress", "von_mises" } } or {},
  History { every = every },
}
