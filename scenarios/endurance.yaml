# FS endurance: flying laps of a closed track to 22 km (the FS rules), the
# number of laps from the track's length (endurance.laps overrides). Default
# track: models/tracks/endurance.yaml (the project's own layout, 439 m: 51 laps).
# A full 22 km is about 1230 s of simulated time (51 laps of ~24 s), about 35 min of one core
# (0.59 simulated s per CPU s, measured on 3 laps): try --set endurance.laps=2 first.
event: endurance
description: "FS endurance, the project's layout, dry"
time_step: 0.002
duration: 3000.0      # s: a cap; the run ends past the last lap's line
compliant_links: true
road:
  friction_scale: 1.0
output:
  sample_rate_hz: 20.0
endurance:
  track: ""            # empty: models/tracks/endurance.yaml
  distance_m: 22000.0
  laps: 0              # 0: enough laps for distance_m
  lateral_margin: 0.85
  brake_margin: 0.85
  preview_time_s: 0.15
  run_in_m: 30.0
  traction_control: true  # the motors' (powertrain.yaml's), as the autocross's launch control
