# A dynamic bump strike: the ride event at 40 km/h over a 30 mm, 0.5 m long (1 - cos) bump
# across the whole road at x = 10 m (a speed bump taken fast, or a swell in a track's surface;
# engineering estimate of a hard but survivable strike). Its link loads are what
# models/fst05e/load_cases.yaml's quasi-static 3 g bump case is compared against
# (fst-drake loads RUN_FOLDER picks the peaks up like any other run's).
event: ride
description: "Bump strike: 30 mm x 0.5 m bump at 40 km/h"
time_step: 0.002
duration: 2.0         # s: 22 m, both axles over the bump and settled again
compliant_links: true
road:
  surface:
    type: flat
  obstacles:
    - {type: bump, x_m: 10.0, height_m: 0.03, length_m: 0.5, side: both}
output:
  sample_rate_hz: 500.0
  full_rate_loads: true
ride:
  speed_kmh: 40.0
  measure_from_m: 5.0
