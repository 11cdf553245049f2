-- A good material file, every key valid (cases_inputs.txt): Table 1 of Saitoh et al.
return { E = 311.1 * units.GPa, nu = 0.361, hardening = "swift", sigma_y = 7.002 * units.GPa,
         F = 56.47 * units.GPa, n = 0.3605 }
