-- A helper file for the sandbox cases (cases_inputs.txt): dofile returns this table.
return { answer = 42 }
