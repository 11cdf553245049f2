-- Periodic Lennard-Jones aluminium fcc crystal, NVE (docs/physics.md §8, §9).
-- mdsph run scenes/lj_crystal.lua --set cells=8 --set temperature=50
local p = params {
  cells = { 2, doc = "fcc cells per box edge" },
  temperature = { 20.0, unit = "K", doc = "initial temperature" },
  dt = { 1.0e-3, unit = "ps", doc = "time step" },
  steps = { 1000, doc = "number of steps" },
  shift = { true, doc = "shift the LJ energy to zero at the cutoff" },
  skin = { 1.0, unit = "Å", doc = "Verlet skin" },
  vtk_every = { 100, doc = "steps between VTU files (0 = none)" },
  history_every = { 10, doc = "steps between history rows" },
  seed = { 12345, doc = "random seed of the initial velocities" },
}
if p.cells < 1 then error("cells must be at least 1") end

local al = lj_aluminium
local L = p.cells * al.a0
box { lo = { 0, 0, 0 }, hi = { L, L, L }, periodic = { true, true, true } }
fcc { a = al.a0, cells = p.cells, mass = al.mass, kind = "md" }
velocities { temperature = p.temperature, seed = p.seed }
simulation { dt = p.dt, steps = p.steps }

engines {
  ForceReset {},
  CellBinner { skin = p.skin },
  LJForce { epsilon = al.epsilon, sigma = al.sigma, cutoff = al.cutoff, shift = p.shift },
  Integrator {},
  VTKWriter { every = p.vtk_every },
  History { every = p.history_every },
}
