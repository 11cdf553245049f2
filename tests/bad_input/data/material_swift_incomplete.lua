-- A material file whose Swift law lacks n and F (cases_inputs.txt).
return { E = 70 * units.GPa, nu = 0.33, hardening = "swift", sigma_y = 1 * units.GPa }
