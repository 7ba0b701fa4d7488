# Rack and pinion: the FST 05e's (models/fst05e/steering.yaml), kept: the ev4wd has the same front geometry and steering arm. Representative values (engineering estimates).
# c-factor: 80 mm of rack travel per pinion revolution; with the ~70 mm steering
# arm this is an overall steering ratio of about 5.5:1, usual for FS cars
# (4:1 to 6:1), the K&C rig reports the exact figure.
c_factor: 0.080
rack_mass: 0.8              # kg: rack bar, ends and tie-rod halves (estimate)
pinion_inertia: 0.001       # kg m^2: pinion and lower column below the compliance (estimate)
steering_wheel_range: 2.1   # rad lock to centre (about 120 deg, typical FS)
rack_travel_limit: 0.027    # m centre to stop: c-factor x range / 2 pi
shaft:
  # Steel tube column, 20 x 2 mm, 0.45 m (estimate). G J / L = 1650 N m/rad.
  length: 0.45
  outer_diameter: 0.020
  wall: 0.002
  shear_modulus: 80.0e9     # Pa, steel
column_other_stiffness: 3000.0   # N m/rad: two U-joints and splines (estimate)
column_damping: 0.5              # N m s/rad: friction in the column, as damping (estimate)
