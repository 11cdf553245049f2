box { lo = { 0, 0, 0 }, hi = { 1000, 1000, 1000 } }
sph { spacing = 1, rho0 = 2.7 }
block { lo = { 0, 0, 0 }, hi = { 1000, 1000, 1000 }, spacing = 1, density = 2.7 }
simulation { dt = 0.001, steps = 2 }
engines { ForceReset {}, Integrator {} }
