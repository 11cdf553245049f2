-- A material file with an unknown hardening law (cases_inputs.txt).
return { E = 70 * units.GPa, nu = 0.33, hardening = "soft", sigma_y = 1 * units.GPa }
