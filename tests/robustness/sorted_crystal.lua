-- A hot periodic LJ crystal whose particles CellBinner re-sorts (Morton order) at every
-- neighbour-list rebuild, with a short skin so that rebuilds are frequent: the restart test's
-- case for engines' per-particle data and the store's particle order across sorts.
local p = params {
  cells = { 6, doc = "fcc cells per box edge" },
  temperature = { 600.0, unit = "K", doc = "initial temperature" },
  vtk_every = { 50, doc = "steps between VTU files" },
  history_every = { 10, doc = "steps between history rows" },
}
local al = lj_aluminium
local L = p.cells * al.a0
box { lo = { 0, 0, 0 }, hi = { L, L, L }, periodic = { true, true, true } }
fcc { a = al.a0, cells = p.cells, mass = al.mass, kind = "md" }
velocities { temperature = p.temperature, seed = 7 }
simulation { dt = 2.0e-3, steps = 400 }

engines {
  ForceReset {},
  CellBinner { skin = 0.3, sort_every = 1 },
  LJForce { epsilon = al.epsilon, sigma = al.sigma, cutoff = al.cutoff, shift = true },
  Integrator {},
  VTKWriter { every = p.vtk_every, average = 20 },
  History { every = p.history_every },
}
