-- An SPH ball hitting an SPH slab at speed (a hard case of tests/validation/hard_cases.sh). Both are
-- one updated-Lagrangian SPH solid (SPHDensity + SPHStress + SPHForce, LJ aluminium's spacing and
-- density), so the ball welds to the slab where they touch: it is a test of the solver under a
-- violent, compressive impact, not a model of contact. The slab is periodic in x and z, its two
-- bottom layers are fixed; the ball's lowest particles start two spacings above the slab's top
-- layer, moving along -y. mdsph run scenes/ball_impact.lua --set speed=30
-- History: the kinetic energy (all of it the ball's at t = 0; SPH has no potential energy column)
-- and ball_x, ball_y, ball_z [A], the ball's mean position.
local al = lj_aluminium
local p = params {
  speed = { 20.0, unit = "Å/ps", doc = "impact speed (20 Å/ps = 2 km/s; c_L of saitoh2010 = 140 Å/ps)" },
  radius = { 4, doc = "ball radius in particle spacings" },
  width = { 16, doc = "particles across the slab in x and z (periodic)" },
  thickness = { 10, doc = "particles through the slab (bottom 2 layers fixed)" },
  duration = { 1.0, unit = "ps", doc = "simulated time" },
  dt = { 0.002, unit = "ps", doc = "time step (SPH limit 0.3 h/(c_L + |v|) = 0.0062 ps at 20 Å/ps)" },
  material = { "saitoh2010", doc = "material preset: saitoh2010 or lj_consistent" },
  alpha = { 1.0, doc = "artificial viscosity alpha (beta = alpha)" },
  vtk_every = { 0, doc = "steps between VTU files (0 = none)" },
  history_every = { 10, doc = "steps between history rows" },
}
local m = load_material(p.material)
local dx = al.spacing
local W, H = p.width * dx, p.thickness * dx
local R = p.radius * dx
local cx, cy, cz = W / 2, H + dx + R, W / 2  -- ball centre
box { lo = { 0, -dx, 0 }, hi = { W, cy + R + 20 * dx, W }, periodic = { true, false, true } }
block { lo = { 0, 0, 0 }, hi = { W, H, W }, spacing = dx, density = al.rho0, group = { "slab" } }
select { region = { lo = { -1, -1, -1 }, hi = { W + 1, 2 * dx, W + 1 } }, group = "base" }
-- The ball's sites on the same lattice as the slab's, shifted up by the gap.
local n = p.radius + 1
block { lo = { cx - n * dx, cy - n * dx, cz - n * dx }, hi = { cx + n * dx, cy + n * dx, cz + n * dx },
        spacing = dx, density = al.rho0, group = { "ball" },
        where = function(x, y, z)
          return (x - cx) ^ 2 + (y - cy) ^ 2 + (z - cz) ^ 2 < R * R
        end }
set_velocity { group = "ball", v = { 0, -p.speed, 0 } }
sph { spacing = dx, h_factor = 1.3, rho0 = al.rho0 }
simulation { dt = p.dt, steps = math.floor(p.duration / p.dt + 0.5) }
engines {
  ForceReset {},
  sph_solid { formulation = "updated", material = m, skin = 0.5, alpha = p.alpha, beta = p.alpha },
  Integrator { fixed = { "base" } },
  Probe { name = "ball", group = "ball", field = "position", every = p.history_every },
  VTKWriter { every = p.vtk_every },
  History { every = p.history_every },
}
