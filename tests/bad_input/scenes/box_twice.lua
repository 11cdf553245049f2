box { lo = { 0, 0, 0 }, hi = { 16.24, 16.24, 16.24 } }
fcc { a = 4.06, cells = 4, mass = 26.98 }
box { lo = { 0, 0, 0 }, hi = { 20, 20, 20 } }
simulation { dt = 0.001, steps = 2 }
engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {} }
