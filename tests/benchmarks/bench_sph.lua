-- Benchmark scene: elastic-plastic SPH block of about 10,000 particles (J2, Swift hardening,
-- saitoh2010), compressed along y at a strain rate high enough to yield within the run.
-- mdsph run tests/benchmarks/bench_sph.lua --out DIR --threads 1 [--set n=22 --set steps=200]
local al = lj_aluminium
local p = params {
  n = { 22, doc = "particles per edge (22 -> 10,648)" },
  steps = { 200, doc = "number of steps" },
  h_factor = { 1.3, doc = "h / spacing" },
  kernel = { "cubic_spline", doc = "cubic_spline or wendland_c2" },
  rate = { 0.25, unit = "1/ps", doc = "compressive strain rate along y (yields after ~0.12 ps)" },
  sort_every = { 0, doc = "CellBinner sort_every: Morton-sort the particles at every N-th list rebuild (0 = never)" },
  formulation = { "updated", choices = { "updated", "total" }, doc = "updated (SPHDensity + SPHStress + SPHForce, plain velocity gradient) or total (TLSPH with hourglass control)" },
}
local dx = al.spacing
local L = p.n * dx
box { lo = { -L, -L, -L }, hi = { 2 * L, 2 * L, 2 * L }, periodic = { false, false, false } }
block { lo = { 0, 0, 0 }, hi = { L, L, L }, spacing = dx, density = al.rho0 }
set_velocity { fn = function(x, y, z) return 0, -p.rate * (y - L / 2), 0 end }
sph { kernel = p.kernel, spacing = dx, h_factor = p.h_factor, rho0 = al.rho0 }
simulation { dt = 1.0e-3, steps = p.steps }
engines {
  ForceReset {},
  CellBinner { skin = 0.5, sort_every = p.sort_every },
  p.formulation == "total" and TLSPH(materials.saitoh2010)
    or { SPHDensity {}, SPHStress(with(materials.saitoh2010, { correction = false })), SPHForce {} },
  Integrator {},
  Probe { name = "eps_p", field = "plastic_strain", every = p.steps },
  History { every = p.steps },
}
