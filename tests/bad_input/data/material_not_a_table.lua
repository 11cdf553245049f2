-- A material file that returns a number (cases_inputs.txt).
return 70
