# Four-post rig: the car on four pads, sine-swept 0.5-30 Hz at 0.02 m/s pad velocity in
# heave, pitch, roll and warp, 20 s each (after 1 s at rest). The stop condition ends the
# run when the last mode is done; duration is only the upper bound.
event: four_post
description: "Four-post rig, sine sweeps 0.5-30 Hz"
time_step: 0.002      # s: 16 steps per cycle at 30 Hz
duration: 82.0
compliant_links: true
output:
  sample_rate_hz: 200.0
four_post:
  modes: [heave, pitch, roll, warp]
  signal: sweep
  f_min_hz: 0.5
  f_max_hz: 30.0
  velocity_mps: 0.02
  max_amplitude_m: 0.004
  mode_duration_s: 20.0
  settle_s: 1.0
