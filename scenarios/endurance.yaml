# FS endurance: flying laps of a closed track to 22 km (the FS rules), the
# number of laps from the track's length (endurance.laps overrides). Default
# track: models/tracks/endurance.yaml (the project's own layout, 439 m: 51 laps).
# A full 22 km is about 1350 s of simulated time (51 laps of 26.4 s at the 25 kW below), about
# 7 min of one idle AMD EPYC core (3.4 simulated s per CPU s): try --set endurance.laps=2 first.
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
  # An endurance pace, below the autocross's 0.90, of the envelope with the car's measured lateral
  # limit (models/fst05e/lateral_limit.yaml): over many laps one corner entry too fast spins it.
  # On the computed envelope (before the measured one) 0.85 spun in lap 4 and 0.80 (about 0.87 of
  # the measured limit) ran 12 laps clean, 24.3 s a lap, 0.415 kWh/km; the whole 22 km: 32 laps
  # clean, then battery_empty at t = 802 s, 14.8 km, after 5.85 kWh of the 6.8 kWh pack
  # (regeneration is off in powertrain.yaml). At 0.87 of the measured limit, 3 laps clean: at the
  # 25 kW below 26.41, 26.43, 26.43 s (QSS 25.25 s), 0.242 kWh/km; at 80 kW 24.13, 24.08, 24.09 s.
  lateral_margin: 0.87
  brake_margin: 0.80
  preview_time_s: 0.15
  run_in_m: 30.0
  traction_control: true  # the motors' (powertrain.yaml's), as the autocross's launch control
  # The energy strategy: 25 kW at the accumulator, not the car's 80 kW. At 80 kW (0.415 kWh/km)
  # the representative 6.8 kWh pack is empty at 14.8 km (regeneration is off in powertrain.yaml);
  # 3 laps measured: 40 kW 25.2 s a lap, 0.316 kWh/km; 30 kW 25.8 s, 0.271 kWh/km (22 km would
  # need 5.97 kWh, near the ~5.9 kWh the pack gives before it cannot supply 2 kW). At 25 kW the
  # whole 22.4 km on the computed envelope at 0.80: 51 laps of 26.30 s, 5.42 kWh, final SOC 0.19; on
  # the measured one at 0.87 (this file): 51 laps of 26.41-26.46 s, no cones, 5.35 kWh, SOC 0.20.
  # 0: the car's own limit.
  power_limit_W: 25000.0
