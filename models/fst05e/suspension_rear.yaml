# Rear axle: LEFT corner in vehicle coordinates (ISO 8855, metres; origin on
# the ground under the FRONT axle, so the rear axle is at x = -1.575 m: a
# wheelbase of 1.575 m, comparable cars 1.525-1.60 m). Right corner mirrored.
#
# REPRESENTATIVE geometry by engineering judgement (see suspension_front.yaml):
# rear track 1.20 m, toe rod behind the axle at the height that gives no bump
# steer (found on the K&C rig), no caster at the rear, the front's kingpin
# inclination. Wishbone pivots set for a roll centre about 58 mm up and some
# anti-squat.
axle: rear
hardpoints:
  lower_front_inboard:  [-1.375, 0.215, 0.151]
  lower_rear_inboard:   [-1.735, 0.215, 0.141]
  lower_outboard:       [-1.575, 0.550, 0.145]
  upper_front_inboard:  [-1.395, 0.255, 0.298]
  upper_rear_inboard:   [-1.725, 0.255, 0.308]
  upper_outboard:       [-1.575, 0.530, 0.340]
  steer_inboard:        [-1.700, 0.258, 0.301]   # toe rod end on the chassis; height for zero bump steer (K&C rig)
  steer_outboard:       [-1.650, 0.535, 0.335]   # 75 mm behind the axle
  pushrod_outboard:     [-1.575, 0.520, 0.165]
  pushrod_inboard:      [-1.575, 0.245, 0.500]
  rocker_pivot:         [-1.575, 0.205, 0.450]
  rocker_axis:          [ 1.0, 0.0, 0.0]
  coilover_rocker:      [-1.575, 0.149, 0.472]
  coilover_chassis:     [-1.575, 0.080, 0.292]
  arb_droplink_rocker:  [-1.575, 0.255, 0.450]
  arb_droplink_bar:     [-1.575, 0.255, 0.550]
  arb_bar_pivot:        [-1.675, 0.255, 0.550]
  wheel_center:         [-1.575, 0.600, 0.255]
static_camber_deg: -1.0   # less than the front: the driven wheels want a flat patch in traction (estimate)
static_toe_deg: 0.2       # slight toe-in at the rear for stability (estimate)
links:
  upper_front: &wishbone
    material: cfrp_tube
    outer_diameter: 0.016
    wall: 0.00106
    end_fitting_stiffness: 5.0e7
    bonded_ends: 2
    bond:
      insert_diameter: 0.0139
      bond_length: 0.025
      adhesive_thickness: 0.00015
      adhesive_shear_modulus: 0.9e9
  upper_rear: *wishbone
  lower_front: *wishbone
  lower_rear: *wishbone
  steer:   # toe rod
    material: cfrp_tube
    outer_diameter: 0.014
    wall: 0.00106
    end_fitting_stiffness: 5.0e7
    bonded_ends: 2
    bond:
      insert_diameter: 0.0119
      bond_length: 0.022
      adhesive_thickness: 0.00015
      adhesive_shear_modulus: 0.9e9
  pushrod:
    material: cfrp_tube
    outer_diameter: 0.018
    wall: 0.00106
    end_fitting_stiffness: 5.0e7
    bonded_ends: 2
    bond:
      insert_diameter: 0.0159
      bond_length: 0.028
      adhesive_thickness: 0.00015
      adhesive_shear_modulus: 0.9e9
coilover:
  spring:
    # 70 N/mm (400 lb/in) for the heavier 70 kg rear sprung corner. The K&C rig
    # measures an installation ratio of 0.709 and a wheel rate of 37.0 N/mm: a
    # ride rate of 27.7 N/mm with the tire, a rear ride frequency of 3.2 Hz,
    # close to the front's (engineering estimate).
    rate: 70000.0
    # Installed 0.1928 m plus the static compression that carries the rear
    # corner at design ride height: F_static / k = 963 N / 70 N/mm = 0.0138 m.
    free_length: 0.2065
  damper:
    bump:    [[0.0, 0.0], [0.05, 200.0], [0.15, 360.0], [0.50, 700.0]]
    rebound: [[0.0, 0.0], [0.05, 270.0], [0.15, 500.0], [0.50, 980.0]]
  bump_stop:
    gap: 0.015
    stiffness: 2.0e7
    exponent: 2.0
  droop_travel: 0.012   # m: top-out just before the spring unseats (13.7 mm)
rocker:
  mass: 0.25
  inertia_about_axis: 2.0e-4
anti_roll_bar:
  enabled: true
  # Rear bar from its geometry: a steel tube 10 x 1.5 mm, 0.40 m between the
  # arms (G = 80 GPa): G J / L of about 150 N m/rad, softer than the front for
  # a stable, slightly understeering balance (engineering estimate).
  geometry:
    outer_diameter: 0.010
    inner_diameter: 0.007
    length: 0.40
    shear_modulus: 80.0e9
unsprung:
  upright_mass: 3.0            # kg: upright, bearings, caliper, half the links (estimate)
  upright_inertia: [0.020, 0.020, 0.015]
  wheel_mass: 5.0              # kg, as the front; the motors are chassis-mounted
  wheel_inertia: [0.12, 0.21, 0.12]
tire_file: tires/fst05e_10in.tir
