-- SPH J2 material fitted by `mdsph calibrate` to out/calibration/md/history.csv
-- (uniaxial_strain curve, paper convention; yield at strain 0.02255; rms misfit of the hardening fit 1.518 GPa).
-- Load it in a scene with: local m = dofile("this file"); SPHStress(m)
return { E = 308.701 * units.GPa, nu = 0.362092, sigma_y = 6.9612 * units.GPa,
         hardening = "swift", n = 0.342056, F = 63.0374 * units.GPa }
