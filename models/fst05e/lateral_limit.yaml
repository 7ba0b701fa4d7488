# The car's lateral limit measured by its own multibody simulation: written by
# `fst-drake measure-limit`; do not edit. Measure again after changing the car: a car
# whose files differ from the hash below plans on the computed envelope. How: `method`.
vehicle_hash: 7ddcefa6d6a6e2045df021527584778514a5814d0c837b0db449429fac97eb6f
method: "fst-drake measure-limit: the lateral_limit event (ISO 4138 steady-state circle, the speed raised until the car leaves it; v^2/r of the CG, best 1 s mean within 0.5 m of the radius; v^2/R rising 0.2 m/s^2 a second; time step 0.002 s, compliant links True, friction scale 1)"
measured: "2026-12-23 16:31 UTC, fst-drake 0.1.0, x86_64"
points:
  - {radius_m: 8, speed_mps: 10.6576, lateral_limit_mps2: 13.9941, computed_mps2: 15.4936}   # 0.9032 of the computed
  - {radius_m: 15, speed_mps: 14.934, lateral_limit_mps2: 14.6723, computed_mps2: 15.9617}   # 0.9192 of the computed
  - {radius_m: 30, speed_mps: 21.9556, lateral_limit_mps2: 15.8744, computed_mps2: 17.0459}   # 0.9313 of the computed
  - {radius_m: 50, speed_mps: 29.0009, lateral_limit_mps2: 16.787, computed_mps2: 18.4942}   # 0.9077 of the computed
