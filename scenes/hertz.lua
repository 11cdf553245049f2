-- Hertz contact (docs/physics.md §11.4): a rigid sphere (Indenter, docs/physics.md §10.1) pressed into an
-- elastic SPH half-space: P = (4/3) E* R^(1/2) d^(3/2), E* = E/(1 - nu^2) = 357.7 GPa for
-- saitoh2010. Compare indenter_force[eV/A] with indenter_depth[A] in history.csv.
-- Hertz needs a contact radius a = sqrt(R d) >= 8 spacings and a slab >= 10 a wide and deep: the
-- defaults are a compromise that runs in minutes (the bottom is fixed, the sides are periodic),
-- so expect the finite slab to stiffen the response; it is a validation run, not a unit test.
local al = lj_aluminium
local p = params {
  radius = { 100.0, unit = "Å", doc = "indenter radius R" },
  width = { 40, doc = "particles across the slab in x and z (periodic)" },
  depth_particles = { 24, doc = "particles through the slab thickness (bottom 2 layers fixed)" },
  spacing = { al.spacing, unit = "Å", doc = "particle spacing" },
  speed = { 0.5, unit = "Å/ps", doc = "indenter speed (0.5 Å/ps = 50 m/s, << c_L = 140 Å/ps)" },
  max_depth = { 6.0, unit = "Å", doc = "final indentation depth" },
  K = { 10.0, unit = "eV/Å³", doc = "indenter force constant" },
  dt = { 0.004, unit = "ps", doc = "time step" },
  material = { "saitoh2010", doc = "material preset (run elastic)" },
  alpha = { 0.5, doc = "artificial viscosity alpha" },
  formulation = { "total", choices = { "updated", "total" }, doc = "total (TLSPH, total-Lagrangian, the formulation that converges on the plate) or updated (SPHDensity + SPHStress + SPHForce)" },
  vtk_every = { 0, doc = "steps between VTU files (0 = none)" },
  history_every = { 25, doc = "steps between history rows" },
}
local m = load_material(p.material)
local dx = p.spacing
local W, H = p.width * dx, p.depth_particles * dx
box { lo = { 0, -dx, 0 }, hi = { W, H + 2 * p.radius, W }, periodic = { true, false, true } }
block { lo = { 0, 0, 0 }, hi = { W, H, W }, spacing = dx, density = al.rho0 }
select { region = { lo = { -1, -1, -1 }, hi = { W + 1, 2 * dx, W + 1 } }, group = "base" }
sph { spacing = dx, h_factor = 1.3, rho0 = al.rho0 }
local top = H - 0.5 * dx  -- highest particle layer
local gap = 1.0          -- Å between the sphere and the surface at t = 0
simulation { dt = p.dt, steps = math.floor((p.max_depth + gap) / p.speed / p.dt + 0.5) }
local solid
if p.formulation == "total" then
  solid = sph_solid { formulation = "total", material = m, hardening = "none", alpha = p.alpha, beta = 0.0 }
else
  solid = sph_solid { formulation = "updated", material = m, hardening = "none", skin = 0.5,
                      correction = "none", alpha = p.alpha, beta = 0.0 }
end
engines {
  ForceReset {},
  solid,
  Indenter { radius = p.radius, K = p.K, x = W / 2, y = top + p.radius + gap, z = W / 2,
             vy = -p.speed },
  Integrator { fixed = { "base" } },
  VTKWriter { every = p.vtk_every },
  History { every = p.history_every },
}
