-- Rotating elastic-plastic Al cylinder (Saitoh, Akagi, Okada §3.2, Figs. 1-2; docs/physics.md §6): why plain SPH
-- loses angular momentum, and the fixes. An SPH cylinder of radius R, periodic along its axis z
-- (plane strain), spins about z at omega. mode = "driven": a rigid core (r < core_radius) is
-- turned at omega by a RigidDriver and the ring follows it (Akagi et al.); mode = "free": no
-- core, the whole cylinder starts in rigid rotation and nothing drives it (the angular-momentum
-- test). Both start in rigid rotation, so nothing but the SPH forces can change the spin.
--   torque = none | scale | gauss    TorqueScaling off, T1 (pairwise scaling) or T2 (Gaussian)
--   formulation = updated | total        updated-Lagrangian SPH or TLSPH (total-Lagrangian)
--   correction = none | gradient | full  (updated) plain SPH, the kernel-corrected velocity
--                                        gradient, or also the corrected pair force, which
--                                        conserves angular momentum by construction (the
--                                        default; docs/physics.md §6.3)
-- omega = 0 (default) sets omega from the rim speed: omega R = rim_ratio c_s, c_s = sqrt(G/rho0)
-- the shear-wave speed (the paper's 100 rad/s is for a macroscopic body: at R = 50 Å it would be
-- 1e-10 rad/ps, nothing would happen). rim_ratio = 0.015 gives omega = 0.0196 rad/ps at R = 50 Å
-- with saitoh2010 (period 321 ps, centrifugal stress ~ rho0 omega^2 R^2 = 0.025 GPa, elastic).
-- History: Lz (angular momentum), total energy, ring_vm (mean von Mises), ring_vm_max, driver
-- torque (driven), TorqueScaling_torque (the internal torque removed, eV).
local al = lj_aluminium
local p = params {
  mode = { "driven", choices = { "driven", "free" }, doc = "driven (rigid core turned at omega) or free (no core, initial spin)" },
  torque = { "none", choices = { "none", "scale", "gauss" }, doc = "TorqueScaling: none, scale (T1) or gauss (T2)" },
  formulation = { "updated", choices = { "updated", "total" },
                  replaced = { standard = "formulation=updated correction=gradient (or correction=none: plain SPH)",
                               corrected = "formulation=updated correction=full" },
                  doc = "updated (SPHDensity + SPHStress + SPHForce) or total (TLSPH, total-Lagrangian)" },
  correction = { "full", choices = { "none", "gradient", "full" },
                 doc = "formulation = updated: none (plain SPH), gradient (kernel-corrected velocity gradient: no spurious strain rate of rigid rotation at the free surface) or full (also the corrected, angular-momentum-conserving force)" },
  radius = { 50.0, unit = "Å", doc = "cylinder radius R" },
  core_radius = { 15.0, unit = "Å", doc = "radius of the rigid core (mode = driven)" },
  spacing = { 0.0, unit = "Å", doc = "particle spacing (0: the Al equivalent spacing, 2.5576 Å)" },
  layers_z = { 2, doc = "particle layers along the periodic axis" },
  omega = { 0.0, unit = "rad/ps", doc = "angular velocity (0: from rim_ratio)" },
  rim_ratio = { 0.015, doc = "omega R / c_s when omega = 0" },
  revolutions = { 3.0, doc = "simulated time in revolutions (duration = revolutions 2 pi / omega)" },
  dt = { 0.005, unit = "ps", doc = "time step (SPH limit 0.3 h / c_L = 0.0071 ps at 2.5576 Å)" },
  material = { "saitoh2010", doc = "material preset: saitoh2010 or lj_consistent" },
  elastic = { false, doc = "no yield (hardening = none)" },
  alpha = { 1.0, doc = "artificial viscosity alpha (beta = alpha)" },
  artificial_stress = { true, doc = "Gray-Monaghan artificial stress (off with correction = full, which it would break)" },
  vtk_every = { 0, doc = "steps between VTU files (0 = 16 per revolution)" },
  history_every = { 0, doc = "steps between history rows (0 = 200 per revolution)" },
  renamed = { l_correction = "correction (gradient for true, none for false)" },
}
local m = load_material(p.material)
local driven = p.mode == "driven"
if driven and not (p.core_radius > 0 and p.core_radius < p.radius) then
  error("core_radius must be in (0, radius) for mode = driven")
end

local dx = p.spacing > 0 and p.spacing or al.spacing
local R, Rc = p.radius, p.core_radius
local G = m.E / (2 * (1 + m.nu))
local c_s = math.sqrt(G / al.rho0 * 9648.533)  -- Å/ps (eV/amu -> Å²/ps²)
local omega = p.omega ~= 0 and p.omega or p.rim_ratio * c_s / R
local period = 2 * math.pi / math.abs(omega)
local steps = math.floor(p.revolutions * period / p.dt + 0.5)
local per_rev = math.floor(period / p.dt + 0.5)
local every = p.history_every > 0 and p.history_every or math.max(1, per_rev // 200)
local vtk = p.vtk_every > 0 and p.vtk_every or math.max(1, per_rev // 16)

-- Lattice sites at (k + 1/2) dx, symmetric about the axis.
local n = math.ceil(R / dx)
local wz = p.layers_z * dx
box { lo = { -R - 6 * dx, -R - 6 * dx, 0 }, hi = { R + 6 * dx, R + 6 * dx, wz },
      periodic = { false, false, true } }
block { lo = { -n * dx, -n * dx, 0 }, hi = { n * dx, n * dx, wz }, spacing = dx, density = al.rho0,
        where = function(x, y, z) return x * x + y * y < R * R end }
if driven then
  select { group = "core", where = function(x, y, z) return x * x + y * y < Rc * Rc end }
  select { group = "ring", where = function(x, y, z) return x * x + y * y >= Rc * Rc end }
else
  select { group = "ring", where = function(x, y, z) return true end }
end
set_velocity { fn = function(x, y, z) return -omega * y, omega * x, 0 end }
sph { spacing = dx, h_factor = 1.3, rho0 = al.rho0 }
simulation { dt = p.dt, steps = steps }

local fix = {}
if p.torque ~= "none" then
  fix = { TorqueScaling { torque_fix = p.torque, group = "ring", axis = "z" } }
end
local driver = {}
if driven then driver = { RigidDriver { group = "core", axis = "z", omega = omega, x = 0, y = 0, z = 0 } } end
local hardening = p.elastic and "none" or nil
local solid
if p.formulation == "total" then
  solid = sph_solid { formulation = "total", material = m, hardening = hardening,
                      hourglass_stiffness = 10.0, alpha = p.alpha, beta = p.alpha }
else
  -- The artificial stress would break the corrected force's angular-momentum conservation.
  solid = sph_solid { formulation = "updated", material = m, hardening = hardening,
                      correction = p.correction, alpha = p.alpha, beta = p.alpha,
                      artificial_stress = p.artificial_stress and p.correction ~= "full" }
end
engines {
  ForceReset {},
  CellBinner { skin = 0.5 },
  solid,
  fix,
  Integrator { fixed = driven and { "core" } or {} },
  driver,
  Probe { name = "ring_vm", group = "ring", field = "von_mises", every = every },
  Probe { name = "ring_vm_max", group = "ring", field = "von_mises", reduce = "max", every = every },
  VTKWriter { every = vtk },
  History { every = every },
}
