-- mdsph prelude: Lua-side helpers loaded before every scene (compiled into the binary).
-- Units: mdsph works in LAMMPS "metal" units (Å, ps, eV, amu, K; stress eV/Å³).
-- Multiply a value by a unit to convert it into metal units: 5 * units.m_s is 0.05 Å/ps;
-- divide to convert back: stress / units.GPa is the stress in GPa.
units = {
  -- length (Å)
  A = 1.0, nm = 10.0, um = 1.0e4, m = 1.0e10,
  -- time (ps)
  ps = 1.0, fs = 1.0e-3, ns = 1.0e3, s = 1.0e12,
  -- energy (eV), mass (amu), temperature (K)
  eV = 1.0, meV = 1.0e-3, amu = 1.0, K = 1.0,
  -- stress / pressure (eV/Å³); constants of docs/PHYSICS.md §0
  eV_A3 = 1.0, GPa = 6.241509e-3, MPa = 6.241509e-6, Pa = 6.241509e-12, bar = 6.241509e-7,
  -- velocity (Å/ps)
  A_ps = 1.0, m_s = 0.01, km_s = 10.0,
  -- density (amu/Å³)
  amu_A3 = 1.0, g_cm3 = 1.0 / 1.660539, kg_m3 = 1.0 / 1660.539,
  -- force (eV/Å)
  eV_A = 1.0, nN = 1.0 / 1.602177,
}

-- Aluminium in the Lennard-Jones model of docs/PHYSICS.md §8 (Halicioglu & Pound 1975).
lj_aluminium = {
  epsilon = 0.392,   -- eV
  sigma = 2.620,     -- Å
  cutoff = 6.55,     -- Å, 2.5 sigma
  mass = 26.9815,    -- amu
  a0 = 4.05996,      -- Å, 0 K lattice constant with rc = 2.5 sigma (zero stress)
  atomic_volume = 4.05996^3 / 4,  -- Å³
}
