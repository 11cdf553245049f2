-- SPH J2 material fitted by `mdsph calibrate` to out/calibration/md/history.csv
-- (uniaxial_strain curve, consistent convention; yield at strain 0.02255; rms misfit of the hardening fit 1.291 GPa).
-- Load it in a scene with: local m = dofile("this file"); SPHStress(m)
return { E = 189.587 * units.GPa, nu = 0.353239, sigma_y = 3.15923 * units.GPa,
         hardening = "swift", n = 0.556005, F = 87.519 * units.GPa }
