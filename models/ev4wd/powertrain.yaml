# ev4wd powertrain: four hub motors, each with its own planetary gear, in the wheels.
#
# REPRESENTATIVE, NOT ANY TEAM'S CAR. The layout is the one most top electric FS
# cars of 2020-2025 share publicly: a small high-speed permanent-magnet motor in
# each 10-inch wheel, driving it through a two-stage planetary gear, with torque
# vectoring, traction control and regeneration on all four. The motor figures
# are those widely quoted for the AMK racing-kit hub motor many FS teams buy
# (DD5-14-10-POW class: about 21 N m peak, 20 000 rpm, 3.5-4 kg); check them
# against your motor's data sheet. Units: SI, except motor speeds in rpm.

motor:
  # The widely quoted peak torque of the AMK racing-kit hub motor class.
  peak_torque_Nm: 21.0
  # = peak_power_W / peak_torque_Nm: 35 kW / 21 N m = 1667 rad/s = 15 915 rpm.
  base_speed_rpm: 15915.0
  # About 35 kW peak per motor (the widely quoted figure of the class): four of
  # them (140 kW) are well over the 80 kW the accumulator may give, so the power
  # cap, not the motors, limits the car above ~50 km/h.
  peak_power_W: 35000.0
  # The class's 20 000 rpm: / 14.0 (gearbox) on the 0.255 m loaded radius = 38.2 m/s,
  # above the ~34 m/s this car reaches at the end of the 75 m acceleration.
  max_speed_rpm: 20000.0
  # Engineering choice: the torque fades to zero over the last 400 rpm (2 %).
  speed_limit_fade_rpm: 400.0
  # Engineering estimate: a ~0.8 kg rotor of ~35 mm radius, 0.5 x 0.8 x 0.035^2
  # = 5e-4 kg m^2; reflected to the wheel 5e-4 x 14^2 = 0.098 kg m^2 (the FST
  # 05e's inboard motor: 0.076).
  rotor_inertia_kgm2: 0.0005
  # Engineering estimate: motor ~95 % x inverter ~97 %, as the FST 05e.
  efficiency: 0.92

gearbox:
  # The planetary gear in the hub. Engineering choice: 12:1 (two-stage
  # planetaries of FS hub drives are about 11-16:1) puts the motors' 20 000 rpm at
  # 44.5 m/s and gives 21 x 12 x 0.96 = 242 N m per wheel, 4 x 242 / 0.255 =
  # 3.8 kN of tractive force at launch: 1.5 g for the 260 kg car, about what the
  # tires can take, so traction control trims the launch rather than the motors.
  ratio: 14.0
  # Engineering estimate: two planetary stages of ~98 % each.
  efficiency: 0.96

accumulator:
  # FS electric rules: 80 kW drawn from the accumulator (shared notes fs-events.md).
  power_limit_W: 80000.0
  # Engineering estimate: high-power cells charged at ~5C on a ~6.5 kWh pack:
  # about 35 kW fed back by the four inverters together.
  regen_power_limit_W: 35000.0

# Pedal travel (0..1) -> fraction of the torque available at the current speed;
# as the FST 05e (5 % dead band, then linear).
throttle_map:
  - [0.0, 0.0]
  - [0.05, 0.0]
  - [1.0, 1.0]

# Torque vectoring, as the top 4WD cars run it: the yaw-rate target of a
# slightly understeering bicycle model, the yaw moment shared by the axles in
# proportion to their torque (only moving torque between the sides, never
# adding any: FSAE rules EV.3.1.3's spirit).
torque_split: torque_vectoring

# Hub motors: the motor and its gear are on the upright (unsprung), the motor's
# reaction torque goes into the upright.
motor_mount: hub
driven_wheels: [fl, fr, rl, rr]
# Front/rear split in proportion to the axle loads the controller estimates
# (static weight split plus the longitudinal weight transfer).
axle_split: load
# kg per wheel: the motor's widely quoted ~3.6 kg plus ~1.0 kg for the
# planetary gear's carrier and planets (engineering estimate): 4.6 kg on each
# upright, the main reason a hub-motor car's unsprung mass (11.6 kg a corner
# here, against the FST 05e's 8.0) is higher.
hub_motor_mass_kg: 4.6
# kg m^2: the motor's stator and housing as a 4.6 kg cylinder of ~60 mm radius
# and ~70 mm length on the spin axis (y): Iyy = 0.5 m r^2 = 0.0083,
# Ixx = Izz = m (3 r^2 + l^2) / 12 = 0.0060 (engineering estimate).
hub_motor_inertia_kgm2: [0.0060, 0.0083, 0.0060]

torque_vectoring:
  # As the FST 05e: ~0.5 deg/g target understeer gradient.
  target_understeer_gradient_rad_per_mps2: 0.0009
  # Caps the reference yaw rate at a_max / v: ~1.75 g, about this car's skid pad
  # limit with its downforce (README.md).
  max_lateral_accel_mps2: 17.0
  # As the FST 05e (a yaw inertia of the same order; tests/forces/test_torque_vectoring.py).
  kp_yaw_moment_Nm_per_radps: 3000.0
  ki_yaw_moment_Nm_per_rad: 15000.0
  # Engineering estimate: four motors can move more torque; 1000 N m of yaw
  # moment needs 1000 x 2 x 0.255 / 1.2 = 425 N m of left/right wheel-torque
  # difference over both axles, under half the 1130 N m the four wheels can give.
  max_yaw_moment_Nm: 1000.0
  min_speed_mps: 3.0

traction_control:
  # Off by default; the acceleration scenario switches it on.
  enabled: false
  # As the FST 05e: FS slicks peak near a slip ratio of 0.10-0.15.
  target_slip_ratio: 0.12
  slip_speed_floor_mps: 3.0
  # Engineering estimate: wheel 0.19 + reflected rotor 0.098 = 0.29 kg m^2; 30 N m
  # per rad/s gives a ~10 ms wheel-speed time constant, as the FST 05e's.
  kp_Nm_per_radps: 30.0
  ki_Nm_per_rad: 600.0

regen:
  # On: top 4WD cars recover energy on all four wheels.
  enabled: true
  # Engineering estimate: the motor's full torque as a generator; in practice
  # accumulator.regen_power_limit_W limits it above ~30 km/h.
  max_motor_torque_Nm: 21.0
  # As the FST 05e: the full regen request at 400 N of pedal force.
  pedal_force_for_max_N: 400.0
  # FSAE rules EV.3.3.3: no regeneration below 5 km/h = 1.39 m/s.
  min_speed_mps: 1.39
