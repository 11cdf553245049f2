-- mdsph prelude: Lua-side helpers loaded before every scene (compiled into the binary).
-- Units: mdsph works in LAMMPS "metal" units (Å, ps, eV, amu, K; stress eV/Å³).
-- Multiply a value by a unit to convert it into metal units: 5 * units.m_s is 0.05 Å/ps;
-- divide to convert back: stress / units.GPa is the stress in GPa.
-- The constants come from the C++ side, so they are defined once (load_scene pushes them as
-- `mdsph_constants` before this file runs; `mdsph engines` does not list them, docs/user-guide.md
-- does):
--   units         engine/core/units.hpp: A nm um m | ps fs ns s | eV meV amu K |
--                 eV_A3 GPa MPa Pa bar | A_ps m_s km_s | amu_A3 g_cm3 kg_m3 | eV_A nN
--   lj_aluminium  engine/material/presets.hpp: the Lennard-Jones aluminium of docs/physics.md §8
--                 (Halicioglu & Pound 1975): epsilon (eV), sigma, cutoff, a0 (Å), mass (amu),
--                 atomic_volume (Å³), rho0 (amu/Å³), spacing (Å, Ω0^(1/3))
--   materials     engine/material/presets.hpp: elastic-plastic materials for SPHStress and TLSPH
--                 (docs/physics.md §5, §13), keys are their parameter names, stresses in eV/Å³:
--                 saitoh2010 (Saitoh, Akagi, Okada, Table 1) and lj_consistent (the elastic
--                 constants of the LJ crystal, the plastic ones of Table 1), and the cubic
--                 lj_cubic (C11, C12, C44 of the LJ crystal from its lattice sums, identity
--                 orientation; with(materials.lj_cubic, { orientation = {{...}, {...}, {...}} })
--                 turns the crystal, docs/physics.md §5.7). A scene writes
--                 SPHStress(materials.saitoh2010) or, with changes,
--                 SPHStress(with(materials.saitoh2010, { hardening = "ludwik" })).
units = mdsph_constants.units
lj_aluminium = mdsph_constants.lj_aluminium
materials = mdsph_constants.materials
mdsph_constants = nil

-- What a scene can reach (lua/sandbox.cpp; docs/user-guide.md "What a scene can reach"): loadfile
-- and dofile read regular .lua files under the scene's folder, the shipped scenes' folders and
-- the folders of --lua-path (any with --trust-scene); load, loadfile and dofile take Lua source
-- text only (mode "t": a precompiled binary chunk is refused). `raise` is the error of a prelude
-- helper: it names the first scene line outside the prelude, however deeply helpers call each
-- other. The sandbox's functions stay local to the prelude.
local sandbox = mdsph_sandbox
mdsph_sandbox = nil
local raise = sandbox.raise
local raw_load = load

function dofile(name)
  local chunk, err = sandbox.loadfile_dofile(name)
  if chunk == nil then error(err, 0) end  -- err names the scene's line already
  return chunk()
end

function load(chunk, chunkname, mode, ...)
  if mode ~= nil and mode ~= "t" and mode ~= "bt" and mode ~= "tb" then
    raise("load: mode '" .. tostring(mode) .. "' is not allowed; a scene loads Lua source text only (mode \"t\")")
  end
  if type(chunk) == "string" and chunk:byte(1) == 27 then
    raise("load: the chunk is a precompiled (binary) Lua chunk; a scene loads Lua source text only")
  end
  local f, err = raw_load(chunk, chunkname, "t", ...)
  if f == nil and type(err) == "string" and err:find("attempt to load a binary chunk", 1, true) then
    raise("load: the chunk is a precompiled (binary) Lua chunk; a scene loads Lua source text only")
  end
  return f, err
end

-- A copy of table t with the entries of changes set (neither argument is modified).
function with(t, changes)
  local out = {}
  for k, v in pairs(t) do out[k] = v end
  for k, v in pairs(changes or {}) do out[k] = v end
  return out
end

-- A material by preset name (a key of `materials`) or from a Lua file that returns one (as
-- written by `mdsph calibrate --material FILE.lua`); a scene parameter `material` can then be
-- either: --set material=saitoh2010 or --set material=out/calibration/material.lua (with
-- --lua-path out/calibration unless the file lies in the scene's folder). The file is checked
-- whole against the material schema (every key it gives: E, nu, hardening and its parameters).
function load_material(name)
  if materials[name] ~= nil then return materials[name] end
  if type(name) == "string" and name:match("%.lua$") then
    local chunk, err = sandbox.loadfile_load_material(name)
    if chunk == nil then error(err, 0) end  -- err names the scene's line already
    local ok, m = pcall(chunk)
    if not ok then raise("load_material: material file '" .. name .. "' failed: " .. tostring(m)) end
    -- The whole file is checked here, every key it gives (whatever the scene changes later).
    sandbox.check_material(m, name)
    return m
  end
  -- The isotropic presets, then the cubic ones (C11, C12, C44), each group sorted.
  local valid, cubic = {}, {}
  for k, m in pairs(materials) do
    if m.C11 ~= nil then cubic[#cubic + 1] = k else valid[#valid + 1] = k end
  end
  table.sort(valid)
  table.sort(cubic)
  for _, k in ipairs(cubic) do valid[#valid + 1] = k end
  raise("unknown material '" .. tostring(name) .. "'; valid: " .. table.concat(valid, ", ") ..
        ", or a .lua file written by mdsph calibrate")
end

-- The SPH engines of an elastic-plastic solid, one vocabulary for every scene (docs/user-guide.md,
-- "Writing a scene"). Returns a list to splice into engines{...}:
--   formulation = "updated"  SPHDensity, SPHStress, [BridgeForce], SPHForce (the paper's scheme)
--               | "total"    [SPHDensity], TLSPH, [BridgeForce] (total-Lagrangian, hourglass control)
--   material    the material table (materials.saitoh2010, load_material(...))
--   hardening   replaces the material's hardening law ("none" runs elastic)
--   correction  updated only: "none" (plain SPH, the paper's), "gradient" (kernel-corrected
--               velocity gradient, the default) or "full" (also the corrected,
--               angular-momentum-conserving force)
--   alpha, beta artificial viscosity; artificial_stress (updated only, boolean)
--   hourglass_stiffness   TLSPH's hourglass-control coefficient (total only)
--   hourglass_damping     SPHForce's zero-energy-mode damping, 1/ps (updated only)
--   skin        builds a CellBinner{ skin = skin } first (updated only; TLSPH needs no list)
--   bridge      BridgeForce parameters: couple the solid to MD atoms (SPHDensity then also
--               gives the atoms their densities)
--   mts         total only: multiple time stepping, each particle on a power-of-two multiple
--               of dt from its own CFL limit (TLSPH{mts = true}); mts_cfl its Courant factor
--   atom_partners total only: TLSPH{atom_partners}, the atoms within 2h of an SPH particle are
--               neighbours of its deformation gradient (a centred F at the MD-SPH interface)
--   atom_density total only, with bridge: "all" (default) or "near_sph": only the atoms with
--               an SPH particle in the neighbour list get a density (the ones the bridge reads)
-- Keys left out take the engines' own defaults (mdsph engines).
function sph_solid(o)
  if type(o) ~= "table" then raise("sph_solid expects one table argument: sph_solid { formulation = ..., material = ... }") end
  local keys = { "formulation", "material", "hardening", "correction", "alpha", "beta",
                 "artificial_stress", "hourglass_stiffness", "hourglass_damping", "skin", "bridge",
                 "mts", "mts_cfl", "cfl", "atom_density", "atom_partners" }
  local known = {}
  for _, k in ipairs(keys) do known[k] = true end
  for k in pairs(o) do
    if not known[k] then
      raise("sph_solid: unknown key '" .. tostring(k) .. "'; valid keys: " .. table.concat(keys, ", "))
    end
  end
  if type(o.material) ~= "table" then
    raise("sph_solid: material must be a material table (materials.saitoh2010, load_material(...))")
  end
  local function only(formulation, key)
    if o[key] ~= nil and o.formulation ~= formulation then
      raise("sph_solid: " .. key .. " applies to formulation = " .. formulation ..
            ", not " .. tostring(o.formulation))
    end
  end
  local mat = with(o.material, { hardening = o.hardening })
  local list = {}
  local function add(e) list[#list + 1] = e end
  if o.formulation == "total" then
    for _, k in ipairs({ "correction", "artificial_stress", "hourglass_damping", "skin" }) do only("updated", k) end
    -- The bridge needs the atoms' density; TLSPH sets the SPH particles' own (rho0 / det F).
    if o.atom_density ~= nil and o.atom_density ~= "all" and o.atom_density ~= "near_sph" then
      raise("sph_solid: atom_density = " .. tostring(o.atom_density) .. " is not valid; valid: all, near_sph")
    end
    if o.bridge ~= nil then
      add(SPHDensity { sph = false, near_sph_only = o.atom_density == "near_sph" })
    end
    add(TLSPH(with(mat, { hourglass = o.hourglass_stiffness, alpha = o.alpha, beta = o.beta,
                          mts = o.mts, mts_cfl = o.mts_cfl, cfl = o.cfl, atom_partners = o.atom_partners })))
    if o.bridge ~= nil then add(BridgeForce(o.bridge)) end
    return list
  elseif o.formulation ~= "updated" then
    raise("sph_solid: formulation = " .. tostring(o.formulation) .. " is not valid; valid: updated, total")
  end
  only("total", "hourglass_stiffness")
  only("total", "mts")
  only("total", "mts_cfl")
  only("total", "cfl")
  only("total", "atom_density")
  only("total", "atom_partners")
  local corr = o.correction or "gradient"  -- the engines' defaults: SPHStress corrected
  if corr ~= "none" and corr ~= "gradient" and corr ~= "full" then
    raise("sph_solid: correction = " .. tostring(corr) .. " is not valid; valid: none, gradient, full")
  end
  if o.skin ~= nil then add(CellBinner { skin = o.skin }) end
  add(SPHDensity {})
  add(SPHStress(with(mat, { correction = corr ~= "none" })))
  if o.bridge ~= nil then add(BridgeForce(o.bridge)) end
  add(SPHForce { alpha = o.alpha, beta = o.beta, artificial_stress = o.artificial_stress,
                 correction = corr == "full", hourglass = o.hourglass_damping })
  return list
end

-- The force engines of an MD-SPH interface column (scenes/bridge_patch.lua, bridge_pulse.lua):
-- ForceReset, CellBinner, LJForce (LJ aluminium, shifted) and the elastic SPH side of `material`
-- (its hardening off) coupled to the atoms by BridgeForce(`bridge`): formulation "updated" without
-- kernel correction (the paper's engines), "total" TLSPH with alpha = beta = 1 (as nanoindent.lua).
function md_sph_column_forces(formulation, material, bridge)
  if formulation ~= "updated" and formulation ~= "total" then
    raise("md_sph_column_forces: formulation = " .. tostring(formulation) .. " is not valid; valid: updated, total")
  end
  local al = lj_aluminium
  local solid
  if formulation == "updated" then
    solid = sph_solid { formulation = "updated", material = material, hardening = "none",
                        correction = "none", bridge = bridge }
  else
    solid = sph_solid { formulation = formulation, material = material, hardening = "none",
                        alpha = 1.0, beta = 1.0, bridge = bridge }
  end
  return { ForceReset {},
           CellBinner { skin = 1.0, sph_pairs = formulation ~= "total" },
           LJForce { epsilon = al.epsilon, sigma = al.sigma, cutoff = al.cutoff, shift = true },
           solid }
end

-- LJ MD of atoms read from a file (scenes/md_from_xyz.lua, md_from_lammps_data.lua), in two
-- halves around the scene's reader:
--   local p = params(read_atoms_md_params { boundary = { "ppp", doc = "..." } })
--     the parameter specs they share (input, epsilon, sigma, cutoff, shift, atomic_volume, dt,
--     steps, skin, vtk_every: the LJ aluminium's constants by default) with the scene's own added;
--   engines(read_atoms_md_engines(p, { LAMMPSDataWriter {} }))
--     ForceReset, CellBinner (Morton-sorted at every list rebuild: a file's atoms come in any
--     order), LJForce, Integrator, VTKWriter (id, kind, velocity, force, mass, potential_energy,
--     stress, von_mises), History, then the scene's own engines.
function read_atoms_md_params(extra)
  if extra ~= nil and type(extra) ~= "table" then
    raise("read_atoms_md_params: give a table of the scene's own parameter specs (or nothing), got a " .. type(extra))
  end
  local al = lj_aluminium
  local specs = {
    input = { nil, type = "string", doc = "the file to read (required)" },
    epsilon = { al.epsilon, unit = "eV", doc = "LJ well depth" },
    sigma = { al.sigma, unit = "Å", doc = "LJ length" },
    cutoff = { al.cutoff, unit = "Å", doc = "LJ cutoff" },
    shift = { true, doc = "shift the LJ energy to zero at the cutoff" },
    atomic_volume = { al.atomic_volume, unit = "Å³", doc = "atomic volume for the per-atom stress" },
    dt = { 1.0e-3, unit = "ps", doc = "time step" },
    steps = { 0, doc = "number of steps" },
    skin = { 1.0, unit = "Å", doc = "Verlet skin" },
    vtk_every = { 1, doc = "steps between VTU files and history rows" },
  }
  for k, v in pairs(extra or {}) do specs[k] = v end
  return specs
end

function read_atoms_md_engines(p, more)
  if type(p) ~= "table" then
    raise("read_atoms_md_engines: give the parameters of params(read_atoms_md_params{...}) first, got a " .. type(p))
  end
  if more ~= nil and type(more) ~= "table" then
    raise("read_atoms_md_engines: give the scene's own engines as a list { Engine{...}, ... }, got a " .. type(more))
  end
  local list = {
    ForceReset {},
    CellBinner { skin = p.skin, sort_every = 1 },
    LJForce { epsilon = p.epsilon, sigma = p.sigma, cutoff = p.cutoff, shift = p.shift,
              atomic_volume = p.atomic_volume },
    Integrator {},
    VTKWriter { every = p.vtk_every, fields = { "id", "kind", "velocity", "force", "mass",
                                                "potential_energy", "stress", "von_mises" } },
    History { every = p.vtk_every },
  }
  for _, e in ipairs(more or {}) do list[#list + 1] = e end
  return list
end

-- Refuses a key of table o that is not in `keys` (a set), listing the valid ones.
local function only_keys(fname, o, keys)
  for k in pairs(o) do
    if not keys[k] then
      local valid = {}
      for name in pairs(keys) do valid[#valid + 1] = name end
      table.sort(valid)
      raise(fname .. ": unknown key '" .. tostring(k) .. "'; valid keys: " .. table.concat(valid, ", "))
    end
  end
end

-- The keys sph_block and sph_shells share: lattice ("sc" | "fcc", default sc), density (> 0),
-- levels (a non-empty list of { spacing = Å, <extent> = Å }); returns lattice and h_factor.
local function lattice_density_levels(fname, o, extent)
  local lattice = o.lattice or "sc"
  if lattice ~= "sc" and lattice ~= "fcc" then
    raise(fname .. ": lattice must be \"sc\" or \"fcc\", got " .. tostring(lattice))
  end
  if type(o.density) ~= "number" or not (o.density > 0) then
    raise(fname .. ": density must be a positive number (amu/Å³)")
  end
  if type(o.levels) ~= "table" or #o.levels < 1 then
    raise(string.format("%s: levels must be a list of { spacing = Å, %s = Å } (the last %s may be left out)",
                        fname, extent, extent))
  end
  return lattice, o.h_factor or 1.3
end

-- A block of SPH particles in levels of resolution (graded SPH; TLSPH handles the level steps,
-- docs/physics.md "Graded resolution"). The levels are stacked along `axis` from the `from` side
-- ("hi": the first level at hi, "lo": at lo); level k fills a band `depth` (Å) deep, the last
-- level the rest:
--   sph_block { lo = {x, y, z}, hi = {x, y, z}, axis = "y", from = "hi", lattice = "sc",
--               density = rho0, h_factor = 1.3, group = { ... },
--               levels = { { spacing = dx, depth = 20 }, { spacing = 2 * dx, depth = 40 },
--                          { spacing = 4 * dx } } }
-- spacing (Å) is the particle spacing V^(1/3): mass = density spacing³ and smoothing length
-- h = h_factor spacing. lattice = "sc" puts the particles on a simple cubic lattice of edge
-- spacing (the first at lo + spacing/2, as block{}); "fcc" on an fcc lattice of constant
-- a = spacing 4^(1/3) (4 particles per cell, the first at lo + a/4, as fcc{} with that origin).
-- Every band, and the block across, must hold whole lattice cells. Returns the number of
-- particles added.
function sph_block(o)
  if type(o) ~= "table" then raise("sph_block expects one table argument: sph_block { lo = ..., hi = ..., levels = ... }") end
  only_keys("sph_block", o, { lo = true, hi = true, axis = true, from = true, lattice = true, density = true,
                              h_factor = true, group = true, levels = true })
  local axes = { x = 1, y = 2, z = 3 }
  local ax = axes[o.axis or "y"]
  if ax == nil then raise("sph_block: axis must be \"x\", \"y\" or \"z\", got " .. tostring(o.axis)) end
  local from = o.from or "hi"
  if from ~= "hi" and from ~= "lo" then raise("sph_block: from must be \"hi\" or \"lo\", got " .. tostring(from)) end
  if type(o.lo) ~= "table" or type(o.hi) ~= "table" or #o.lo ~= 3 or #o.hi ~= 3 then
    raise("sph_block: lo and hi must be {x, y, z} (Å)")
  end
  local lattice, hf = lattice_density_levels("sph_block", o, "depth")
  local extent = o.hi[ax] - o.lo[ax]
  local used, added = 0.0, 0
  for k, lv in ipairs(o.levels) do
    local s = lv.spacing
    if type(s) ~= "number" or not (s > 0) then
      raise("sph_block: levels[" .. k .. "].spacing must be a positive number (Å)")
    end
    local depth = lv.depth
    if k == #o.levels then
      depth = depth or (extent - used)
    elseif type(depth) ~= "number" or not (depth > 0) then
      raise("sph_block: levels[" .. k .. "].depth must be a positive number (Å)")
    end
    if used + depth > extent + 1e-6 * s then
      raise(string.format("sph_block: the levels' depths (%g Å so far) exceed the block (%g Å along %s)",
                          used + depth, extent, o.axis or "y"))
    end
    local cell = lattice == "fcc" and s * 4 ^ (1 / 3) or s
    local blo, bhi = { o.lo[1], o.lo[2], o.lo[3] }, { o.hi[1], o.hi[2], o.hi[3] }
    if from == "hi" then
      bhi[ax] = o.hi[ax] - used
      blo[ax] = bhi[ax] - depth
    else
      blo[ax] = o.lo[ax] + used
      bhi[ax] = blo[ax] + depth
    end
    local cells = {}
    for d = 1, 3 do
      local len = bhi[d] - blo[d]
      cells[d] = math.floor(len / cell + 0.5)
      if cells[d] < 1 or math.abs(cells[d] * cell - len) > 1e-6 * cell then
        raise(string.format("sph_block: level %d (spacing %g Å, lattice cell %g Å) does not fit a whole number of cells into %g Å along %s",
                            k, s, cell, len, ({ "x", "y", "z" })[d]))
      end
    end
    local h = hf * s
    if lattice == "fcc" then
      added = added + fcc { a = cell, cells = cells, mass = o.density * s ^ 3, kind = "sph", h = h,
                            origin = { blo[1] + cell / 4, blo[2] + cell / 4, blo[3] + cell / 4 },
                            group = o.group }
    else
      added = added + block { lo = blo, hi = bhi, spacing = s, density = o.density, kind = "sph",
                              h = h, group = o.group }
    end
    used = used + depth
  end
  if used < extent - 1e-6 * o.levels[#o.levels].spacing then
    raise(string.format("sph_block: the levels fill %g of the block's %g Å", used, extent))
  end
  return added
end

-- A block of SPH particles in nested shells of resolution around a core box (graded SPH in all
-- three directions: the MD region of an adaptive hybrid sits in the core, docs/user-guide.md "An
-- adaptive hybrid slab"):
--   sph_shells { lo = {x, y, z}, hi = {x, y, z}, core = { lo = {x, y, z}, hi = {x, y, z} },
--                fill_core = false, anchor = { "lo", "hi", "lo" }, lattice = "fcc",
--                density = rho0, h_factor = 1.3, group = { ... },
--                levels = { { spacing = dx, width = 12 }, { spacing = 2 * dx, width = 40 },
--                           { spacing = 4 * dx } } }
-- Level 1 fills box 1, the core grown by levels[1].width (Å) on every side, less the core
-- (fill_core = true: with it); level k fills box k, box k-1 grown by levels[k].width, less box
-- k-1; the last level fills the rest of the block. Every box is clipped to the block, and each
-- face of box k not on the block's face moves outward to the next whole lattice cell of level
-- k+1, so that the coarser level around it holds whole cells. The lattices are counted from the
-- block's faces named by anchor (per axis, "lo" or "hi"); the core's faces must lie on whole
-- cells of level 1 and the block must hold whole cells of the last level along every axis.
-- spacing, lattice, density, h_factor and group as sph_block. Returns the number of particles
-- added and a list, per level, of { lo = {...}, hi = {...}, count = n } (its box, Å, and its
-- particle count).
function sph_shells(o)
  if type(o) ~= "table" then raise("sph_shells expects one table argument: sph_shells { lo = ..., hi = ..., core = ..., levels = ... }") end
  only_keys("sph_shells", o, { lo = true, hi = true, core = true, fill_core = true, anchor = true, lattice = true,
                               density = true, h_factor = true, group = true, levels = true })
  local names = { "x", "y", "z" }
  local function vec(v, what)
    if type(v) ~= "table" or #v ~= 3 or type(v[1]) ~= "number" or type(v[2]) ~= "number" or type(v[3]) ~= "number" then
      raise("sph_shells: " .. what .. " must be {x, y, z} (Å)")
    end
    return { v[1], v[2], v[3] }
  end
  local lo, hi = vec(o.lo, "lo"), vec(o.hi, "hi")
  if type(o.core) ~= "table" then raise("sph_shells: core must be { lo = {x, y, z}, hi = {x, y, z} } (Å)") end
  local clo, chi = vec(o.core.lo, "core.lo"), vec(o.core.hi, "core.hi")
  for d = 1, 3 do
    if not (lo[d] < hi[d]) then raise("sph_shells: lo must be below hi along " .. names[d]) end
    if not (lo[d] <= clo[d] and clo[d] < chi[d] and chi[d] <= hi[d]) then
      raise(string.format("sph_shells: the core (%g .. %g Å along %s) must lie inside the block (%g .. %g Å)",
                          clo[d], chi[d], names[d], lo[d], hi[d]))
    end
  end
  local anchor = o.anchor or { "lo", "lo", "lo" }
  if type(anchor) ~= "table" or #anchor ~= 3 then raise("sph_shells: anchor must be three of \"lo\" | \"hi\"") end
  for d = 1, 3 do
    if anchor[d] ~= "lo" and anchor[d] ~= "hi" then
      raise("sph_shells: anchor[" .. d .. "] must be \"lo\" or \"hi\", got " .. tostring(anchor[d]))
    end
  end
  local lattice, hf = lattice_density_levels("sph_shells", o, "width")
  local cells = {}
  for k, lv in ipairs(o.levels) do
    if type(lv.spacing) ~= "number" or not (lv.spacing > 0) then
      raise("sph_shells: levels[" .. k .. "].spacing must be a positive number (Å)")
    end
    if k < #o.levels and (type(lv.width) ~= "number" or not (lv.width >= 0)) then
      raise("sph_shells: levels[" .. k .. "].width must be a number >= 0 (Å)")
    end
    cells[k] = lattice == "fcc" and lv.spacing * 4 ^ (1 / 3) or lv.spacing
  end
  -- Position of a face in cells of size c from the anchor face along d.
  local function in_cells(x, d, c)
    local from = anchor[d] == "lo" and lo[d] or hi[d]
    return math.abs(x - from) / c
  end
  local function whole(x, d, c) local n = in_cells(x, d, c); return math.abs(n - math.floor(n + 0.5)) < 1e-6 end
  -- Snap a face outward (side -1: a lo face, +1: a hi face) to whole cells c from the anchor.
  local function snap(x, d, c, side)
    local from = anchor[d] == "lo" and lo[d] or hi[d]
    local n = (x - from) / c
    local m = side < 0 and math.floor(n + 1e-6) or math.ceil(n - 1e-6)
    return math.max(lo[d], math.min(hi[d], from + m * c))
  end
  for d = 1, 3 do
    for _, x in ipairs({ clo[d], chi[d] }) do
      if not whole(x, d, cells[1]) then
        raise(string.format("sph_shells: the core's face at %g Å along %s is not on a whole cell (%g Å) of level 1 counted from the block's %s face",
                            x, names[d], cells[1], anchor[d]))
      end
    end
    local last = cells[#o.levels]
    if not whole(anchor[d] == "lo" and hi[d] or lo[d], d, last) then
      raise(string.format("sph_shells: the block (%g Å along %s) is not a whole number of the last level's cells (%g Å)",
                          hi[d] - lo[d], names[d], last))
    end
  end
  local added, info = 0, {}
  local plo, phi = clo, chi
  for k, lv in ipairs(o.levels) do
    local blo, bhi = {}, {}
    for d = 1, 3 do
      if k == #o.levels then
        blo[d], bhi[d] = lo[d], hi[d]
      else
        local c = cells[k + 1]
        blo[d] = plo[d] <= lo[d] and lo[d] or snap(plo[d] - lv.width, d, c, -1)
        bhi[d] = phi[d] >= hi[d] and hi[d] or snap(phi[d] + lv.width, d, c, 1)
      end
    end
    local s, cell, h = lv.spacing, cells[k], hf * lv.spacing
    local hole = (k > 1 or not o.fill_core) and { lo = plo, hi = phi } or nil
    local empty = hole ~= nil
    for d = 1, 3 do empty = empty and hole.lo[d] <= blo[d] and hole.hi[d] >= bhi[d] end
    if empty then
      raise(string.format("sph_shells: level %d (spacing %g Å) has no room: the box of level %d already fills the block; give fewer levels or a larger block",
                          k, s, k - 1))
    end
    local n
    if lattice == "fcc" then
      local nc = {}
      for d = 1, 3 do nc[d] = math.floor((bhi[d] - blo[d]) / cell + 0.5) end
      n = fcc { a = cell, cells = nc, mass = o.density * s ^ 3, kind = "sph", h = h,
                origin = { blo[1] + cell / 4, blo[2] + cell / 4, blo[3] + cell / 4 },
                group = o.group, exclude = hole }
    else
      local where = nil
      if hole ~= nil then
        where = function(x, y, z)
          local p = { x, y, z }
          for d = 1, 3 do
            if p[d] < hole.lo[d] or p[d] >= hole.hi[d] then return true end
          end
          return false
        end
      end
      n = block { lo = blo, hi = bhi, spacing = s, density = o.density, kind = "sph", h = h,
                  group = o.group, where = where }
    end
    info[k] = { lo = blo, hi = bhi, count = n }
    added = added + n
    plo, phi = blo, bhi
  end
  return added, info
end
