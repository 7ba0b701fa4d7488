# ev4wd aerodynamics: front and rear wings and an undertray, as a ride-height map.
#
# REPRESENTATIVE, NOT MEASURED. Top FS cars of 2020-2025 publish CL A of about
# 3.5-4.5 m^2 and CD A of about 1.2-1.6 m^2 at L/D near 3 in team reports and
# design-event material; the shared reference (public-fs-car-data.md) lists
# 1.2-3.0 / 0.7-1.1 m^2 for the winged cars of the open-source simulators, which
# are older and smaller packages. Units: SI.

# ISA sea level, as the FST 05e.
air_density_kgpm3: 1.225

# The design point: CD A 1.30 m^2 and CL A 3.60 m^2 (L/D 2.8), inside the
# top-class band above (engineering estimate). At 15 m/s: 496 N of downforce,
# 179 N of drag; at 35 m/s: 2.7 kN and 1.0 kN.
cda_m2: 1.30
cla_m2: 3.60

# x = -0.835 m puts 47 % of the downforce on the front axle (1.575 m wheelbase),
# close to the 48 % static front weight so the balance hardly moves with speed;
# z = 0.30 m between the undertray and the rear wing (estimate).
reference_point: [-0.835, 0.0, 0.30]

# Still air.
wind_velocity_W_mps: [0.0, 0.0, 0.0]

# The map: CL A, CD A and balance (front share of the downforce) against the
# undertray's height above the road at the front and the rear axle. Its shape
# is an engineering estimate of what an undertray does (no team's data): lower
# is more downforce (about -10 m^2 per m at the front, where the undertray's
# leading edge is, -4 m^2 per m at the rear), nose-down pitch moves the balance
# forward (+3 points per 5 mm lower at the front, +1.5 per 5 mm higher at the
# rear), and below 15 mm at the front the floor
# stalls (CL A falls back by 0.4 m^2). Design: 30 mm front, 40 mm rear (rake).
# At the design point the map gives exactly the constants above (the loader
# checks it). Rows: front ride height; columns: rear ride height.
map:
  design_ride_height_m: [0.030, 0.040]
  front_ride_height_m: [0.010, 0.020, 0.030, 0.040, 0.050]
  rear_ride_height_m: [0.020, 0.030, 0.040, 0.050, 0.060]
  cla_m2:
    - [3.48, 3.44, 3.40, 3.36, 3.32]   # 10 mm: stalled
    - [3.78, 3.74, 3.70, 3.66, 3.62]
    - [3.68, 3.64, 3.60, 3.56, 3.52]   # design row
    - [3.58, 3.54, 3.50, 3.46, 3.42]
    - [3.48, 3.44, 3.40, 3.36, 3.32]
  cda_m2:
    - [1.30, 1.30, 1.30, 1.30, 1.30]
    - [1.33, 1.32, 1.32, 1.31, 1.31]
    - [1.31, 1.31, 1.30, 1.30, 1.29]
    - [1.30, 1.29, 1.29, 1.28, 1.28]
    - [1.29, 1.28, 1.28, 1.27, 1.27]
  front_share:
    - [0.470, 0.500, 0.530, 0.560, 0.590]
    - [0.470, 0.500, 0.530, 0.560, 0.590]
    - [0.410, 0.440, 0.470, 0.500, 0.530]
    - [0.350, 0.380, 0.410, 0.440, 0.470]
    - [0.290, 0.320, 0.350, 0.380, 0.410]
