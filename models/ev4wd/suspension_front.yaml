# Front axle: LEFT corner in vehicle coordinates (ISO 8855, metres; origin on
# the ground under the front axle at design ride height). The right corner is
# the mirror image (y -> -y).
#
# ev4wd front: the FST 05e's representative pushrod geometry (models/fst05e),
# kept -- it is a 10-inch-wheel layout of the usual targets, and a hub motor
# with its planetary gear sits inside the rim on the spin axis without moving
# the ball joints -- with a heave (third) spring added between the two rockers
# and the hub motor's mass on the upright (powertrain.yaml). The FST 05e's
# targets, laid out by engineering judgement: front track 1.24 m (comparable cars 1.2-1.4 m), ball joints inside a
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
    # 61 N/mm (350 lb/in, a stock FS spring), as the FST 05e: it sets the roll
    # and single-wheel rate; the heave spring below adds heave stiffness only.
    rate: 61000.0
    # Installed length 0.1928 m plus the static compression that, with the
    # heave spring's preload, carries the front corner at design ride height
    # with the driver in (solved on the K&C rig's static pad loads; see README.md).
    free_length: 0.20145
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
  # m of coilover extension from design to top-out: just before the spring unseats
  # (free length - installed = 8.6 mm), so it stays seated at full droop.
  droop_travel: 0.0075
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
  # kg: a machined aluminium upright carrying the planetary gear's ring and the
  # wheel bearings, caliper, half the links (estimate; the hub motor itself is
  # powertrain.yaml's hub_motor_mass_kg, added on top).
  upright_mass: 2.5
  upright_inertia: [0.018, 0.018, 0.013]   # kg m^2 (estimate, a little below the FST 05e's 3 kg upright)
  # kg: 10" tire 3.5, carbon rim 0.9 (public: top teams' integral carbon rims
  # weigh about 1 kg) and the disc on the gear's output (estimate).
  wheel_mass: 4.5
  wheel_inertia: [0.11, 0.19, 0.11]        # kg m^2; spin: tire as a ring at ~0.235 m (as the FST 05e, 0.5 kg less)
tire_file: tires/ev4wd_10in.tir
rod: pushrod
# A heave (third) spring between the two front rockers: it acts on their common
# motion only (heave and pitch), so it holds the front ride height -- which the
# aero map is sensitive to -- against downforce without stiffening roll or a
# single wheel's bump (the usual reason top aero FS cars fit one; a design
# choice here, the rate an engineering estimate). Travel = motion_ratio x the
# mean of the two coilovers' compressions. 40 N/mm at the coilovers' installation
# ratio (0.74) adds 40 x 0.74^2 = 22 N/mm of axle heave rate to the coilovers'
# 2 x 34.7 = 69 N/mm (the K&C rig measures it: about +11 N/mm per wheel in
# parallel bump, nothing in roll), so 1.2 kN of front downforce at 35 m/s sinks
# the front 13 mm instead of 17 mm (tires in series included).
heave_spring:
  rate: 40000.0          # N/m at its own travel
  motion_ratio: 1.0      # a heave spring on a shuttle between the rockers' coilover ends
  # N: preloaded so it stays seated from 300 / 40 = 7.5 mm of heave-spring
  # extension (about 10 mm of front droop, as much as the coilovers' top-out
  # allows) upward; 300 N carried by it at rest instead of the coilovers (estimate).
  preload: 300.0
  # N s/m: a linear heave damper of about 0.3 of critical for the front axle's
  # heave mode with the spring (2 x 0.3 x sqrt(22 N/mm x 125 kg); estimate).
  damping: 1000.0
