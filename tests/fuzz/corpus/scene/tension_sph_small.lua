-- Uniaxial tension of an SPH block (docs/physics.md §11.3). SPH particles sit on the fcc lattice of
-- the LJ crystal (mass 26.9815 amu, volume a0^3/4, as in the paper). The top and bottom layers are driven
-- apart along y at +-speed/2 (moving groups); the block starts with the matching linear velocity
-- profile so the deformation is homogeneous from the first step. mode = uniaxial_strain: periodic
-- in x and z (lateral strain zero); mode = uniaxial_stress: free lateral surfaces.
-- History: gauge_top_y, gauge_bottom_y [A] (mean y of two interior layers) and the mean
-- stress of the middle third, mid_xx ... mid_xz [GPa]; strain = gauge length / initial - 1.
local al = lj_aluminium
local p = params {
  mode = { "uniaxial_strain", choices = { "uniaxial_strain", "uniaxial_stress" }, doc = "uniaxial_strain (periodic sides) or uniaxial_stress (free sides)" },
  cells = { 2, doc = "fcc cells across the block in x and z" },
  height = { 4, doc = "fcc cells along y (2 atomic layers each)" },
  strain = { 0.05, doc = "final engineering strain (beyond ~0.06 the block fails by tensile instability)" },
  rate = { 0.01, unit = "1/ps", doc = "strain rate" },
  dt = { 2.0e-3, unit = "ps", doc = "time step" },
  material = { "saitoh2010", doc = "material preset (saitoh2010, lj_consistent) or a .lua file from mdsph calibrate" },
  hardening = { "swift", choices = { "swift", "ludwik", "linear", "none" }, doc = "hardening law of the material" },
  alpha = { 0.5, doc = "artificial viscosity alpha" },
  artificial_stress = { false, doc = "Gray-Monaghan artificial stress (on: survives larger strain, stress ~5% low)" },
  kernel = { "cubic_spline", choices = { "cubic_spline", "wendland_c2" }, doc = "SPH kernel" },
  h_factor = { 1.5, doc = "h / spacing (1.5: stable in tension, see docs/results.md)" },
  correction = { "gradient", choices = { "none", "gradient", "full" }, replaced = { ["true"] = "correction=gradient", ["false"] = "correction=none" },
                 doc = "kernel gradient correction: gradient (velocity gradient: exact homogeneous strain rate), full (also the force) or none" },
  vtk_every = { 0, doc = "steps between VTU files (0 = none)" },
  history_every = { 10, doc = "steps between history rows" },
}
local m = load_material(p.material)
local a = al.a0
local dx = 0.5 * a  -- (010) layer spacing
local w, H = p.cells * a, p.height * a
local lateral = p.mode == "uniaxial_strain"
local margin = lateral and 0 or 4 * dx
box { lo = { -margin, -2 * H, -margin }, hi = { w + margin, 3 * H, w + margin },
      periodic = { lateral, false, lateral } }
fcc { a = a, cells = { p.cells, p.height, p.cells }, mass = al.mass, kind = "sph" }
local top = 2 * p.height - 1  -- index of the last (010) layer
select { layers = { 0, 1 }, group = "bottom" }
select { layers = { top - 1, top }, group = "top" }
-- Gauge layers at a quarter and three quarters of the height: inside the homogeneous interior,
-- more than one kernel support away from the free ends next to the grips.
local g1, g2 = math.floor(top / 4 + 0.5), math.floor(3 * top / 4 + 0.5)
select { layers = { g1, g1 }, group = "gauge_bottom" }
select { layers = { g2, g2 }, group = "gauge_top" }
select { region = { lo = { -1, H / 3, -1 }, hi = { w + 1, 2 * H / 3, w + 1 } }, group = "mid" }
local yc = top * dx / 2
set_velocity { group = "all", fn = function(x, y, z) return 0, p.rate * (y - yc), 0 end }
sph { kernel = p.kernel, spacing = al.spacing, h_factor = p.h_factor, rho0 = al.rho0 }
simulation { dt = p.dt, steps = math.floor(p.strain / p.rate / p.dt + 0.5) }

engines {
  ForceReset {},
  CellBinner { skin = 0.5 },
  sph_solid { formulation = "updated", material = m, hardening = p.hardening,
              correction = p.correction, alpha = p.alpha, beta = 0.0,
              artificial_stress = p.artificial_stress },
  Integrator { moving = { "top", "bottom" } },
  Probe { name = "gauge_top", group = "gauge_top", field = "position", every = p.history_every },
  Probe { name = "gauge_bottom", group = "gauge_bottom", field = "position", every = p.history_every },
  Probe { name = "mid", group = "mid", field = "stress", every = p.history_every },
  Probe { name = "mid_eps_p", group = "mid", field = "plastic_strain", every = p.history_every },
  VTKWriter { every = p.vtk_every },
  History { every = p.history_every },
}
