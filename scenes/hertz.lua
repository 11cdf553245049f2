-- Hertz contact (docs/physics.md §11.4): a rigid sphere (Indenter, docs/physics.md §10.1) pressed into an
-- elastic SPH half-space: P = (4/3) M R^(1/2) d^(3/2) with M = E* = E/(1 - nu^2) for an isotropic
-- material (357.7 GPa for saitoh2010) and the indentation modulus of the crystal for lj_cubic
-- (viz/indentation_modulus.py). Compare indenter_force[eV/A] with the approach d: history.csv's
-- axis_y[A] (the mean y of the top-layer particles next to the axis; d = its drop) or, less
-- exact, indenter_depth[A] (the sphere's, which includes its soft wall's penetration).
-- Hertz needs a contact radius a = sqrt(R d) >= 8 spacings and a slab >= 10 a wide and deep. With
-- levels = 1 (the default) the slab is uniform, a compromise that runs in minutes and is too
-- small for Hertz (the finite slab stiffens the response). levels = 2..4 grade it in depth:
-- band_layers layers at the spacing, then band_layers at 2x the spacing, ..., the coarsest level
-- filling the rest, so that the slab can be 10 a deep (tests/validation/hertz.sh). grading =
-- shells grades sideways as well (sph_shells, docs/user-guide.md "An adaptive hybrid slab"): the
-- finest level fills a box under the indenter, fine_halfwidth spacings to each side and
-- fine_depth deep, each coarser level a shell band_layers of its own spacings thick around the
-- finer one, the coarsest the rest, so the block can be many contact radii wide at a cost that
-- grows with the contact. The bottom is fixed, the sides periodic or free.
local al = lj_aluminium
local p = params {
  radius = { 100.0, unit = "Å", doc = "indenter radius R" },
  width = { 40, doc = "particles across the slab in x and z at the finest spacing (periodic; levels > 1: a multiple of 2^(levels-1))" },
  depth_particles = { 24, doc = "slab thickness in finest spacings (levels = 1: particle layers, the bottom 2 fixed; levels > 1: the bottom layer of the coarsest level fixed)" },
  levels = { 1, type = "integer", doc = "SPH resolution levels in depth: 1 = uniform; 2..4 = band_layers layers at each spacing 1x, 2x, 4x from the top, the coarsest filling the rest (formulation = total)" },
  band_layers = { 8, type = "integer", doc = "levels > 1: layers of each level but the coarsest (in that level's spacing; grading = shells: the shell's thickness)" },
  grading = { "depth", choices = { "depth", "shells" }, doc = "levels > 1: depth (bands stacked in y, each across the whole slab) or shells (nested boxes around a fine box under the indenter: graded sideways as well)" },
  fine_halfwidth = { 16, type = "integer", doc = "grading = shells: half width in x and z of the finest level's box, in finest spacings" },
  fine_depth = { 12, type = "integer", doc = "grading = shells: depth of the finest level's box, in finest spacings" },
  mts = { false, doc = "multiple time stepping: each level on its own power-of-two multiple of dt (TLSPH{mts}, formulation = total)" },
  spacing = { al.spacing, unit = "Å", doc = "finest particle spacing" },
  speed = { 0.5, unit = "Å/ps", doc = "indenter speed (0.5 Å/ps = 50 m/s, << c_L = 140 Å/ps)" },
  gap = { 1.0, unit = "Å", doc = "between the sphere and the surface at t = 0" },
  max_depth = { 6.0, unit = "Å", doc = "final indentation depth" },
  K = { 10.0, unit = "eV/Å³", doc = "indenter force constant" },
  dt = { 0.004, unit = "ps", doc = "time step" },
  material = { "saitoh2010", doc = "material preset or file (run elastic): saitoh2010, lj_consistent, lj_cubic (cubic, crystal axes = box axes: the (010) surface)" },
  alpha = { 0.5, doc = "artificial viscosity alpha" },
  hourglass_stiffness = { 10.0, doc = "TLSPH hourglass-control coefficient (formulation = total; 0 = off)" },
  sides = { "periodic", choices = { "periodic", "free" }, doc = "the slab's sides in x and z: periodic (an array of contacts, W apart: at depth their loads add up to a uniform pressure, so a slab deeper than wide is too soft) or free (a block: a half-space cut off at W and H)" },
  formulation = { "total", choices = { "updated", "total" }, doc = "total (TLSPH, total-Lagrangian, the formulation that converges on the plate) or updated (SPHDensity + SPHStress + SPHForce)" },
  vtk_every = { 0, doc = "steps between VTU files (0 = none)" },
  history_every = { 25, doc = "steps between history rows" },
}
local m = load_material(p.material)
local dx = p.spacing
if p.levels < 1 or p.levels > 4 then error("levels must be 1 .. 4, got " .. p.levels) end
if (p.levels > 1 or p.mts) and p.formulation ~= "total" then
  error("levels > 1 and mts need formulation = total (TLSPH); got formulation = " .. p.formulation)
end
local coarse = 2 ^ (p.levels - 1)               -- the coarsest spacing, in finest spacings
if p.width % coarse ~= 0 then
  error(string.format("levels = %d: width must be a multiple of %d (whole cells of the coarsest level), got %d",
                      p.levels, coarse, p.width))
end
local W, H = p.width * dx, p.depth_particles * dx
local periodic = p.sides == "periodic"
local margin = periodic and 0 or 2 * coarse * dx  -- free sides: room around the block
box { lo = { -margin, -coarse * dx, -margin }, hi = { W + margin, H + 2 * p.radius, W + margin },
      periodic = { periodic, false, periodic } }
if p.grading == "shells" and p.levels < 2 then error("grading = shells needs levels >= 2, got levels = " .. p.levels) end
if p.levels == 1 then
  block { lo = { 0, 0, 0 }, hi = { W, H, W }, spacing = dx, density = al.rho0 }
elseif p.grading == "shells" then
  if p.width % 2 ~= 0 or p.fine_halfwidth < 2 or 2 * p.fine_halfwidth >= p.width or p.fine_depth < 2 or p.fine_depth >= p.depth_particles then
    error(string.format("grading = shells: the fine box (2 x fine_halfwidth = %d across, fine_depth = %d deep) must fit inside the slab (width = %d, even; depth_particles = %d)",
                        2 * p.fine_halfwidth, p.fine_depth, p.width, p.depth_particles))
  end
  if p.depth_particles % coarse ~= 0 then
    error(string.format("levels = %d, grading = shells: depth_particles must be a multiple of %d (whole cells of the coarsest level), got %d",
                        p.levels, coarse, p.depth_particles))
  end
  local lv = {}
  -- Level 1 fills the fine box (the core, width 0); level k >= 2 a shell band_layers of its own
  -- spacings thick around level k-1's box; the last the rest.
  for k = 1, p.levels do
    lv[k] = { spacing = 2 ^ (k - 1) * dx }
    if k < p.levels then lv[k].width = k == 1 and 0 or p.band_layers * 2 ^ (k - 1) * dx end
  end
  local c = W / 2
  local _, info = sph_shells { lo = { 0, 0, 0 }, hi = { W, H, W }, fill_core = true, anchor = { "lo", "hi", "lo" },
                               core = { lo = { c - p.fine_halfwidth * dx, H - p.fine_depth * dx, c - p.fine_halfwidth * dx },
                                        hi = { c + p.fine_halfwidth * dx, H, c + p.fine_halfwidth * dx } },
                               lattice = "sc", density = al.rho0, h_factor = 1.3, levels = lv }
  for k, l in ipairs(info) do
    note(string.format("level %d (spacing %.4g Å): box x %.4g .. %.4g, y %.4g .. %.4g Å: %d particles",
                       k, lv[k].spacing, l.lo[1], l.hi[1], l.lo[2], l.hi[2], l.count))
  end
else
  if p.band_layers < 2 then error("band_layers must be >= 2, got " .. p.band_layers) end
  local lv, used = {}, 0
  for k = 1, p.levels - 1 do
    local s = 2 ^ (k - 1)
    lv[k] = { spacing = s * dx, depth = p.band_layers * s * dx }
    used = used + p.band_layers * s
  end
  local rest = p.depth_particles - used
  if rest < 2 * coarse or rest % coarse ~= 0 then
    error(string.format("levels = %d: depth_particles - %d (the finer bands) must be a multiple of %d and at least %d (two layers of the coarsest level), got depth_particles = %d (rest %d)",
                        p.levels, used, coarse, 2 * coarse, p.depth_particles, rest))
  end
  lv[p.levels] = { spacing = coarse * dx, depth = rest * dx }
  sph_block { lo = { 0, 0, 0 }, hi = { W, H, W }, axis = "y", from = "hi", lattice = "sc",
              density = al.rho0, h_factor = 1.3, levels = lv }
end
-- The fixed base: the bottom 2 layers of a uniform slab, the bottom layer of a graded one (two
-- layers of its coarsest level would hold a large part of the slab).
local base_top = p.levels == 1 and 2 * dx or coarse * dx
select { region = { lo = { -1, -1, -1 }, hi = { W + 1, base_top, W + 1 } }, group = "base" }
sph { spacing = dx, h_factor = 1.3, rho0 = al.rho0 }
local top = H - 0.5 * dx  -- highest particle layer
-- The surface next to the axis: the top-layer particles within one spacing of it in x and z.
select { region = { lo = { W / 2 - dx, top - 0.25 * dx, W / 2 - dx }, hi = { W / 2 + dx, top + 0.25 * dx, W / 2 + dx } },
         group = "axis" }
simulation { dt = p.dt, steps = math.floor((p.max_depth + p.gap) / p.speed / p.dt + 0.5) }
local solid
if p.formulation == "total" then
  solid = sph_solid { formulation = "total", material = m, hardening = "none", alpha = p.alpha, beta = 0.0,
                      hourglass_stiffness = p.hourglass_stiffness, mts = p.mts }
else
  solid = sph_solid { formulation = "updated", material = m, hardening = "none", skin = 0.5,
                      correction = "none", alpha = p.alpha, beta = 0.0 }
end
engines {
  ForceReset {},
  solid,
  Indenter { radius = p.radius, K = p.K, x = W / 2, y = top + p.radius + p.gap, z = W / 2,
             vy = -p.speed },
  Integrator { fixed = { "base" } },
  Probe { name = "axis", group = "axis", field = "position", every = p.history_every },
  VTKWriter { every = p.vtk_every },
  History { every = p.history_every },
}
