-- A material file with E a string (cases_inputs.txt).
return { E = "stiff", nu = 0.33, hardening = "none" }
