-- A pulse crosses the MD-SPH interface (docs/physics.md §7, test (c)), as a scene: an fcc column,
-- 2 x 2 cells across, periodic in x and z, md_layers (010) layers of LJ atoms over sph_layers of
-- SPH particles. A band of atoms 40 layers above the interface starts with v = -v0 exp(-u^2) (u:
-- distance from the band's centre in half_width layers) along y (polarization = longitudinal: a
-- compressive pulse) or along x (transverse: a shear pulse); either way it travels along [010] (y),
-- splits into two pulses of amplitude v0/2 and the downward one crosses the interface. For the
-- particle velocity the transmission is T = 2 Z_MD / (Z_MD + Z_SPH), Z = rho c (impedances of the
-- two sides; c the longitudinal or the transverse speed along [010]).
--
-- The interface and the free ends also move on their own from t = 0 (the unbalanced forces of the
-- missing bonds), so the pulse is the difference between this run and the same column with v0 = 0
-- (the study runs both). History every step: probe_md_x/y/z and probe_sph_x/y/z [Å/ps], the mean
-- velocity of one layer 8.5 layers above (incident pulse) and 8.5 below (transmitted) the
-- interface; the pulse is in the _y columns (longitudinal) or the _x columns (transverse). The
-- default duration is the polarization's: 1.1 ps longitudinal (c_L = 112.9 Å/ps along [010]),
-- 1.6 ps transverse (c_T = sqrt(C44 / rho) = 85.2 Å/ps in the LJ crystal, 65.3 and 52.4 Å/ps in
-- the isotropic saitoh2010 and lj_consistent): each ends after the transmitted peak has passed
-- the SPH probe (the slowest, lj_consistent's, at 1.28 ps) and before the pulse reflected from
-- the free top is back at the MD probe (its front at about 2.1 ps transverse).
local al = lj_aluminium
local p = params {
  md_layers = { 80, doc = "(010) layers of LJ atoms on top (even, >= 60: the band starts 40 layers above the interface)" },
  sph_layers = { 40, doc = "(010) layers of SPH particles below (even, >= 20)" },
  bridge = { "B", choices = { "A", "B", "C" }, doc = "MD-SPH bridging option: A (LJ across), B (SPH form, the paper's), C (mean)" },
  ghost = { "current", choices = { "none", "initial", "current" }, doc = "ghost-force correction of the bridge (as nanoindent.lua)" },
  formulation = { "total", choices = { "updated", "total" }, doc = "SPH side: updated (SPHDensity + SPHStress + SPHForce) or total (TLSPH)" },
  material = { "saitoh2010", type = "string", doc = "SPH material (saitoh2010: c_L = 140.07 Å/ps against the LJ crystal's 112.9 Å/ps along [010], T = 0.8925; lj_cubic: the crystal's C11, C12, C44, T = 1 for both polarizations)" },
  polarization = { "longitudinal", choices = { "longitudinal", "transverse" }, doc = "the band's initial velocity along y (longitudinal: compressive pulse, probes' _y columns) or along x (transverse: shear pulse, probes' _x columns); both travel along [010]" },
  v0 = { 0.5, unit = "Å/ps", doc = "peak initial speed of the band (0: the same column without a pulse, the baseline)" },
  half_width = { 12.0, doc = "1/e half width of the band in (010) layers" },
  duration = { 1.1, unit = "ps", doc = "simulated time (the default is the polarization's: 1.1 ps longitudinal, 1.6 ps transverse)" },
  dt = { 0.001, unit = "ps", doc = "time step" },
  presets = { polarization = { longitudinal = { duration = 1.1 }, transverse = { duration = 1.6 } } },
}
if p.md_layers % 2 ~= 0 or p.sph_layers % 2 ~= 0 or p.md_layers < 60 or p.sph_layers < 20 then
  error("md_layers (even, >= 60) and sph_layers (even, >= 20) are needed, got " .. p.md_layers .. ", " .. p.sph_layers)
end
if p.v0 < 0 or p.half_width <= 0 then
  error("v0 >= 0 and half_width > 0 are needed, got " .. p.v0 .. ", " .. p.half_width)
end
local a = al.a0
local dl = a / 2                        -- (010) layer spacing
local layers = p.md_layers + p.sph_layers
local yi = (p.sph_layers - 0.5) * dl    -- the interface plane
box { lo = { 0, -20, 0 }, hi = { 2 * a, layers * dl + 20, 2 * a }, periodic = { true, false, true } }
fcc { a = a, cells = { 2, layers / 2, 2 }, mass = al.mass }
select { layers = { 0, p.sph_layers - 1 }, kind = "sph" }
local yb, w, v0 = yi + 40 * dl, p.half_width * dl, p.v0
if p.polarization == "transverse" then
  set_velocity { fn = function(x, y, z) local u = (y - yb) / w return -v0 * math.exp(-u * u), 0, 0 end }
else
  set_velocity { fn = function(x, y, z) local u = (y - yb) / w return 0, -v0 * math.exp(-u * u), 0 end }
end
select { layers = { p.sph_layers + 8, p.sph_layers + 8 }, group = "probe_md" }
select { layers = { p.sph_layers - 9, p.sph_layers - 9 }, group = "probe_sph" }
sph { spacing = al.spacing, h_factor = 1.3, rho0 = al.rho0 }
simulation { dt = p.dt, steps = math.floor(p.duration / p.dt + 0.5) }

local bridge = { option = p.bridge, ghost_correction = p.ghost }
engines {
  md_sph_column_forces(p.formulation, load_material(p.material), bridge),
  Integrator {},
  Probe { name = "probe_md", group = "probe_md", field = "velocity" },
  Probe { name = "probe_sph", group = "probe_sph", field = "velocity" },
  History { every = 1 },
}
