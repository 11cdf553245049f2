box { lo = { 0, 0, 0 }, hi = { 10, 10, 10 } }
error({ reason = "a table, not a string" })
