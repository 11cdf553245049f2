-- Uniaxial tension of an SPH block (docs/PHYSICS.md §11.3). The top and bottom layers are driven
-- apart along y at +-speed/2 (moving groups); the block starts with the matching linear velocity
-- profile so the deformation is homogeneous from the first step. mode = uniaxial_strain: periodic
-- in x and z (lateral strain zero); mode = uniaxial_stress: free lateral surfaces.
-- History: gauge_top_y, gauge_bottom_y [A] (mean y of the layers next to the grips) and the mean
-- stress of the middle third, mid_xx ... mid_xz [GPa]; strain = gauge length / initial - 1.
local al = lj_aluminium
local p = params {
  mode = { "uniaxial_strain", doc = "uniaxial_strain or uniaxial_stress" },
  cells = { 4, doc = "particles across the block in x and z" },
  height = { 24, doc = "particles along y" },
  spacing = { al.spacing, unit = "Å", doc = "particle spacing" },
  strain = { 0.06, doc = "final engineering strain" },
  rate = { 0.01, unit = "1/ps", doc = "strain rate" },
  dt = { 2.0e-3, unit = "ps", doc = "time step" },
  material = { "saitoh2010", doc = "material preset" },
  hardening = { "swift", doc = "swift, ludwik, linear or none" },
  alpha = { 0.5, doc = "artificial viscosity alpha" },
  artificial_stress = { true, doc = "Gray-Monaghan artificial stress" },
  kernel = { "cubic_spline", doc = "cubic_spline or wendland_c2" },
  h_factor = { 1.5, doc = "h / spacing (1.5: stable in tension, see docs/results.md)" },
  vtk_every = { 0, doc = "steps between VTU files (0 = none)" },
  history_every = { 10, doc = "steps between history rows" },
}
local m = materials[p.material]
if m == nil then error("unknown material '" .. p.material .. "'; valid: saitoh2010, lj_consistent") end
if p.mode ~= "uniaxial_strain" and p.mode ~= "uniaxial_stress" then
  error("mode must be uniaxial_strain or uniaxial_stress, got " .. p.mode)
end
local dx = p.spacing
local w, H = p.cells * dx, p.height * dx
local lateral = p.mode == "uniaxial_strain"
local margin = lateral and 0 or 4 * dx
box { lo = { -margin, -2 * H, -margin }, hi = { w + margin, 3 * H, w + margin },
      periodic = { lateral, false, lateral } }
block { lo = { 0, 0, 0 }, hi = { w, H, w }, spacing = dx, density = al.rho0 }
local function band(name, y0, y1)
  select { region = { lo = { -1, y0, -1 }, hi = { w + 1, y1, w + 1 } }, group = name }
end
band("bottom", -1, 2 * dx)
band("top", H - 2 * dx, H + 1)
band("gauge_bottom", 2 * dx, 3 * dx)
band("gauge_top", H - 3 * dx, H - 2 * dx)
band("mid", H / 3, 2 * H / 3)
local yc = H / 2
set_velocity { group = "all", fn = function(x, y, z) return 0, p.rate * (y - yc), 0 end }
sph { kernel = p.kernel, spacing = dx, h_factor = p.h_factor, rho0 = al.rho0 }
simulation { dt = p.dt, steps = math.floor(p.strain / p.rate / p.dt + 0.5) }

engines {
  ForceReset {},
  CellBinner { skin = 0.5 },
  SPHDensity {},
  SPHStress(with(m, { hardening = p.hardening })),
  SPHForce { alpha = p.alpha, beta = 0.0, artificial_stress = p.artificial_stress },
  Integrator { moving = { "top", "bottom" } },
  Probe { name = "gauge_top", group = "gauge_top", field = "position", every = p.history_every },
  Probe { name = "gauge_bottom", group = "gauge_bottom", field = "position", every = p.history_every },
  Probe { name = "mid", group = "mid", field = "stress", every = p.history_every },
  Probe { name = "mid_eps_p", group = "mid", field = "plastic_strain", every = p.history_every },
  VTKWriter { every = p.vtk_every },
  History { every = p.history_every },
}
