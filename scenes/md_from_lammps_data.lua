-- MD of the atoms in a LAMMPS data file (atom_style atomic; box from its header, periodicity from
-- `boundary`), LJ forces; the final state is written back as a LAMMPS data file.
-- mdsph run scenes/md_from_lammps_data.lua --set input=atoms.data --set boundary=pfp --steps 0
local al = lj_aluminium
local p = params {
  input = { unset, type = "string", doc = "LAMMPS data file to read (required)" },
  boundary = { "ppp", doc = "LAMMPS boundary letters for x y z: p periodic; f, s, m not "
                            .. "(f: atoms must lie in the box; s, m: the box grows to hold them)" },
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

read_lammps_data { file = p.input, kind = "md", boundary = p.boundary }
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
  -- The final state as a LAMMPS data file: atoms_final.data (original ids and types).
  LAMMPSDataWriter {},
}
