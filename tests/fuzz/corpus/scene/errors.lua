-- A scene with a parameter, a local function and pcall; it never calls engines{} (ConfigError).
local p = params { n = { 2, doc = "cells" }, name = { "a", choices = { "a", "b" } } }
local function twice(x) return 2 * x end
local ok, msg = pcall(function() return box { lo = { 0, 0, 0 } } end)
box { lo = { 0, 0, 0 }, hi = { twice(p.n) * 4.05, 8.1, 8.1 }, periodic = { true, false, true } }
fcc { a = 4.05, cells = { p.n, 2, 2 }, mass = 26.98 }
select { layers = { 0, 0 }, group = "bottom", spacing = 2.025 }
simulation { dt = 0.001, steps = 3 }
