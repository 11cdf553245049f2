-- MD of the atoms in a LAMMPS data file (atom_style atomic; box from its header, periodicity from
-- `boundary`), LJ forces; the final state is written back as a LAMMPS data file.
-- mdsph run scenes/md_from_lammps_data.lua --set input=atoms.data --set boundary=pfp --steps 0
-- The parameters and engines are the prelude's read_atoms_md_params / read_atoms_md_engines,
-- shared with md_from_xyz.lua.
local p = params(read_atoms_md_params {
  input = { unset, type = "string", doc = "LAMMPS data file to read (required)" },
  boundary = { "ppp", doc = "LAMMPS boundary letters for x y z: p periodic; f, s, m not "
                            .. "(f: atoms must lie in the box; s, m: the box grows to hold them)" },
})
if p.input == nil then error("give the input file: --set input=PATH") end

read_lammps_data { file = p.input, kind = "md", boundary = p.boundary }
simulation { dt = p.dt, steps = p.steps }

-- The final state as a LAMMPS data file: atoms_final.data (original ids and types).
engines(read_atoms_md_engines(p, { LAMMPSDataWriter {} }))
