-- MD of the atoms in an extended-XYZ file (box and periodicity from its header), LJ forces.
-- mdsph run scenes/md_from_xyz.lua --set input=atoms.xyz --steps 0   (forces of the input only)
-- The parameters and engines are the prelude's read_atoms_md_params / read_atoms_md_engines,
-- shared with md_from_lammps_data.lua.
local p = params(read_atoms_md_params {
  input = { unset, type = "string", doc = "extended-XYZ file to read (required)" },
})
if p.input == nil then error("give the input file: --set input=PATH") end

read_xyz { file = p.input, kind = "md" }
simulation { dt = p.dt, steps = p.steps }

engines(read_atoms_md_engines(p))
