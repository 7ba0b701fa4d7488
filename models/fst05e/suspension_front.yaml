# Front axle: LEFT corner in vehicle coordinates (ISO 8855, metres; origin on
# the ground under the front axle at design ride height). The right corner is
# the mirror image (y -> -y).
#
# REPRESENTATIVE geometry for a 10-inch-wheel FS car, laid out by engineering
# judgement to the usual targets (not the FST 05e's drawings, which are not
# public): front track 1.24 m (comparable cars 1.2-1.4 m), ball joints inside a
# 10" rim (about 0.10 m from the wheel centre), a shorter upper wishbone for
# negative camber gain in bump, about 6 deg kingpin inclination and 3 deg
# caster, a steering arm of about 70 mm ahead of the axle, a pushrod at about
# 50 deg to the rocker, and a rocker of about 0.06 m arms. Wishbone pivots set
# for a front roll centre about 40 mm above the ground and some anti-dive (the
# K&C rig, fst-drake kc, measures them).
axle: front
hardpoints:
  lower_front_inboard:  [ 0.200, 0.205, 0.135]
  lower_rear_inboard:   [-0.180, 0.215, 0.145]
  lower_outboard:       [ 0.000, 0.570, 0.150]   # 105 mm below the wheel centre
  upper_front_inboard:  [ 0.180, 0.265, 0.306]
  upper_rear_inboard:   [-0.180, 0.270, 0.296]
  upper_outboard:       [-0.010, 0.550, 0.345]   # 10 mm aft of the lower: caster
  steer_inboard:        [ 0.070, 0.215, 0.164]   # tie rod end on the rack; height for zero bump steer (K&C rig)
  steer_outboard:       [ 0.070, 0.560, 0.180]   # steering arm 70 mm ahead
  pushrod_outboard:     [ 0.000, 0.540, 0.170]   # pushrod acts on the upright
  pushrod_inboard:      [ 0.000, 0.260, 0.520]
  rocker_pivot:         [ 0.000, 0.220, 0.470]
  rocker_axis:          [ 1.0, 0.0, 0.0]         # rocker turns in the y-z plane
  # Coilover end on the rocker, placed so the coilover is square to its rocker arm.
  coilover_rocker:      [ 0.000, 0.164, 0.492]
  coilover_chassis:     [ 0.000, 0.095, 0.312]   # 0.1928 m installed: a 200 mm FS damper
  arb_droplink_rocker:  [ 0.000, 0.270, 0.470]   # 50 mm rocker arm for the drop link
  arb_droplink_bar:     [ 0.000, 0.270, 0.570]   # vertical 100 mm drop link
  arb_bar_pivot:        [-0.100, 0.270, 0.570]   # bar runs across the car; 100 mm arm
  wheel_center:         [ 0.000, 0.620, 0.255]   # about the loaded radius of a 10" FS tire
static_camber_deg: -1.5   # common FS front static camber (engineering estimate)
static_toe_deg: -0.2      # slight toe-out at the front for turn-in (estimate)
links:
  # Carbon tubes with bonded steel inserts, as on the FST 05e (public: carbon
  # suspension members). Section sizes are engineering estimates.
  upper_front: &wishbone
    material: cfrp_tube
    outer_diameter: 0.016      # m, a common FS wishbone tube
    wall: 0.00106              # m, 7 plies of 0.151 mm (materials.yaml)
    end_fitting_stiffness: 5.0e7   # N/m per end: rod end / spherical bearing (estimate)
    bonded_ends: 2
    bond: &bond
      insert_diameter: 0.0139      # m, the tube's bore
      bond_length: 0.025           # m, about 1.8 x the bore (common practice)
      adhesive_thickness: 0.00015  # m, controlled bond line (glass beads)
      adhesive_shear_modulus: 0.9e9  # Pa, toughened epoxy such as 3M DP490 (estimate)
  upper_rear: *wishbone
  lower_front: *wishbone
  lower_rear: *wishbone
  steer:   # tie rod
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
    # 61 N/mm (350 lb/in, a stock FS spring). The K&C rig measures an
    # installation ratio of 0.734 and a wheel rate of 34.7 N/mm: with the tire
    # (110 N/mm) in series a ride rate of 26.4 N/mm, a front ride frequency of
    # 3.3 Hz for the 61 kg sprung corner -- usual for a winged FS car (estimate).
    rate: 61000.0
    # Installed length 0.1928 m plus the static compression that carries the
    # front corner at design ride height with the driver in (free length set
    # as a team sets preload: F_static / k = 812 N / 61 N/mm = 0.0133 m).
    free_length: 0.2061
  damper:
    # Force against shaft speed; about 0.7 of critical at low speed falling to
    # about 0.35 at high speed for the front corner (engineering estimate, the
    # shape of a 2-way adjustable FS damper's curve).
    bump:    [[0.0, 0.0], [0.05, 180.0], [0.15, 330.0], [0.50, 650.0]]
    rebound: [[0.0, 0.0], [0.05, 240.0], [0.15, 450.0], [0.50, 900.0]]
  bump_stop:
    gap: 0.015           # m of coilover compression from design before contact
    stiffness: 2.0e7     # N/m^2: 500 N at 5 mm into the stop (progressive elastomer, estimate)
    exponent: 2.0
  # m of coilover extension from design to top-out: just before the spring
  # unseats (free length - installed = 13.3 mm), so it stays seated at full droop.
  droop_travel: 0.012
rocker:
  mass: 0.25                   # kg, machined 7075 rocker (estimate)
  inertia_about_axis: 2.0e-4   # kg m^2, 0.25 kg at ~0.03 m radius of gyration
anti_roll_bar:
  enabled: true
  # Bar rate chosen for a total roll stiffness split about 4 points ahead of
  # the static weight split (47 % front), a common starting point for a
  # slightly understeering FS car (engineering estimate). The K&C rig measures
  # the front wheel-pair roll stiffness with and without this bar.
  rate: 150.0                  # N m/rad
unsprung:
  upright_mass: 3.0            # kg: upright, bearings, caliper, half the links (estimate)
  upright_inertia: [0.020, 0.020, 0.015]   # kg m^2 (estimate)
  wheel_mass: 5.0              # kg: 10" tire 3.5, carbon rim 1.0, hub and disc 0.5 (estimate)
  wheel_inertia: [0.12, 0.21, 0.12]        # kg m^2; spin: tire as a ring at ~0.235 m
tire_file: tires/fst05e_10in.tir
