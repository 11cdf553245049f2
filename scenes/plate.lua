-- Oscillating cantilever plate (Gray, Monaghan & Swift 2001; docs/physics.md §11.2).
-- A plate of length L and thickness t along x, clamped at x < 0 (fixed particles), periodic in
-- z (plane strain), starts from the first-mode velocity profile of an Euler-Bernoulli cantilever
-- and swings in y. The tip displacement goes to history.csv (column tip_y[A]); its period is to
-- be compared with T1 = 2 pi / omega1, omega1 = (k1 L)^2 (t/L^2) sqrt(E'/(12 rho0)),
-- k1 L = 1.8751, E' = E/(1 - nu^2): 107.1 ps for L = 200 Å, t = 20 Å, saitoh2010.
-- The default is the formulation that converges with resolution (total: TLSPH, +1.65 % at 20
-- particles across); the updated-Lagrangian forms do not (docs/results.md, "Plate convergence").
local al = lj_aluminium
local p = params {
  length = { 200.0, unit = "Å", doc = "free length L of the plate" },
  thickness = { 20.0, unit = "Å", doc = "thickness t" },
  spacing = { 4.0, unit = "Å", doc = "particle spacing (t / spacing particles across)" },
  kernel = { "cubic_spline", choices = { "cubic_spline", "wendland_c2" }, doc = "SPH kernel" },
  h_factor = { 1.3, doc = "h / spacing" },
  amplitude = { 0.2, unit = "Å/ps", doc = "initial tip velocity (keep <= 0.01 c0 = 1.2 Å/ps)" },
  periods = { 1.2, doc = "simulated time in units of the Euler-Bernoulli period" },
  dt = { 0.01, unit = "ps", doc = "time step (SPH limit 0.3 h/c_L = 0.011 ps at spacing 4)" },
  material = { "saitoh2010", doc = "material preset (run elastic)" },
  alpha = { 0.2, doc = "artificial viscosity alpha" },
  formulation = { "total", choices = { "updated", "total" }, doc = "total (TLSPH, total-Lagrangian: converges) or updated (SPHDensity + SPHStress + SPHForce: does not)" },
  hourglass_stiffness = { 10.0, doc = "hourglass-control coefficient of TLSPH (formulation = total)" },
  correction = { "none", choices = { "none", "gradient", "full" }, replaced = { ["true"] = "correction=full", ["false"] = "correction=none" },
                 doc = "formulation = updated: kernel gradient correction, none, gradient (velocity gradient) or full (also the force)" },
  artificial_stress = { false, doc = "formulation = updated: Gray-Monaghan artificial stress (it softens the tensile side; see docs/results.md)" },
  layers_z = { 2, doc = "particles across the periodic z direction" },
  levels = { 1, type = "integer", doc = "1 = uniform spacing; 2 = graded: the clamp and the first fine_length of the plate at spacing, the rest at 2 x spacing (formulation = total; thickness / (2 spacing), (length - fine_length) / (2 spacing) and layers_z / 2 whole)" },
  fine_length = { 100.0, unit = "Å", doc = "levels = 2: length of the plate at the fine spacing, from the clamp" },
  mts = { false, doc = "multiple time stepping (TLSPH{mts}, formulation = total): the coarse level on its own step" },
  vtk_every = { 0, doc = "steps between VTU files (0 = none)" },
  history_every = { 20, doc = "steps between history rows" },
  renamed = { hourglass = "hourglass_stiffness (TLSPH's coefficient)" },
}
local m = load_material(p.material)
local dx, L, t = p.spacing, p.length, p.thickness
local clamp = 4 * dx
local wz = p.layers_z * dx
box { lo = { -clamp - 5 * dx, -L, 0 }, hi = { L + 5 * dx, L, wz }, periodic = { false, false, true } }
if p.levels == 1 then
  block { lo = { -clamp, -t / 2, 0 }, hi = { L, t / 2, wz }, spacing = dx, density = al.rho0 }
elseif p.levels == 2 then
  if p.formulation ~= "total" then error("levels = 2 needs formulation = total (TLSPH)") end
  sph_block { lo = { -clamp, -t / 2, 0 }, hi = { L, t / 2, wz }, axis = "x", from = "lo",
              density = al.rho0, h_factor = p.h_factor,
              levels = { { spacing = dx, depth = clamp + p.fine_length }, { spacing = 2 * dx } } }
else
  error("levels must be 1 or 2, got " .. p.levels)
end
if p.mts and p.formulation ~= "total" then error("mts needs formulation = total (TLSPH)") end
select { region = { lo = { -clamp - 1, -t, -1 }, hi = { 0, t, wz + 1 } }, group = "clamp" }
-- The last column of particles (at L - dx/2, or L - dx on the coarse level).
local tip_lo = p.levels == 1 and L - dx or L - 1.5 * dx
select { region = { lo = { tip_lo, -t, -1 }, hi = { L + 1, t, wz + 1 } }, group = "tip" }

-- First cantilever mode, normalised to 1 at the tip.
local k = 1.8751 / L
local function mode(x)
  local c = (math.cosh(k * L) + math.cos(k * L)) / (math.sinh(k * L) + math.sin(k * L))
  return math.cosh(k * x) - math.cos(k * x) - c * (math.sinh(k * x) - math.sin(k * x))
end
local tip = mode(L)
set_velocity { group = "all", fn = function(x, y, z)
  if x < 0 then return 0, 0, 0 end
  return 0, p.amplitude * mode(x) / tip, 0
end }

-- Euler-Bernoulli period (plane strain), for the duration and for the reader.
local Ep = m.E / (1 - m.nu ^ 2)
local omega = 1.8751 ^ 2 * t / L ^ 2 * math.sqrt(Ep * 9648.533 / (12 * al.rho0))
local period = 2 * math.pi / omega
sph { kernel = p.kernel, spacing = dx, h_factor = p.h_factor, rho0 = al.rho0 }
simulation { dt = p.dt, steps = math.floor(p.periods * period / p.dt + 0.5) }

local solid
if p.formulation == "total" then
  solid = sph_solid { formulation = "total", material = m, hardening = "none",
                      hourglass_stiffness = p.hourglass_stiffness, alpha = p.alpha, beta = 0.0,
                      mts = p.mts }
else
  solid = sph_solid { formulation = "updated", material = m, hardening = "none", skin = 0.1 * dx,
                      correction = p.correction, alpha = p.alpha, beta = 0.0,
                      artificial_stress = p.artificial_stress }
end

engines {
  ForceReset {},
  solid,
  Integrator { fixed = { "clamp" } },
  Probe { name = "tip", group = "tip", field = "position", every = p.history_every },
  VTKWriter { every = p.vtk_every },
  History { every = p.history_every },
}
