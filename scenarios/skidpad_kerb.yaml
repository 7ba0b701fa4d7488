# The FS skid pad (scenarios/skidpad.yaml) with a kerb strike: a 30 mm high, 0.3 m wide kerb with
# square edges laid across the pad at x = 4 m (its x-band spans every y, `side: both`). The car
# first strikes it 26 deg into the right circle, about 0.5 s after the entry line, at the speed
# the limit search starts from, and again every time its figure of eight crosses x = 4-4.3 m
# (twice a lap on each circle, and on the exit). A kerb struck hard in a corner: the vertical
# link loads' governing case (fst-drake loads RUN_FOLDER picks it up like any run's peaks).
# Struck at the limit, the kerb upsets the car: the whole run goes to the exit, but after the
# third strike the car leaves the lane, so its lap times are not a skid pad result; for the
# load case `--set duration=2` is enough (every wheel over the kerb once, 1.4-1.7 s).
# Height and width an engineering estimate of a race-track kerb's edge (sausage kerbs are
# 50-80 mm; a flat kerb's step is 20-40 mm).
event: skidpad
description: "FS skid pad, dry, a 30 mm kerb across the pad at x = 4 m"
time_step: 0.002
duration: 40.0
compliant_links: true
road:
  friction_scale: 1.0
  obstacles:
    - {type: kerb, x_m: 4.0, height_m: 0.03, length_m: 0.3, side: both}
output:
  sample_rate_hz: 500.0   # the strike lasts about 30 ms a wheel: 15 samples of it
skidpad:
  inner_diameter_m: 15.25
  outer_diameter_m: 21.25
  centre_distance_m: 18.25
  entry_length_m: 12.0
  exit_length_m: 10.0
  rule_D_m: 17.10
  rule_k: 2.012
  initial_speed_mps: 10.5
  max_offset_target_m: 0.4
  speed_gain_mps_per_s: 0.4
  limit_margin_mps: 0.3
  crossover_slowdown: 0.08
  crossover_fraction: 0.2
