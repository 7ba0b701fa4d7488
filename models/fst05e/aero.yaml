# FST 05e aerodynamics: drag and downforce at one reference point.
#
# REPRESENTATIVE, NOT MEASURED. No FST 05e aero data is public; the car is known to
# have had front and rear wings and a flat floor. The coefficient-area products
# are mid-range values of the published winged FS cars listed in the shared
# reference public-fs-car-data.md (AMZ fssim, QUT eufs_sim, OpenLapSim, PoliTo:
# CD*A 0.7-1.1 m^2, CL*A 1.2-3.0 m^2). Units: SI.

# ISA sea-level density (15 C, 1013 hPa). On a 25-30 C competition day it is
# ~1.17-1.18: set it per event.
air_density_kgpm3: 1.225

# Middle of the published 0.7-1.1 m^2 range.
cda_m2: 0.9
# Middle of the published 1.2-3.0 m^2 range; L/D = 2.3, typical of a full
# wing-and-floor FS package. At 15 m/s: 290 N of downforce, 124 N of drag.
cla_m2: 2.1

# Vehicle coordinates (x forward from the front axle, z up from the road).
# Engineering estimate: x = -0.85 m puts 46 % of the downforce on the front axle
# with this car's 1.575 m wheelbase (suspension_*.yaml wheel centres), close to
# its 47.0 % static front weight so the balance hardly shifts with speed. z = 0.35 m: centre of pressure between the floor and the rear wing.
reference_point: [-0.85, 0.0, 0.35]

# Ride-height and pitch sensitivities: none known, so zero (constant coefficients).
dcda_dride_height_m2_per_m: 0.0
dcda_dpitch_m2_per_rad: 0.0
dcla_dride_height_m2_per_m: 0.0
dcla_dpitch_m2_per_rad: 0.0

# Still air.
wind_velocity_W_mps: [0.0, 0.0, 0.0]
