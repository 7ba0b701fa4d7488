# FS autocross: one lap of an open track from a standing start, timed from
# the start line to the finish. Default track: models/tracks/autocross.yaml
# (the project's own layout); any track file with --set autocross.track=FILE.
event: autocross
description: "FS autocross, the project's layout, dry"
time_step: 0.002      # s: SAP plant step
duration: 90.0        # s: a cap; the run ends past the finish line
compliant_links: true
road:
  friction_scale: 1.0
output:
  sample_rate_hz: 100.0
autocross:
  track: ""            # empty: models/tracks/autocross.yaml
  # The driver plans with 90 % of the envelope's lateral limit (the one the car measured on its own:
  # models/fst05e/lateral_limit.yaml, fst-drake measure-limit) and 85 % of its braking limit. At 0.94
  # the car spun in the slalom (a transient the steady-state limit does not have); 0.90-0.93 drove it
  # clean (28.14-28.02 s).
  lateral_margin: 0.90
  brake_margin: 0.85
  preview_time_s: 0.15
  staging_m: 3.0
  launch_control: true
