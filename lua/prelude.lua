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
--                 constants of the LJ crystal, the plastic ones of Table 1). A scene writes
--                 SPHStress(materials.saitoh2010) or, with changes,
--                 SPHStress(with(materials.saitoh2010, { hardening = "ludwik" })).
units = mdsph_constants.units
lj_aluminium = mdsph_constants.lj_aluminium
materials = mdsph_constants.materials
mdsph_constants = nil

-- A copy of table t with the entries of changes set (neither argument is modified).
function with(t, changes)
  local out = {}
  for k, v in pairs(t) do out[k] = v end
  for k, v in pairs(changes or {}) do out[k] = v end
  return out
end

-- A material by preset name (a key of `materials`) or from a Lua file that returns one (as
-- written by `mdsph calibrate --material FILE.lua`); a scene parameter `material` can then be
-- either: --set material=saitoh2010 or --set material=out/calibration/material.lua.
function load_material(name)
  if materials[name] ~= nil then return materials[name] end
  if type(name) == "string" and name:match("%.lua$") then
    local ok, m = pcall(dofile, name)
    if not ok then error("cannot load material file '" .. name .. "': " .. tostring(m), 2) end
    if type(m) ~= "table" or m.E == nil or m.nu == nil then
      error("material file '" .. name .. "' must return a table with E, nu, ... (SPHStress keys)", 2)
    end
    return m
  end
  local valid = {}
  for k in pairs(materials) do valid[#valid + 1] = k end
  table.sort(valid)
  error("unknown material '" .. tostring(name) .. "'; valid: " .. table.concat(valid, ", ") ..
        ", or a .lua file written by mdsph calibrate", 2)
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
-- Keys left out take the engines' own defaults (mdsph engines).
function sph_solid(o)
  local keys = { "formulation", "material", "hardening", "correction", "alpha", "beta",
                 "artificial_stress", "hourglass_stiffness", "hourglass_damping", "skin", "bridge" }
  local known = {}
  for _, k in ipairs(keys) do known[k] = true end
  for k in pairs(o) do
    if not known[k] then
      error("sph_solid: unknown key '" .. tostring(k) .. "'; valid keys: " .. table.concat(keys, ", "), 2)
    end
  end
  if type(o.material) ~= "table" then
    error("sph_solid: material must be a material table (materials.saitoh2010, load_material(...))", 2)
  end
  local function only(formulation, key)
    if o[key] ~= nil and o.formulation ~= formulation then
      error("sph_solid: " .. key .. " applies to formulation = " .. formulation ..
            ", not " .. tostring(o.formulation), 3)
    end
  end
  local mat = with(o.material, { hardening = o.hardening })
  local list = {}
  local function add(e) list[#list + 1] = e end
  if o.formulation == "total" then
    for _, k in ipairs({ "correction", "artificial_stress", "hourglass_damping", "skin" }) do only("updated", k) end
    -- The bridge needs the atoms' density; TLSPH sets the SPH particles' own (rho0 / det F).
    if o.bridge ~= nil then add(SPHDensity { sph = false }) end
    add(TLSPH(with(mat, { hourglass = o.hourglass_stiffness, alpha = o.alpha, beta = o.beta })))
    if o.bridge ~= nil then add(BridgeForce(o.bridge)) end
    return list
  elseif o.formulation ~= "updated" then
    error("sph_solid: formulation = " .. tostring(o.formulation) .. " is not valid; valid: updated, total", 2)
  end
  only("total", "hourglass_stiffness")
  local corr = o.correction or "gradient"  -- the engines' defaults: SPHStress corrected
  if corr ~= "none" and corr ~= "gradient" and corr ~= "full" then
    error("sph_solid: correction = " .. tostring(corr) .. " is not valid; valid: none, gradient, full", 2)
  end
  if o.skin ~= nil then add(CellBinner { skin = o.skin }) end
  add(SPHDensity {})
  add(SPHStress(with(mat, { correction = corr ~= "none" })))
  if o.bridge ~= nil then add(BridgeForce(o.bridge)) end
  add(SPHForce { alpha = o.alpha, beta = o.beta, artificial_stress = o.artificial_stress,
                 correction = corr == "full", hourglass = o.hourglass_damping })
  return list
end
