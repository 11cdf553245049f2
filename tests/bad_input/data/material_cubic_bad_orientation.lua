-- A cubic material file whose orientation is a reflection, not a rotation (cases_cubic.txt).
return { C11 = 341.2 * units.GPa, C12 = 194.3 * units.GPa, C44 = 194.3 * units.GPa,
         orientation = { { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } }, hardening = "none" }
