-- y is not periodic: the lattice starts 2 Å below the box
box { lo = { 0, 0, 0 }, hi = { 16.24, 30, 16.24 }, periodic = { true, false, true } }
fcc { a = 4.06, cells = 4, mass = 26.98, origin = { 0, -2, 0 } }
simulation { dt = 0.001, steps = 2 }
engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {} }
