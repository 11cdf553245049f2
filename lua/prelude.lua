-- mdsph prelude: Lua-side helpers loaded before every scene (compiled into the binary).
-- Units: mdsph works in LAMMPS "metal" units (Å, ps, eV, amu, K; stress eV/Å³).
-- Multiply a value by a unit to convert it into metal units: 5 * units.m_s is 0.05 Å/ps;
-- divide to convert back: stress / units.GPa is the stress in GPa.
units = {
  -- length (Å)
  A = 1.0, nm = 10.0, um = 1.0e4, m = 1.0e10,
  -- time (ps)
  ps = 1.0, fs = 1.0e-3, ns = 1.0e3, s = 1.0e12,
  -- energy (eV), mass (amu), temperature (K)
  eV = 1.0, meV = 1.0e-3, amu = 1.0, K = 1.0,
  -- stress / pressure (eV/Å³); constants of docs/physics.md §0
  eV_A3 = 1.0, GPa = 6.241509e-3, MPa = 6.241509e-6, Pa = 6.241509e-12, bar = 6.241509e-7,
  -- velocity (Å/ps)
  A_ps = 1.0, m_s = 0.01, km_s = 10.0,
  -- density (amu/Å³)
  amu_A3 = 1.0, g_cm3 = 1.0 / 1.660539, kg_m3 = 1.0 / 1660.539,
  -- force (eV/Å)
  eV_A = 1.0, nN = 1.0 / 1.602177,
}

-- Aluminium in the Lennard-Jones model of docs/physics.md §8 (Halicioglu & Pound 1975).
lj_aluminium = {
  epsilon = 0.392,   -- eV
  sigma = 2.620,     -- Å
  cutoff = 6.55,     -- Å, 2.5 sigma
  mass = 26.9815,    -- amu
  a0 = 4.05996,      -- Å, 0 K lattice constant with rc = 2.5 sigma (zero stress)
  atomic_volume = 4.05996^3 / 4,  -- Å³
  rho0 = 26.9815 / (4.05996^3 / 4),  -- amu/Å³, 1.61273 (2678 kg/m³)
  spacing = (4.05996^3 / 4)^(1 / 3),  -- Å, equivalent particle spacing Δx = Ω0^(1/3) = 2.5576
}

-- Elastic-plastic materials for SPHStress (docs/physics.md §5, §13). The keys are SPHStress
-- parameter names, so a scene writes SPHStress(materials.saitoh2010) or, with changes,
-- SPHStress(with(materials.saitoh2010, { hardening = "ludwik" })).
materials = {
  -- Saitoh et al., Table 1: fitted to MD uniaxial tension of LJ Al (Saitoh, Akagi, Okada).
  saitoh2010 = { E = 311.1 * units.GPa, nu = 0.361, sigma_y = 7.002 * units.GPa,
                 F = 56.47 * units.GPa, n = 0.3605, hardening = "swift" },
  -- Consistent with the LJ crystal's C11, C12 along [100] (docs/physics.md §7.4): same plastic constants.
  lj_consistent = { E = 200.3 * units.GPa, nu = 0.363, sigma_y = 7.002 * units.GPa,
                    F = 56.47 * units.GPa, n = 0.3605, hardening = "swift" },
}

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
--   correction  updated only: "none" (plain SPH), "gradient" (kernel-corrected velocity
--               gradient) or "full" (also the corrected, angular-momentum-conserving force)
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
    if o.bridge ~= nil then add(SPHDensity {}) end
    add(TLSPH(with(mat, { hourglass = o.hourglass_stiffness, alpha = o.alpha, beta = o.beta })))
    if o.bridge ~= nil then add(BridgeForce(o.bridge)) end
    return list
  elseif o.formulation ~= "updated" then
    error("sph_solid: formulation = " .. tostring(o.formulation) .. " is not valid; valid: updated, total", 2)
  end
  only("total", "hourglass_stiffness")
  local corr = o.correction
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
