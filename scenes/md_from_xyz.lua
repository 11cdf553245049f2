-- MD of the atoms in an extended-XYZ file (box and periodicity from its header), LJ forces.
-- mdsph run scenes/md_from_xyz.lua --set input=atoms.xyz --steps 0   (forces of the input only)
local al = lj_aluminium
local p = params {
  input = { unset, type = "string", doc = "extended-XYZ file to read (required)" },
  epsilon = { al.epsilon, unit = "eV", doc = "LJ well depth" },
  sigma = { al.sigma, unit = "Å", doc = "LJ length" },
  cutoff = { al.cutoff, unit = "Å", doc = "LJ cutoff" },
  shift = { true, doc = "shift the LJ energy to zero at the cutoff" },
  atomic_volume = { al.atomic_volume, unit = "Å³", doc = "atomic volume for the per-atom stress" },
  dt = { 1.0e-3, unit = "ps", doc = "time step" },
  steps = { 0, doc = "number of steps" },
  skin = { 1.0, unit = "Å", doc = "Verlet skin" },
  vtk_every = { 1, doc = "steps between VTU files and history rows" },
}
if p.input == nil then error("give the input file: --set input=PATH") end

read_xyz { file = p.input, kind = "md" }
simulation { dt = p.dt, steps = p.steps }

engines {
  ForceReset {},
  -- Atoms read from a file come in any order: Morton-sort them at every list rebuild.
  CellBinner { skin = p.skin, sort_every = 1 },
  LJForce { epsilon = p.epsilon, sigma = p.sigma, cutoff = p.cutoff, shift = p.shift,
            atomic_volume = p.atomic_volume },
  Integrator {},
  VTKWriter { every = p.vtk_every, fields = { "id", "kind", "velocity", "force", "mass",
                                              "potential_energy", "stress", "von_mises" } },
  History { every = p.vtk_every },
}
