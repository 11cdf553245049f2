-- Benchmark scene: 32,000-atom Lennard-Jones aluminium fcc crystal, 200 NVE steps.
-- The same system as tests/benchmarks/in.bench_lj (LAMMPS); timed by lj_vs_lammps.sh.
-- mdsph run tests/benchmarks/bench_lj.lua --out DIR --threads 1 [--set cells=10]
-- [--set sort_every=0] [--set shuffle=true]: memory order (size_scaling.sh)
local p = params {
  cells = { 20, doc = "fcc cells per box edge (4 atoms each; 20 -> 32,000 atoms)" },
  steps = { 200, doc = "number of NVE steps" },
  temperature = { 300.0, unit = "K", doc = "initial temperature" },
  seed = { 4928, doc = "random seed of the initial velocities" },
  sort_every = { 0, doc = "CellBinner sort_every: Morton-sort the atoms at every N-th list rebuild (0 = never)" },
  shuffle = { false, doc = "put the atoms in random order after creating them (same system, same velocity per id)" },
}
if p.cells < 1 then error("cells must be at least 1") end

local al = lj_aluminium   -- epsilon 0.392 eV, sigma 2.620 Å, cutoff 6.55 Å, mass 26.9815, a0 4.05996 Å
local L = p.cells * al.a0
box { lo = { 0, 0, 0 }, hi = { L, L, L }, periodic = { true, true, true } }
fcc { a = al.a0, cells = p.cells, mass = al.mass, kind = "md" }
velocities { temperature = p.temperature, seed = p.seed }
if p.shuffle then shuffle { seed = p.seed } end
simulation { dt = 1.0e-3, steps = p.steps }

engines {
  ForceReset {},
  CellBinner { skin = 1.0, sort_every = p.sort_every },
  LJForce { epsilon = al.epsilon, sigma = al.sigma, cutoff = al.cutoff, shift = true },
  Integrator {},
  VTKWriter { every = 0 },
  History { every = p.steps },   -- rows at step 0 and at the last step only
}
