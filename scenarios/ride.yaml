# Ride: a straight run at 60 km/h over an ISO 8608 class C road (a road "average" by the
# standard's classes; an FS track is smoother, a car park rougher), left and right tracks
# correlated as on an isotropic road. Results from 10 m on (after the 5 m lead-in).
event: ride
description: "Ride over an ISO 8608 class C road at 60 km/h"
time_step: 0.002      # s: the plant step the other events were shown converged at
duration: 10.0        # s: 167 m at 60 km/h
compliant_links: true
road:
  friction_scale: 1.0
  surface:
    type: iso8608
    class: C
    seed: 1
    length_m: 250.0
    left_right: correlated
output:
  sample_rate_hz: 200.0
ride:
  speed_kmh: 60.0
  measure_from_m: 10.0
