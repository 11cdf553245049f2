-- Wave-speed column (docs/physics.md §11.1): an elastic SPH column periodic in x and z (uniaxial
-- strain), driven at its bottom by a piston at constant speed. The front travels at the P-wave
-- speed c_L = sqrt((K + 4G/3)/rho0) = 140.07 Å/ps for the saitoh2010 constants. Two probes
-- record the mean y velocity of a layer at y = 50 Å and y = 150 Å above the piston (history
-- columns probe_lo_y, probe_hi_y): the time of flight between them gives the speed.
local al = lj_aluminium
local p = params {
  length = { 200.0, unit = "Å", doc = "column length along y" },
  spacing = { al.spacing, unit = "Å", doc = "particle spacing" },
  width = { 4, doc = "particles across the column in x and z" },
  kernel = { "cubic_spline", choices = { "cubic_spline", "wendland_c2" }, doc = "SPH kernel" },
  h_factor = { 1.3, doc = "h / spacing" },
  piston = { 0.1, unit = "Å/ps", doc = "piston speed (the particle velocity behind the front)" },
  duration = { 1.6, unit = "ps", doc = "simulated time" },
  dt = { 1.0e-3, unit = "ps", doc = "time step" },
  material = { "saitoh2010", doc = "material preset (elastic: hardening none)" },
  alpha = { 0.5, doc = "artificial viscosity alpha" },
  formulation = { "updated", choices = { "updated", "total" }, doc = "SPH form: updated (SPHDensity + SPHStress + SPHForce, no kernel correction) or total (TLSPH, total-Lagrangian)" },
  vtk_every = { 0, doc = "steps between VTU files (0 = none)" },
}
local dx = p.spacing
local w = p.width * dx
local ny = math.floor(p.length / dx + 0.5)
box { lo = { 0, -10 * dx, 0 }, hi = { w, (ny + 10) * dx, w }, periodic = { true, false, true } }
block { lo = { 0, -2 * dx, 0 }, hi = { w, ny * dx, w }, spacing = dx, density = al.rho0 }
select { region = { lo = { -1, -3 * dx, -1 }, hi = { w + 1, 0, w + 1 } }, group = "piston" }
local function layer(name, y)
  select { region = { lo = { -1, y - 0.5 * dx, -1 }, hi = { w + 1, y + 0.5 * dx, w + 1 } }, group = name }
end
layer("probe_lo", math.floor(50 / dx) * dx + 0.5 * dx)
layer("probe_hi", math.floor(150 / dx) * dx + 0.5 * dx)
set_velocity { group = "piston", v = { 0, p.piston, 0 } }
sph { kernel = p.kernel, spacing = dx, h_factor = p.h_factor, rho0 = al.rho0 }
simulation { dt = p.dt, steps = math.floor(p.duration / p.dt + 0.5) }

local m = load_material(p.material)
engines {
  ForceReset {},
  CellBinner { skin = 0.5, sph_pairs = p.formulation ~= "total" },
  p.formulation == "total"
    and sph_solid { formulation = "total", material = m, hardening = "none", alpha = p.alpha, beta = 0.0 }
    or sph_solid { formulation = "updated", material = m, hardening = "none", correction = "none",
                   alpha = p.alpha, beta = 0.0 },
  Integrator { moving = { "piston" } },
  Probe { name = "probe_lo", group = "probe_lo", field = "velocity" },
  Probe { name = "probe_hi", group = "probe_hi", field = "velocity" },
  VTKWriter { every = p.vtk_every },
  History { every = 5 },
}
