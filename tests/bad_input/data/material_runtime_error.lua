-- A material file that fails when it runs (cases_inputs.txt).
local gpa = units.GPa
return { E = 70 * gpa, nu = 0.33 * nothing_here }
