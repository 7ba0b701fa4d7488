# The car's lateral limit measured by its own multibody simulation: written by
# `fst-drake measure-limit`; do not edit. Measure again after changing the car: a car
# whose files differ from the hash below plans on the computed envelope. How: `method`.
vehicle_hash: 66ecb36344471e91268d8cd36370a171c0388b1f18512f329bb37a2a16393862
method: "fst-drake measure-limit: the lateral_limit event (ISO 4138 steady-state circle, the speed raised until the car leaves it; v^2/r of the CG, best 1 s mean within 0.5 m of the radius; v^2/R rising 0.2 m/s^2 a second; time step 0.002 s, compliant links True, friction scale 1); at 50 m the car left the circle before its limit and was measured again with lateral_limit.settle_s=6 lateral_limit.start_fraction=0.5"
measured: "2026-12-23 17:29 UTC, fst-drake 0.1.0, x86_64"
points:
  - {radius_m: 8, speed_mps: 11.6349, lateral_limit_mps2: 16.5229, computed_mps2: 16.5682}   # 0.9973 of the computed
  - {radius_m: 15, speed_mps: 16.1291, lateral_limit_mps2: 17.2366, computed_mps2: 17.7046}   # 0.9736 of the computed
  - {radius_m: 30, speed_mps: 23.0492, lateral_limit_mps2: 17.5013, computed_mps2: 20.0688}   # 0.8721 of the computed
  - {radius_m: 50, speed_mps: 29.8965, lateral_limit_mps2: 17.7631, computed_mps2: 23.0143}   # 0.7718 of the computed
