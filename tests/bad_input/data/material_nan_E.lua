-- A material file with E = NaN (cases_inputs.txt).
return { E = 0 / 0, nu = 0.33, hardening = "none" }
