# FST 05e powertrain: one motor with its own single-ratio gearbox per rear wheel.
#
# REPRESENTATIVE, NOT MEASURED. No FST 05e powertrain parameter is public. What is
# public is the layout (two rear motors, each with its own single-ratio gearbox, an
# electronic differential). The numbers below are a representative car of that
# kind; every number says where it comes from so a team can replace it.
#
# Main public source: dstrassera/OpenLapSim BR23E.json (a rear-drive electric FS car
# with ONE motor): about 225-230 N m up to 5000 rpm falling to 175 N m at 6500 rpm,
# ratio 3.9, efficiency 0.95. The FST 05e has TWO motors doing that one motor's
# job, so each motor here gets half its torque and power on the same speed range
# and the same ratio: the total torque at the rear wheels is the same.
# Units: SI, except motor speeds in rpm as on motor data sheets.

motor:
  # Half of BR23E's 230 N m (two motors share the work of its one).
  peak_torque_Nm: 115.0
  # BR23E's curve is flat to 5000 rpm.
  base_speed_rpm: 5000.0
  # = 115 N m x 5000 rpm x 2 pi / 60 = 60.2 kW: half of BR23E's ~120 kW corner
  # power. BR23E's 175 N m at 6500 rpm (= 119 kW) shows the curve is constant
  # power above base speed, which is the shape used here.
  peak_power_W: 60200.0
  # BR23E's curve ends at 6500 rpm: 6500 rpm / 3.9 on this car's 0.255 m loaded
  # radius (suspension_rear.yaml wheel centre height) = 44.5 m/s top speed.
  max_speed_rpm: 6500.0
  # Engineering choice: the torque fades to zero over the last 200 rpm (3 %) so
  # the top-speed limit is smooth (a hard cut would toggle every step).
  speed_limit_fade_rpm: 200.0
  # Engineering estimate: a ~15 kg inboard radial motor has a rotor of ~4 kg and
  # ~50 mm radius; as a solid cylinder 0.5 x 4 x 0.05^2 = 0.005 kg m^2.
  # Reflected to the wheel: 0.005 x 3.9^2 = 0.076 kg m^2 per rear wheel.
  rotor_inertia_kgm2: 0.005
  # Engineering estimate: permanent-magnet motor ~95 % x inverter ~97 % = 0.92.
  # Constant over torque and speed: no FST 05e map is public. A measured map
  # goes in an optional `efficiency_map` (torque_Nm, speed_rpm, efficiency
  # rows; see fst_drake/vehicle/motor_map_def.py) and replaces this number.
  efficiency: 0.92

gearbox:
  # BR23E ratio (OpenLapSim).
  ratio: 3.9
  # BR23E's 0.95 (a whole-driveline figure there: gears, bearings, joints).
  efficiency: 0.95

accumulator:
  # FS electric rules: 80 kW drawn from the accumulator (85 kW in 2013; see
  # shared notes fs-events.md). Set 85000 for a 2013 event.
  power_limit_W: 80000.0
  # Engineering estimate: ~6 kWh of high-power cells charged at ~3C gives ~20 kW.
  regen_power_limit_W: 20000.0
  # The cells. REPRESENTATIVE, NOT THE FST 05e's: a typical FS accumulator of
  # about 6.8 kWh (FS electric cars carry ~5-8 kWh for the 22 km endurance),
  # built from high-power 18650 cells of the 2.5-2.6 Ah class (the class of
  # e.g. Sony/Murata VTC5A: 2.6 Ah, 35 A continuous on its data sheet).
  # Both power limits above are at these terminals (the FS energy meter's
  # place); the limits below cut them further as the state of charge moves.
  battery:
    # 140 in series: 140 x 4.2 V = 588 V at full charge, under the FS 600 V
    # limit; as 10 segments of 14s (58.8 V, ~2.4 MJ each: under the rules'
    # 120 V / 6 MJ per segment).
    cells_in_series: 140
    # 5 in parallel: 13 Ah; 80 kW at ~500 V is 160 A, 32 A a cell (under 35 A).
    # Energy: 13 Ah x 140 x ~3.72 V mean OCV = 6.8 kWh.
    cells_in_parallel: 5
    cell_capacity_Ah: 2.6
    # Engineering estimate: cells of this class have ~13 mOhm AC impedance
    # (1 kHz) on their data sheets; the 1-10 s DC pulse resistance that sets
    # the voltage sag is typically 1.3-1.5x that: 18 mOhm. Pack: 140 x 18 / 5
    # = 0.50 Ohm.
    cell_resistance_ohm: 0.018
    # Engineering estimate: 140 welded cell-to-busbar joints at ~0.1 mOhm
    # (14 mOhm), two contactors, the fuse, HV connectors and cables (~15 mOhm).
    interconnect_resistance_ohm: 0.03
    # [state of charge, cell open-circuit voltage V]: the usual shape of an
    # NMC/NCA cell's rested OCV (steep below 10 %, a gentle slope through the
    # middle, 4.18 V full). Engineering estimate; measure your cells (pulse
    # test with rests) and replace.
    cell_ocv_V:
      - [0.00, 3.00]
      - [0.05, 3.30]
      - [0.10, 3.45]
      - [0.20, 3.56]
      - [0.30, 3.63]
      - [0.40, 3.69]
      - [0.50, 3.75]
      - [0.60, 3.83]
      - [0.70, 3.92]
      - [0.80, 4.00]
      - [0.90, 4.08]
      - [1.00, 4.18]
    # Data-sheet discharge cut-off and charge voltage of Li-ion cells of this class.
    cell_min_voltage_V: 2.5
    cell_max_voltage_V: 4.2
    # Data-sheet continuous discharge of the class (35 A): 175 A for the pack.
    cell_max_discharge_current_A: 35.0
    # Engineering estimate: ~3C (8 A) charge pulses for regeneration, 40 A for
    # the pack (~23 kW, so regen_power_limit_W binds first). Near full charge
    # the 4.2 V limit allows much less.
    cell_max_charge_current_A: 8.0
    # Engineering assumption: charged full before an event.
    initial_soc: 1.0

# Pedal travel (0..1) -> fraction of the torque available at the current speed.
# Engineering choice: 5 % dead band at the top of the pedal against sensor noise,
# then linear to full torque.
throttle_map:
  - [0.0, 0.0]
  - [0.05, 0.0]
  - [1.0, 1.0]

# "equal" (an open electronic differential, both motors the same torque) or
# "torque_vectoring" (it only moves torque between the sides, never adds any,
# in the spirit of FSAE rules EV.3.1.3: control may only decrease the total
# driver-requested torque; traction control likewise only cuts). Equal is the default: the public description of the car
# says "electronic differential" and no more.
torque_split: equal

# Public: the FST 05e's two motors sit in the chassis and drive the rear wheels
# through driveshafts, so their reaction torque goes into the chassis.
motor_mount: chassis

torque_vectoring:
  # Target understeer gradient: engineering choice of ~0.5 deg/g, a slightly
  # understeering race-car target (0.5 x 0.01745 / 9.81 = 0.0009 rad/(m/s^2)).
  target_understeer_gradient_rad_per_mps2: 0.0009
  # Caps the reference yaw rate at a_max / v: ~1.5 g, a winged FS car's lateral
  # limit (fs-events.md: competitive skid-pad laps are ~1.4 g).
  max_lateral_accel_mps2: 15.0
  # Engineering estimate: a linear single-track car needs about
  # (C_f a^2 + C_r b^2) / v ~ 2800 N m of yaw moment per rad/s of yaw rate at
  # 15 m/s (axle cornering stiffness ~30-35 kN/rad, yaw inertia ~110 kg m^2 from
  # AMZ fssim). kp = 3000 then halves a yaw-rate error at once and ki = 15000
  # removes the rest in ~0.4 s without overshoot (tests/forces/
  # test_torque_vectoring.py). Tune on the car.
  kp_yaw_moment_Nm_per_radps: 3000.0
  ki_yaw_moment_Nm_per_rad: 15000.0
  # Engineering estimate: 800 N m of yaw moment = 2 x 800 x 0.255 / 1.2 = 340 N m
  # of left/right wheel-torque difference, ~40 % of the total peak wheel torque.
  max_yaw_moment_Nm: 800.0
  # Below walking-pace speeds the bicycle reference is meaningless.
  min_speed_mps: 3.0

traction_control:
  # Off by default; the acceleration scenario switches it on.
  enabled: false
  # Engineering estimate: FS slicks peak near a slip ratio of 0.10-0.15.
  target_slip_ratio: 0.12
  # Slip is referred to at least 3 m/s so the launch has a finite target
  # (0.12 x 3 m/s = 0.36 m/s of slip speed at standstill).
  slip_speed_floor_mps: 3.0
  # Engineering estimate: wheel 0.21 + reflected rotor 0.076 = 0.29 kg m^2; 30 N m
  # per rad/s gives a ~10 ms wheel-speed time constant, ten control steps.
  kp_Nm_per_radps: 30.0
  ki_Nm_per_rad: 600.0

regen:
  # Off by default (hydraulic brakes only).
  enabled: false
  # Engineering estimate: about half the peak torque, limited in practice by
  # accumulator.regen_power_limit_W.
  max_motor_torque_Nm: 60.0
  # Engineering estimate: full regen request at 400 N of pedal force (~0.75 g
  # of hydraulic braking with brakes.yaml), i.e. regen is blended in early.
  pedal_force_for_max_N: 400.0
  # 5 km/h = 1.39 m/s: FSAE rules EV.3.3.3 (2020s) forbid regeneration between
  # 0 and 5 km/h (the rule did not exist in 2013; kept as a safe default).
  # Regen fades in between 5 and 10 km/h.
  min_speed_mps: 1.39
