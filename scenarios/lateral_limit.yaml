# The car's own lateral limit on a fixed radius (ISO 4138's steady-state
# circular test, constant-radius method, taken to the limit): the speed raised
# slowly until the car can no longer hold the circle; the result is the most
# lateral acceleration it held (v^2/r of its CG, averaged over 1 s).
# `fst-drake measure-limit` runs it at several radii and writes the car's
# measured lateral limit, which the lap events and `fst-drake lapsim` plan on.
event: lateral_limit
description: "Lateral limit on a 15 m radius, slow speed ramp to the limit"
time_step: 0.002      # s: SAP plant step
duration: 60.0        # s: a cap; the run ends when the car leaves the circle
compliant_links: true
output:
  sample_rate_hz: 50.0
lateral_limit:
  radius_m: 15.0
  start_fraction: 0.7       # v^2/R at the start, of the computed envelope's limit on this radius
  end_fraction: 1.05        # ... at the end of the ramp (the car leaves the circle before it)
  ay_rate_mps2_per_s: 0.2   # quasi-steady rise of v^2/R; at half the rate the 15 m limit is 0.5 % lower (14.60 against 14.67 m/s^2)
  settle_s: 3.0
  window_s: 1.0
  hold_m: 0.5
  run_wide_m: 2.0
