-- Interface patch test of the MD-SPH bridge (docs/physics.md §7, test (b)), as a scene: an fcc
-- column of LJ atoms (top md_layers (010) layers) over SPH particles (bottom sph_layers), 2 x 2
-- cells across, periodic in x and z (uniaxial strain). The two end layer pairs are grips: they move
-- apart along y so that the column is stretched to `strain` in `strain_time`, then they are held
-- (Integrator moving_until) while the rest relaxes under viscous damping. In equilibrium the axial
-- stress is uniform, so a consistent interface leaves the bulk of both sides at the same sigma_yy;
-- what the bridge does wrong at the interface shows as a mismatch between them.
--
-- History (every `history_every` steps, each a mean over the last `window` steps): bulk_md_* and
-- bulk_sph_* [GPa], the stress of the MD and SPH layers 7 to 17 Å from the interface (more than a
-- cutoff from it and from the grips); ke [eV] says how far the relaxation has come.
local al = lj_aluminium
local p = params {
  md_layers = { 12, doc = "(010) layers of LJ atoms on top (even)" },
  sph_layers = { 12, doc = "(010) layers of SPH particles below (even)" },
  bridge = { "B", choices = { "A", "B", "C" }, doc = "MD-SPH bridging option: A (LJ across), B (SPH form, the paper's), C (mean)" },
  ghost = { "current", choices = { "none", "initial", "current" }, doc = "ghost-force correction of the bridge (as nanoindent.lua)" },
  formulation = { "total", choices = { "updated", "total" }, doc = "SPH side: updated (SPHDensity + SPHStress + SPHForce) or total (TLSPH)" },
  material = { "lj_consistent", type = "string", doc = "SPH material (lj_consistent: the SPH C11 equals the LJ crystal's, so both sides carry the same stress at the same strain)" },
  strain = { 0.005, doc = "axial strain the grips impose [1]" },
  strain_time = { 0.5, unit = "ps", doc = "time over which the grips reach `strain`; they are held after it" },
  damping = { 10.0, unit = "1/ps", doc = "viscous damping of the free particles (the column's lowest mode, ~7 rad/ps, is overdamped)" },
  duration = { 4.0, unit = "ps", doc = "simulated time (strain_time + the relaxation)" },
  dt = { 0.001, unit = "ps", doc = "time step" },
  history_every = { 100, type = "integer", doc = "steps between history rows" },
  window = { 100, type = "integer", doc = "steps of the time average of each bulk-stress row" },
}
if p.md_layers % 2 ~= 0 or p.sph_layers % 2 ~= 0 or p.md_layers < 10 or p.sph_layers < 10 then
  error("md_layers and sph_layers must be even and >= 10 (a bulk more than a cutoff from the interface and the grips), got " .. p.md_layers .. ", " .. p.sph_layers)
end
if not (p.strain_time > 0 and p.strain_time < p.duration) then
  error("strain_time must be in (0, duration), got " .. p.strain_time)
end
local a = al.a0
local dl = a / 2                     -- (010) layer spacing
local layers = p.md_layers + p.sph_layers
local y_if = (p.sph_layers - 0.5) * dl  -- the interface plane, between the two kinds
local len = (layers - 1) * dl            -- grip to grip (lowest layer at y = 0)
box { lo = { 0, -20, 0 }, hi = { 2 * a, len + 20, 2 * a }, periodic = { true, false, true } }
fcc { a = a, cells = { 2, layers / 2, 2 }, mass = al.mass }
select { layers = { 0, p.sph_layers - 1 }, kind = "sph" }
select { layers = { 0, 1 }, group = "grip_lo" }
select { layers = { layers - 2, layers - 1 }, group = "grip_hi" }
local function band(name, lo, hi)  -- layers lo..hi Å from the interface (negative: SPH side)
  local y0, y1 = y_if + math.min(lo, hi), y_if + math.max(lo, hi)
  select { region = { lo = { -1, y0, -1 }, hi = { 2 * a + 1, y1, 2 * a + 1 } }, group = name }
end
band("bulk_md", 7, 17)
band("bulk_sph", -7, -17)
-- The grips move apart at the speed that gives `strain` at strain_time (each end half of it).
local rate = p.strain / p.strain_time
local yc = len / 2
set_velocity { group = "grip_lo", v = { 0, -rate * yc, 0 } }
set_velocity { group = "grip_hi", v = { 0, rate * yc, 0 } }
sph { spacing = al.spacing, h_factor = 1.3, rho0 = al.rho0 }
simulation { dt = p.dt, steps = math.floor(p.duration / p.dt + 0.5) }

local bridge = { option = p.bridge, ghost_correction = p.ghost }
local every, window = p.history_every, math.min(p.window, p.history_every)
engines {
  md_sph_column_forces(p.formulation, load_material(p.material), bridge),
  Integrator { moving = { "grip_lo", "grip_hi" }, moving_until = p.strain_time,
               damping = p.damping, damping_until = p.duration },
  Probe { name = "bulk_md", group = "bulk_md", field = "stress", every = every, window = window },
  Probe { name = "bulk_sph", group = "bulk_sph", field = "stress", every = every, window = window },
  History { every = every },
}
