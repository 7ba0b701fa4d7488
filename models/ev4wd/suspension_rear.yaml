# Rear axle: LEFT corner in vehicle coordinates (ISO 8855, metres; origin on
# the ground under the FRONT axle, so the rear axle is at x = -1.575 m: a
# wheelbase of 1.575 m, comparable cars 1.525-1.60 m). Right corner mirrored.
#
# ev4wd rear: the FST 05e's representative wishbones and toe rod
# (models/fst05e: rear track 1.20 m, toe rod behind the axle at the height that
# gives no bump steer, no caster, roll centre about 58 mm up), with a PULLROD
# in place of the pushrod: the rod runs from high on the upright (just below the
# upper ball joint) down to a rocker on the floor of the rear frame, in tension,
# as on many top cars, which keeps the rocker, coilover and bar low (a lower
# CG, and room above for the rear wing's mounts and the accumulator). The
# rocker geometry is laid out by engineering judgement for an installation
# ratio near the front's (the K&C rig measures it) with the coilover square to
# its rocker arm; the hub motor's mass sits on the upright (powertrain.yaml).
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
  pushrod_outboard:     [-1.575, 0.515, 0.315]   # pullrod end on the upright, 25 mm below the upper ball joint
  pushrod_inboard:      [-1.575, 0.245, 0.085]   # pullrod end on the rocker, low
  rocker_pivot:         [-1.575, 0.200, 0.110]   # rocker on the floor of the rear frame
  rocker_axis:          [ 1.0, 0.0, 0.0]         # rocker turns in the y-z plane
  # Coilover end on the rocker 60 mm from the pivot, square to the coilover line,
  # which runs up and inboard to the frame: 0.195 m installed, a 200 mm FS damper.
  coilover_rocker:      [-1.575, 0.2463, 0.1483]
  coilover_chassis:     [-1.575, 0.1218, 0.2987]
  arb_droplink_rocker:  [-1.575, 0.250, 0.110]   # 50 mm rocker arm for the drop link
  arb_droplink_bar:     [-1.575, 0.250, 0.210]   # vertical 100 mm drop link, up to the bar
  arb_bar_pivot:        [-1.675, 0.250, 0.210]   # bar runs across the car; 100 mm arm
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
    # 78.8 N/mm (450 lb/in, a stock FS spring): the pullrod rocker's lower
    # installation ratio (about 0.66 against the front's 0.74, K&C rig) needs a
    # stiffer spring for a wheel rate near the front's (estimate). No rear heave
    # spring: the rear ride height matters less to this aero map (aero.yaml).
    rate: 78800.0
    # Installed length plus the static compression that carries the rear corner
    # at design ride height (solved on the K&C rig's static pad loads; README.md).
    free_length: 0.20586
  damper:
    bump:    [[0.0, 0.0], [0.05, 200.0], [0.15, 360.0], [0.50, 700.0]]
    rebound: [[0.0, 0.0], [0.05, 270.0], [0.15, 500.0], [0.50, 980.0]]
  bump_stop:
    gap: 0.015
    stiffness: 2.0e7
    exponent: 2.0
  droop_travel: 0.0095   # m: top-out just before the spring unseats (free - installed = 10.7 mm)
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
  upright_mass: 2.5            # kg, as the front (the hub motor is added from powertrain.yaml)
  upright_inertia: [0.018, 0.018, 0.013]
  wheel_mass: 4.5              # kg, as the front
  wheel_inertia: [0.11, 0.19, 0.11]
tire_file: tires/ev4wd_10in.tir
rod: pullrod
