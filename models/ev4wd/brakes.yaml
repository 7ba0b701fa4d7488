# ev4wd hydraulic brakes: pedal -> balance bar -> two master cylinders -> calipers.
#
# The FST 05e's hydraulics (models/fst05e/brakes.yaml, the published PoliTo 2018
# FS car's sizes, see shared reference public-fs-car-data.md), kept: a 10-inch
# wheel leaves the same room for discs and calipers, and the lighter ev4wd
# (260 kg with driver against 295 kg) needs less pedal force for the same
# deceleration. Its four motors also regenerate (powertrain.yaml, regen), on
# top of these hydraulics. Units: SI (metres, not millimetres).
#
# From the FST 05e's hand calculation: 70.7 % of the brake torque on the front
# axle, the ideal split at about 1.6 g for a car of ~48 % static front weight and
# CG height / wheelbase ~0.16 (0.48 + 0.16 x 1.4 = 0.70 at 1.4 g): the rear
# does not lock first below that.

# PoliTo 2018 car.
pedal_ratio: 3.03
# Front share of the balance-bar force. Engineering choice inside PoliTo's
# 45-65 % range: with the bores and calipers below it puts 70.7 % of the brake
# torque on the front axle, the ideal split at about 1.6 g for this car (~44 %
# static front weight, CG height / wheelbase ~0.16 from chassis.yaml and the
# suspension files: 0.44 + 0.16 x 1.6 = 0.70), so the rear does not lock first
# below that. Re-tune with the car's measured mass data.
balance_front: 0.60

front:
  # PoliTo 2018: 19 mm front master cylinder (3/4 in).
  master_cylinder_bore_m: 0.019
  # PoliTo 2018: 24 mm pistons, 4 per front caliper, opposed: 2 push each pad.
  piston_diameter_m: 0.024
  pistons_per_side: 2
  # Engineering estimate: race pads on cast-iron/steel discs, mu ~0.4-0.5 warm.
  pad_friction: 0.45
  # PoliTo 2018: 94 mm effective radius (218 mm disc).
  effective_radius_m: 0.094

rear:
  # PoliTo 2018: 16 mm rear master cylinder (5/8 in).
  master_cylinder_bore_m: 0.016
  # PoliTo 2018: 24 mm pistons, 2 per rear caliper, opposed: 1 pushes each pad.
  piston_diameter_m: 0.024
  pistons_per_side: 1
  # Same pad compound as the front (estimate).
  pad_friction: 0.45
  # PoliTo 2018: 83 mm effective radius (190 mm disc).
  effective_radius_m: 0.083

# Stick-slip friction model (numerical, not hardware): k dt^2 / I and c dt / I of
# the spring-damper that holds a stopped wheel (see fst_drake/forces/brakes.py).
# 0.25 and 0.8 give a lone stuck wheel real discrete poles 0.64 and 0.31 (it
# settles in a few steps) and stay stable for a wheel down to 46 % of the inertia
# given to the BrakeSystem (explicit limits: b < 2, a + 2 b < 4). With
# I = 0.3 kg m^2 at 1 ms: k = 75 000 N m/rad (16 N m of slope-holding torque
# deflects 0.2 mrad), c = 240 N m s/rad. Coupled to the car's mass through the
# tires the same spring rocks the stopped car at ~22 Hz, dying out in ~0.3 s.
stick_stiffness_number: 0.25
stick_damping_number: 0.8
