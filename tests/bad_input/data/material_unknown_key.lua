-- A material file with a key the material schema does not have (cases_inputs.txt).
return { E = 70 * units.GPa, nu = 0.33, hardening = "none", colour = "grey" }
