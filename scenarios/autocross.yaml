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
  lateral_margin: 0.85 # the driver plans with 85 % of the envelope's lateral limit ...
  brake_margin: 0.85   # ... and of its braking limit
  preview_time_s: 0.15
  staging_m: 3.0
  launch_control: true
