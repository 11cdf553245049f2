box { lo = { 0, 0, 0 }, hi = { 4060, 4060, 4060 } }
fcc { a = 4.06, cells = 1000, mass = 26.98 }
simulation { dt = 0.001, steps = 2 }
engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {} }
