-- a second lattice one box length along x: wrapped, it lands on the first
box { lo = { 0, 0, 0 }, hi = { 16.24, 16.24, 16.24 } }
fcc { a = 4.06, cells = 4, mass = 26.98 }
fcc { a = 4.06, cells = 1, mass = 26.98, origin = { 16.3, 0, 0 } }
simulation { dt = 0.001, steps = 2 }
engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {} }
