box { lo = { 0, 0, 0 }, hi = { 16.24, 16.24, 16.24 } }
fcc { a = 4.06, cells = 4, mass = 26.98 }
simulation { dt = 0.001, steps = 2 }
engines {
  ForceReset {},
  CellBinner {},
  LJForce {},
  Integrator {},
  History {},
  History { every = 5 },
}
