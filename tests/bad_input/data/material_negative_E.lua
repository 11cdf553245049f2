-- A material file with a negative Young modulus (cases_inputs.txt).
return { E = -70 * units.GPa, nu = 0.33, hardening = "none" }
