"""The electric powertrain as a Drake system: two rear motors, each with its own gearbox.

The physics is in plain functions (torque envelope, power cap, torque split,
reference yaw rate, traction control law) that are testable without Drake;
:class:`PowertrainSystem` wires them into a discrete controller that reads the
plant state and the driver's pedals and writes the torque *at each rear wheel*
for the plant's actuation port.

Conventions (see ``fst_drake.plant.layout``): wheel spin positive = forward,
motor speed = wheel speed x gear ratio, positive torque drives forward.
Power flows motor -> wheel when motor torque and speed have the same sign
(motoring); then the wheel gets ``T_motor * ratio * eta_gear``. When the wheel
drives the motor (regeneration) the wheel must supply the gearbox loss too:
``T_wheel = T_motor * ratio / eta_gear``. Electrical power is
``T w / eta_motor`` when motoring and ``T w * eta_motor`` when generating, so the
accumulator always sees at least the mechanical power.

The rotor's inertia is not in this system: put ``rotor_inertia`` and
``gear_ratio`` on the wheel joint actuators (``JointActuator.
set_default_rotor_inertia`` / ``set_default_gear_ratio``) so SAP adds the
reflected inertia ``rotor_inertia * ratio^2`` implicitly. The actuation input
of a Drake joint actuator is the joint torque itself (the gear ratio only
scales the reflected inertia), which is why ``wheel_torques`` is the torque at
the wheel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from fst_drake.forces.motor_efficiency import EfficiencyMap, apply_power_cap_mapped, electrical_power_mapped
from fst_drake.plant.chassis_state import ChassisIndex, read_chassis
from fst_drake.plant.layout import REAR_CORNERS, CarLayout
from fst_drake.vehicle.powertrain_def import RPM_TO_RADPS, MotorDef, PowertrainDef

if TYPE_CHECKING:
    from fst_drake.plant.builder import CarModel

# ---------------------------------------------------------------------------
# Pure physics.


def motor_torque_limit(speed_radps: float, motor: MotorDef) -> float:
    """Largest torque magnitude (N m) the motor can give at this shaft speed.

    Peak torque up to base speed, constant power above it, faded linearly to
    zero over ``speed_limit_fade_rpm`` below ``max_speed_rpm`` (a hard cut
    would switch on and off every step at top speed). Symmetric in speed sign
    and used for both motoring and generating.
    """
    w = abs(speed_radps)
    w_max = motor.max_speed_rpm * RPM_TO_RADPS
    if w >= w_max:
        return 0.0
    t = motor.peak_torque_Nm
    if w > 0.0:
        t = min(t, motor.peak_power_W / w)
    fade = (w_max - w) / (motor.speed_limit_fade_rpm * RPM_TO_RADPS)
    return t * fade if fade < 1.0 else t


def throttle_fraction(throttle: float, pedal: np.ndarray, fraction: np.ndarray) -> float:
    """Fraction (0..1) of the available torque requested at this pedal travel (0..1)."""
    return float(np.interp(min(1.0, max(0.0, throttle)), pedal, fraction))


def electrical_power(torque_Nm: float, speed_radps: float, efficiency: float | EfficiencyMap) -> float:
    """Power drawn from the accumulator (W) by one motor; negative when regenerating.

    ``efficiency`` is a constant or an :class:`~fst_drake.forces.motor_efficiency.EfficiencyMap`.
    """
    if callable(efficiency):
        return electrical_power_mapped(torque_Nm, speed_radps, efficiency)
    p = torque_Nm * speed_radps
    return p / efficiency if p >= 0.0 else p * efficiency


def apply_power_cap(t_left: float, t_right: float, w_left: float, w_right: float,
                    efficiency: float | EfficiencyMap, limit_W: float,
                    regen_limit_W: float) -> tuple[float, float, float, float]:
    """Scale motor torques so that both motors together respect the accumulator limits.

    Returns ``(t_left, t_right, battery_power_W, scale)``. Motoring torques are
    scaled by one common factor so the drawn power is exactly ``limit_W``
    (which keeps a torque-vectoring split's proportions); power fed back by a
    generating motor counts against the draw. Regeneration is likewise scaled
    to ``regen_limit_W``. ``scale`` is the factor applied to motoring torques.
    An efficiency map (not proportional) is handed to :func:`apply_power_cap_mapped`.
    """
    if callable(efficiency):
        return apply_power_cap_mapped(t_left, t_right, w_left, w_right, efficiency, limit_W, regen_limit_W)
    p_l = electrical_power(t_left, w_left, efficiency)
    p_r = electrical_power(t_right, w_right, efficiency)
    p_draw = max(p_l, 0.0) + max(p_r, 0.0)
    p_feed = min(p_l, 0.0) + min(p_r, 0.0)  # <= 0
    scale = 1.0
    if p_draw + p_feed > limit_W and p_draw > 0.0:
        scale = max(0.0, (limit_W - p_feed) / p_draw)
        if p_l > 0.0:
            t_left *= scale
            p_l *= scale
        if p_r > 0.0:
            t_right *= scale
            p_r *= scale
    if p_draw * scale + p_feed < -regen_limit_W and p_feed < 0.0:
        s_regen = max(0.0, (regen_limit_W + p_draw * scale) / -p_feed)
        if p_l < 0.0:
            t_left *= s_regen
            p_l *= s_regen
        if p_r < 0.0:
            t_right *= s_regen
            p_r *= s_regen
    return t_left, t_right, p_l + p_r, scale


def wheel_torque(motor_torque_Nm: float, motor_speed_radps: float, ratio: float, efficiency: float) -> float:
    """Torque at the wheel from the motor torque, through the gearbox, with its loss.

    Motoring (torque and speed of one sign, or standstill): ``T ratio eta``.
    Generating: ``T ratio / eta`` (the wheel supplies the loss).
    """
    if motor_torque_Nm * motor_speed_radps >= 0.0:
        return motor_torque_Nm * ratio * efficiency
    return motor_torque_Nm * ratio / efficiency


def split_torque(mean_Nm: float, diff_Nm: float, max_left: float, max_right: float,
                 min_torque: float = 0.0) -> tuple[float, float]:
    """Motor torques (left, right) for a mean torque and a right-minus-left difference.

    Torque is *moved* between the sides, never added: the difference is cut to
    what the mean can give up (``|diff| <= 2 (mean - min_torque)``). If one side
    would exceed its envelope both sides are shifted down together, keeping
    the difference (the yaw moment has priority over the total), then each
    side is clipped to ``[min_torque, max]``.
    """
    room = max(0.0, mean_Nm - min_torque)
    diff = max(-2.0 * room, min(2.0 * room, diff_Nm))
    t_l = mean_Nm - 0.5 * diff
    t_r = mean_Nm + 0.5 * diff
    if t_r > max_right:
        shift = t_r - max_right
        t_r -= shift
        t_l -= shift
    if t_l > max_left:
        shift = t_l - max_left
        t_l -= shift
        t_r -= shift
    t_l = max(min_torque, min(max_left, t_l))
    t_r = max(min_torque, min(max_right, t_r))
    return t_l, t_r


def reference_yaw_rate(speed_mps: float, road_steer_rad: float, wheelbase_m: float,
                       understeer_gradient: float, max_lateral_accel_mps2: float) -> float:
    """Steady-state bicycle-model yaw rate (rad/s) for a target understeer gradient.

    ``r = v delta / (L + K v^2)`` with K in rad/(m/s^2), capped at the yaw rate
    of the largest lateral acceleration the tires can give, ``a_max / v``.
    """
    v = speed_mps
    denom = wheelbase_m + understeer_gradient * v * v
    r = v * road_steer_rad / denom if denom > 1e-6 else 0.0
    r_max = max_lateral_accel_mps2 / max(abs(v), 1e-3)
    return max(-r_max, min(r_max, r))


def target_wheel_speed(vehicle_speed_mps: float, target_slip: float, floor_mps: float, radius_m: float) -> float:
    """Wheel spin rate (rad/s) at the target slip ratio.

    Slip ratio kappa = (w r - v) / max(|v|, floor): the floor makes the launch
    well defined (at standstill the target is a slip *speed* of
    ``target_slip * floor``).
    """
    v = vehicle_speed_mps
    return (v + target_slip * max(abs(v), floor_mps)) / radius_m


# ---------------------------------------------------------------------------
# The Drake system.


@dataclass
class DriveGeometry:
    """Car geometry the powertrain controller needs (from the car and tire files)."""

    wheel_radius_m: float  # loaded radius used for slip (traction control)
    wheelbase_m: float  # for the torque vectoring's bicycle-model reference
    rear_track_m: float  # converts a yaw moment into a left/right torque difference
    steering_ratio: float  # steering-wheel angle / road-wheel angle

    def __post_init__(self) -> None:
        for name in ("wheel_radius_m", "wheelbase_m", "rear_track_m", "steering_ratio"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"DriveGeometry.{name} must be positive, got {getattr(self, name)!r}")


# The ``channels`` output: motor shaft speed and torque; electrical power drawn
# from the accumulator by both inverters (negative = regenerating); the torque
# each motor puts on its wheel (= the ``wheel_torques`` output); the power
# cap's scale on motoring torque (1 = not limiting); torque vectoring's target
# yaw rate and yaw moment (0 when off); each driven wheel's slip ratio as the
# traction control sees it.
CHANNELS = (
    "rl_motor_speed_rpm", "rr_motor_speed_rpm",
    "rl_motor_torque_Nm", "rr_motor_torque_Nm",
    "battery_power_W",
    "rl_drive_torque_Nm", "rr_drive_torque_Nm",
    "power_limit_factor_frac",
    "tv_yaw_rate_target_radps", "tv_yaw_moment_Nm",
    "rl_slip_ratio_nd", "rr_slip_ratio_nd",
)
# Discrete state: [wheel torque rl, rr] + channels + [tv integral, tc integral rl, rr].
_N_OUT = 2
_N_CH = len(CHANNELS)
_I_TV = _N_OUT + _N_CH
_I_TC = _I_TV + 1
_N_STATE = _I_TC + 2


class PowertrainSystem(LeafSystem):
    """Two rear motors with gearboxes, power cap, torque split, TC and regen.

    Input ports:
      - ``plant_state``: the plant's full state x (``plant.get_state_output_port()``).
      - ``throttle``: pedal travel, 1-vector, 0..1 (the driver's ``throttle``).
      - ``brake_pedal_N``: pedal force, 1-vector, N (only used by regen).
      - ``steering_wheel_rad``: 1-vector, rad (only used by torque vectoring).
      - ``battery_limits_W``: optional 2-vector [discharge, charge] power the
        battery can give and take now at its terminals, W (>= 0); the power cap
        uses the smaller of these and the accumulator's limits. Left
        unconnected, only the accumulator's limits apply.
    Output ports:
      - ``wheel_torques``: [rear-left, rear-right] torque at the wheel, N m, for
        the plant's actuation input through actuators on the rear wheel spin
        joints (in that actuator order).
      - ``channels``: see :meth:`channel_names`.

    It is a discrete controller (an ECU): every ``control_period_s`` it reads
    its inputs and stores the new torques in its state, so the outputs lag the
    plant by one control period (as an inverter's torque command does) and
    cost one array copy to read. Use the plant's time step as the period.
    """

    def __init__(self, layout: CarLayout, powertrain: PowertrainDef, geometry: DriveGeometry,
                 control_period_s: float = 1e-3):
        super().__init__()
        self._pt = powertrain
        self._geo = geometry
        self._dt = float(control_period_s)
        self._chassis = ChassisIndex.from_layout(layout)
        self._iv = (layout.wheel_spin_v["rl"], layout.wheel_spin_v["rr"])
        tm = np.asarray(powertrain.throttle_map, dtype=float)
        self._map_x, self._map_y = tm[:, 0].copy(), tm[:, 1].copy()
        em = powertrain.motor.efficiency_map
        self._eta = powertrain.motor.efficiency if em is None else EfficiencyMap(em)

        self._x_port = self.DeclareVectorInputPort("plant_state", layout.nq + layout.nv)
        self._thr_port = self.DeclareVectorInputPort("throttle", 1)
        self._brk_port = self.DeclareVectorInputPort("brake_pedal_N", 1)
        self._sw_port = self.DeclareVectorInputPort("steering_wheel_rad", 1)
        self._lim_port = self.DeclareVectorInputPort("battery_limits_W", 2)
        self.DeclareDiscreteState(_N_STATE)
        self.DeclareVectorOutputPort("wheel_torques", 2, self._calc_torques,
                                     prerequisites_of_calc={self.xd_ticket()})
        self.DeclareVectorOutputPort("channels", _N_CH, self._calc_channels,
                                     prerequisites_of_calc={self.xd_ticket()})
        self.DeclarePeriodicDiscreteUpdateEvent(self._dt, 0.0, self._update)
        # Outputs at t = 0 must already be the controller's answer for the
        # initial state, not zeros.
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)

    # -- public facts for the plant builder ---------------------------------

    @property
    def rotor_inertia(self) -> float:
        """Motor rotor inertia, kg m^2, for ``JointActuator.set_default_rotor_inertia``."""
        return self._pt.motor.rotor_inertia_kgm2

    @property
    def gear_ratio(self) -> float:
        """Gear ratio (motor / wheel speed) for ``JointActuator.set_default_gear_ratio``."""
        return self._pt.gearbox.ratio

    @staticmethod
    def channel_names() -> list[str]:
        """Names of the ``channels`` output entries, ``{name}_{unit}``."""
        return list(CHANNELS)

    # -- events and outputs --------------------------------------------------

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        self._step(context, discrete_state, integrate=False)

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        self._step(context, discrete_state, integrate=True)

    def _calc_torques(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state_vector().value()[:_N_OUT])

    def _calc_channels(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state_vector().value()[_N_OUT:_N_OUT + _N_CH])

    def _step(self, context: Context, discrete_state: DiscreteValues, integrate: bool) -> None:
        old = context.get_discrete_state_vector().value()
        x = self._x_port.Eval(context)
        throttle = float(self._thr_port.Eval(context)[0])
        brake_N = float(self._brk_port.Eval(context)[0])
        limits = self._lim_port.Eval(context) if self._lim_port.HasValue(context) else None
        out, tv_int, tc_int = self.compute(x, throttle, brake_N, float(self._sw_port.Eval(context)[0]),
                                           float(old[_I_TV]), (float(old[_I_TC]), float(old[_I_TC + 1])),
                                           self._dt if integrate else 0.0, power_limits_W=limits)
        new = discrete_state.get_mutable_vector().get_mutable_value()
        new[:_N_OUT + _N_CH] = out
        new[_I_TV] = tv_int
        new[_I_TC] = tc_int[0]
        new[_I_TC + 1] = tc_int[1]

    def compute(self, x: np.ndarray, throttle: float, brake_N: float, steering_wheel_rad: float,
                tv_integral: float, tc_integral: tuple[float, float],
                dt: float, power_limits_W: tuple[float, float] | np.ndarray | None = None,
                ) -> tuple[list[float], float, tuple[float, float]]:
        """One controller step (no Drake): returns (outputs + channels, new integrals).

        ``dt`` is the time the integrators advance (0 at initialisation);
        ``power_limits_W`` the battery's (discharge, charge) limits, if any.
        """
        pt, geo = self._pt, self._geo
        motor, gb = pt.motor, pt.gearbox
        n, eta_g = gb.ratio, gb.efficiency
        ch = read_chassis(x, self._chassis)
        v = ch.forward_speed
        yaw = ch.yaw_rate
        w_wheel = (float(x[self._iv[0]]), float(x[self._iv[1]]))
        w_mot = (w_wheel[0] * n, w_wheel[1] * n)
        t_max = (motor_torque_limit(w_mot[0], motor), motor_torque_limit(w_mot[1], motor))

        # Driver request: a fraction of what the slower-limited motor can give,
        # so an equal split is equal torque (an open electronic differential).
        frac = throttle_fraction(throttle, self._map_x, self._map_y)
        mean = frac * min(t_max)

        # Torque vectoring: yaw moment from a PI on the yaw-rate error.
        r_ref, m_yaw = 0.0, 0.0
        diff = 0.0
        if pt.torque_split == "torque_vectoring":
            tv = pt.torque_vectoring
            if abs(v) >= tv.min_speed_mps and mean > 0.0:
                r_ref = reference_yaw_rate(v, steering_wheel_rad / geo.steering_ratio, geo.wheelbase_m,
                                           tv.target_understeer_gradient_rad_per_mps2,
                                           tv.max_lateral_accel_mps2)
                err = r_ref - yaw
                tv_integral += err * dt
                if tv.ki_yaw_moment_Nm_per_rad > 0.0:
                    # Anti-windup: the integral alone may not exceed the moment cap.
                    lim = tv.max_yaw_moment_Nm / tv.ki_yaw_moment_Nm_per_rad
                    tv_integral = max(-lim, min(lim, tv_integral))
                m_yaw = tv.kp_yaw_moment_Nm_per_radps * err + tv.ki_yaw_moment_Nm_per_rad * tv_integral
                m_yaw = max(-tv.max_yaw_moment_Nm, min(tv.max_yaw_moment_Nm, m_yaw))
                # Mz = (Fx_right - Fx_left) * track / 2, Fx = T_wheel / r.
                diff = m_yaw * 2.0 * geo.wheel_radius_m / geo.rear_track_m / (n * eta_g)
            else:
                tv_integral = 0.0
        t_l, t_r = split_torque(mean, diff, t_max[0], t_max[1])

        # Traction control: cut each wheel's torque while it spins above the
        # slip target; the integral only ever cuts (clamped at >= 0).
        slip = [0.0, 0.0]
        tc_new = list(tc_integral)
        tc = pt.traction_control
        half_track = 0.5 * geo.rear_track_m
        for i, y_side in enumerate((half_track, -half_track)):
            v_wheel = v - yaw * y_side  # wheel-centre speed along x: v + (w x p)_x
            slip[i] = (w_wheel[i] * geo.wheel_radius_m - v_wheel) / max(abs(v_wheel), tc.slip_speed_floor_mps)
            if not tc.enabled:
                continue
            err = w_wheel[i] - target_wheel_speed(v_wheel, tc.target_slip_ratio, tc.slip_speed_floor_mps,
                                                  geo.wheel_radius_m)
            tc_new[i] = max(0.0, tc_new[i] + err * dt)
            if tc.ki_Nm_per_rad > 0.0:
                tc_new[i] = min(tc_new[i], motor.peak_torque_Nm * n / tc.ki_Nm_per_rad)
            cut_wheel = max(0.0, tc.kp_Nm_per_radps * err + tc.ki_Nm_per_rad * tc_new[i])
            cut_motor = cut_wheel / (n * eta_g)
            if i == 0:
                t_l = max(0.0, t_l - cut_motor)
            else:
                t_r = max(0.0, t_r - cut_motor)

        # Regeneration on the brake pedal overrides the throttle (as the FS
        # brake/throttle plausibility rule would cut drive anyway).
        rg = pt.regen
        if rg.enabled and brake_N > 0.0:
            fade = min(1.0, max(0.0, abs(v) / rg.min_speed_mps - 1.0))
            req = rg.max_motor_torque_Nm * min(1.0, brake_N / rg.pedal_force_for_max_N) * fade
            # Generator torque opposes the rotation of each motor.
            t_l = -math.copysign(min(req, t_max[0]), w_mot[0]) if w_mot[0] != 0.0 else 0.0
            t_r = -math.copysign(min(req, t_max[1]), w_mot[1]) if w_mot[1] != 0.0 else 0.0

        acc = pt.accumulator
        limit_W, regen_limit_W = acc.power_limit_W, acc.regen_power_limit_W
        if power_limits_W is not None:  # what the battery can give and take at its state of charge
            limit_W = min(limit_W, float(power_limits_W[0]))
            regen_limit_W = min(regen_limit_W, float(power_limits_W[1]))
        t_l, t_r, p_batt, scale = apply_power_cap(t_l, t_r, w_mot[0], w_mot[1], self._eta,
                                                  limit_W, regen_limit_W)
        tw_l = wheel_torque(t_l, w_mot[0], n, eta_g)
        tw_r = wheel_torque(t_r, w_mot[1], n, eta_g)
        to_rpm = 1.0 / RPM_TO_RADPS
        out = [tw_l, tw_r,
               w_mot[0] * to_rpm, w_mot[1] * to_rpm, t_l, t_r, p_batt, tw_l, tw_r, scale,
               r_ref, m_yaw, slip[0], slip[1]]
        return out, tv_integral, (tc_new[0], tc_new[1])


def make_powertrain_system(car: "CarModel") -> "PowertrainSystem | None":
    """The car's powertrain from ``car.vehicle.powertrain`` (None if the car has none).

    Also puts the motors' rotor inertia and gear ratio on the rear wheel
    actuators (``{corner}_motor`` in the car's model instance) as their
    defaults, so every context made afterwards has the reflected inertia.
    Geometry: wheel radius = the rear wheel centre's design height (the
    loaded radius), wheelbase and rear track from the wheel centres, and the
    overall steering ratio estimated from the steering geometry.
    """
    v = car.vehicle
    if v.powertrain is None:
        return None
    # The estimate lives with the events for now; imported here, late, so the
    # force package does not depend on the events package at import time.
    from fst_drake.plant.geometry import steering_ratio_estimate

    front, rear = v.front.hardpoints.wheel_center, v.rear.hardpoints.wheel_center
    geometry = DriveGeometry(wheel_radius_m=float(rear[2]), wheelbase_m=float(front[0] - rear[0]),
                             rear_track_m=2.0 * abs(float(rear[1])), steering_ratio=steering_ratio_estimate(v))
    system = PowertrainSystem(car.layout, v.powertrain, geometry, car.time_step)
    system.set_name("powertrain")
    for c in REAR_CORNERS:
        actuator = car.plant.GetJointActuatorByName(f"{c}_motor", car.car_instance)
        actuator.set_default_rotor_inertia(system.rotor_inertia)
        actuator.set_default_gear_ratio(system.gear_ratio)
    return system
