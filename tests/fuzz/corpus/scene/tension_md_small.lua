-- Uniaxial tension of a small periodic LJ aluminium crystal along [010] (issue: calibration; the
-- MD side of the paper's Table 1 fit, docs/physics.md §5.2, §8). About 240 atoms (3 x 5 x 4 fcc
-- cells: box edges shorter than two cutoffs, handled by the explicit periodic images). The box is
-- strained along y at `rate` and the atoms mapped affinely with it (BoxDeform); at 0 K the perfect
-- lattice stays force-free under homogeneous strain, so the run is quasi-static at any rate.
--   mode = uniaxial_strain: lateral box fixed (the paper's test, see docs/physics.md §8);
--   mode = uniaxial_stress: lateral box stress driven to zero each step.
-- History: strain_xx/yy/zz [1] (engineering) and the box stress box_xx ... box_xz [GPa]
-- (virial over the current box volume), the columns `mdsph calibrate` reads.
local al = lj_aluminium
local p = params {
  mode = { "uniaxial_strain", choices = { "uniaxial_strain", "uniaxial_stress" }, doc = "uniaxial_strain (lateral box fixed) or uniaxial_stress (lateral stress zero)" },
  cells_x = { 1, doc = "fcc cells along x" },
  cells_y = { 2, doc = "fcc cells along y (the tension axis)" },
  cells_z = { 1, doc = "fcc cells along z" },
  strain = { 0.2, doc = "final engineering strain along y" },
  rate = { 0.01, unit = "1/ps", doc = "engineering strain rate" },
  temperature = { 0.0, unit = "K", doc = "initial temperature (0 = the static lattice)" },
  seed = { 4711, doc = "velocity seed (temperature > 0)" },
  dt = { 0.001, unit = "ps", doc = "time step" },
  history_every = { 5, doc = "steps between history rows (5: strain resolution 5e-5 at the default rate)" },
  vtk_every = { 0, doc = "steps between VTU files (0 = none)" },
}
local a = al.a0
box { lo = { 0, 0, 0 }, hi = { p.cells_x * a, p.cells_y * a, p.cells_z * a }, periodic = { true, true, true } }
fcc { a = a, cells = { p.cells_x, p.cells_y, p.cells_z }, mass = al.mass }
if p.temperature > 0 then velocities { temperature = p.temperature, seed = p.seed } end
simulation { dt = p.dt, steps = math.floor(p.strain / p.rate / p.dt + 0.5) }
engines {
  ForceReset {},
  CellBinner { skin = 1.0 },
  LJForce { epsilon = al.epsilon, sigma = al.sigma, cutoff = al.cutoff, shift = true, atomic_volume = 0 },
  -- After LJForce: it reads the box stress of the step (uniaxial_stress); its box update runs
  -- before the forces of the next step (pre_step).
  BoxDeform { axis = "y", rate = p.rate, lateral = p.mode == "uniaxial_strain" and "fixed" or "zero_stress" },
  Integrator {},
  Probe { name = "box", field = "stress", every = p.history_every },
  VTKWriter { every = p.vtk_every },
  History { every = p.history_every },
}
