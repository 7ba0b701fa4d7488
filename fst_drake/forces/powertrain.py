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

from fst_drake.constants import G
from fst_drake.forces.motor_efficiency import EfficiencyMap, apply_power_cap_mapped_n, electrical_power_mapped
from fst_drake.plant.chassis_state import ChassisIndex, read_chassis
from fst_drake.plant.layout import CarLayout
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


def apply_power_cap(
    t_left: float,
    t_right: float,
    w_left: float,
    w_right: float,
    efficiency: float | EfficiencyMap,
    limit_W: float,
    regen_limit_W: float,
) -> tuple[float, float, float, float]:
    """Scale motor torques so that both motors together respect the accumulator limits.

    Returns ``(t_left, t_right, battery_power_W, scale)``; see :func:`apply_power_cap_n`.
    """
    (t_left, t_right), p, scale = apply_power_cap_n(
        [t_left, t_right], [w_left, w_right], efficiency, limit_W, regen_limit_W
    )
    return t_left, t_right, p, scale


def apply_power_cap_n(
    torques: list[float], speeds: list[float], efficiency: float | EfficiencyMap, limit_W: float, regen_limit_W: float
) -> tuple[list[float], float, float]:
    """Scale the motor torques of any number of motors to the accumulator limits.

    Returns ``(torques, battery_power_W, scale)``. Motoring torques are
    scaled by one common factor so the drawn power is exactly ``limit_W``
    (which keeps a torque-vectoring or front/rear split's proportions); power
    fed back by a generating motor counts against the draw. Regeneration is
    likewise scaled to ``regen_limit_W``. ``scale`` is the factor applied to
    motoring torques. An efficiency map (not proportional) is handed to
    :func:`~fst_drake.forces.motor_efficiency.apply_power_cap_mapped_n`.
    """
    if callable(efficiency):
        return apply_power_cap_mapped_n(torques, speeds, efficiency, limit_W, regen_limit_W)
    t = list(torques)
    p = [electrical_power(ti, wi, efficiency) for ti, wi in zip(t, speeds)]
    p_draw = sum(max(pi, 0.0) for pi in p)
    p_feed = sum(min(pi, 0.0) for pi in p)  # <= 0
    scale = 1.0
    if p_draw + p_feed > limit_W and p_draw > 0.0:
        scale = max(0.0, (limit_W - p_feed) / p_draw)
        for i, pi in enumerate(p):
            if pi > 0.0:
                t[i] *= scale
                p[i] *= scale
    if p_draw * scale + p_feed < -regen_limit_W and p_feed < 0.0:
        s_regen = max(0.0, (regen_limit_W + p_draw * scale) / -p_feed)
        for i, pi in enumerate(p):
            if pi < 0.0:
                t[i] *= s_regen
                p[i] *= s_regen
    return t, sum(p), scale


def wheel_torque(motor_torque_Nm: float, motor_speed_radps: float, ratio: float, efficiency: float) -> float:
    """Torque at the wheel from the motor torque, through the gearbox, with its loss.

    Motoring (torque and speed of one sign, or standstill): ``T ratio eta``.
    Generating: ``T ratio / eta`` (the wheel supplies the loss).
    """
    if motor_torque_Nm * motor_speed_radps >= 0.0:
        return motor_torque_Nm * ratio * efficiency
    return motor_torque_Nm * ratio / efficiency


def split_torque(
    mean_Nm: float, diff_Nm: float, max_left: float, max_right: float, min_torque: float = 0.0
) -> tuple[float, float]:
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


def reference_yaw_rate(
    speed_mps: float,
    road_steer_rad: float,
    wheelbase_m: float,
    understeer_gradient: float,
    max_lateral_accel_mps2: float,
) -> float:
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
    front_track_m: float = 0.0  # 0: the rear track (only used when the front wheels are driven)
    # The axle-load estimate of a four-wheel-drive car's front/rear split:
    # static front share of the weight, CG height (m) and front axle x (m,
    # vehicle coordinates, for the steered front wheels' speed).
    static_front_share: float = 0.5
    cg_height_m: float = 0.0
    front_axle_x_m: float = 0.0

    def __post_init__(self) -> None:
        for name in ("wheel_radius_m", "wheelbase_m", "rear_track_m", "steering_ratio"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"DriveGeometry.{name} must be positive, got {getattr(self, name)!r}")
        if not self.front_track_m > 0.0:
            self.front_track_m = self.rear_track_m


# The ``channels`` output, per driven wheel in corner order (see
# :func:`channel_names_for`; for the rear pair: rl/rr_motor_speed_rpm,
# rl/rr_motor_torque_Nm, battery_power_W, rl/rr_drive_torque_Nm,
# power_limit_factor_frac, tv_yaw_rate_target_radps, tv_yaw_moment_Nm,
# rl/rr_slip_ratio_nd): motor shaft speed and torque; electrical power drawn
# from the accumulator by all inverters (negative = regenerating); the torque
# each motor puts on its wheel (= the ``wheel_torques`` output); the power
# cap's scale on motoring torque (1 = not limiting); torque vectoring's target
# yaw rate and yaw moment (0 when off); each driven wheel's slip ratio as the
# traction control sees it.
# Time constant (s) of the longitudinal-acceleration estimate behind a
# four-wheel-drive car's load split: long against the 2-5 ms wheel-slip
# oscillations, short against the 0.2-0.5 s of a launch (engineering choice).
AX_FILTER_TAU_S = 0.02


def channel_names_for(corners: tuple[str, ...]) -> list[str]:
    """The ``channels`` entries of a powertrain driving ``corners``."""
    return (
        [f"{c}_motor_speed_rpm" for c in corners]
        + [f"{c}_motor_torque_Nm" for c in corners]
        + ["battery_power_W"]
        + [f"{c}_drive_torque_Nm" for c in corners]
        + ["power_limit_factor_frac", "tv_yaw_rate_target_radps", "tv_yaw_moment_Nm"]
        + [f"{c}_slip_ratio_nd" for c in corners]
    )


class PowertrainSystem(LeafSystem):
    """One motor per driven wheel with its gearbox; power cap, torque split, TC and regen.

    Input ports:
      - ``plant_state``: the plant's full state x (``plant.get_state_output_port()``).
      - ``throttle``: pedal travel, 1-vector, 0..1 (the driver's ``throttle``).
      - ``brake_pedal_N``: pedal force, 1-vector, N (only used by regen).
      - ``steering_wheel_rad``: 1-vector, rad (torque vectoring, front wheel slip).
      - ``battery_limits_W``: optional 2-vector [discharge, charge] power the
        battery can give and take now at its terminals, W (>= 0); the power cap
        uses the smaller of these and the accumulator's limits. Left
        unconnected, only the accumulator's limits apply.
    Output ports:
      - ``wheel_torques``: torque at each driven wheel (corner order, the rear
        pair by default: [rear-left, rear-right]), N m, for the plant's
        actuation input through actuators on those wheels' spin joints.
      - ``channels``: see :meth:`channel_names`.

    With the front wheels driven too, the torque goes front and rear in
    proportion to the axle loads the controller estimates (static split plus
    the longitudinal weight transfer of its filtered acceleration estimate,
    ``axle_split: load``) or equally; torque vectoring's yaw moment is shared
    by the axles in proportion to their torque, traction control and regen
    act on every driven wheel.

    It is a discrete controller (an ECU): every ``control_period_s`` it reads
    its inputs and stores the new torques in its state, so the outputs lag the
    plant by one control period (as an inverter's torque command does) and
    cost one array copy to read. Use the plant's time step as the period.
    """

    def __init__(
        self, layout: CarLayout, powertrain: PowertrainDef, geometry: DriveGeometry, control_period_s: float = 1e-3
    ):
        super().__init__()
        self._pt = powertrain
        self._geo = geometry
        self._dt = float(control_period_s)
        self._chassis = ChassisIndex.from_layout(layout)
        self._corners = tuple(powertrain.driven_corners)
        self._iv = tuple(layout.wheel_spin_v[c] for c in self._corners)
        n = len(self._corners)
        self._names = channel_names_for(self._corners)
        tm = np.asarray(powertrain.throttle_map, dtype=float)
        self._map_x, self._map_y = tm[:, 0].copy(), tm[:, 1].copy()
        em = powertrain.motor.efficiency_map
        self._eta = powertrain.motor.efficiency if em is None else EfficiencyMap(em)
        # Discrete state: [wheel torques] + channels + [tv integral, tc integrals,
        # previous forward speed, filtered acceleration].
        self._n_out = n
        self._n_ch = len(self._names)
        self._i_tv = n + self._n_ch
        self._i_tc = self._i_tv + 1
        self._i_ax = self._i_tc + n

        self._x_port = self.DeclareVectorInputPort("plant_state", layout.nq + layout.nv)
        self._thr_port = self.DeclareVectorInputPort("throttle", 1)
        self._brk_port = self.DeclareVectorInputPort("brake_pedal_N", 1)
        self._sw_port = self.DeclareVectorInputPort("steering_wheel_rad", 1)
        self._lim_port = self.DeclareVectorInputPort("battery_limits_W", 2)
        self.DeclareDiscreteState(self._i_ax + 2)
        self.DeclareVectorOutputPort("wheel_torques", n, self._calc_torques, prerequisites_of_calc={self.xd_ticket()})
        self.DeclareVectorOutputPort(
            "channels", self._n_ch, self._calc_channels, prerequisites_of_calc={self.xd_ticket()}
        )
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

    @property
    def driven_corners(self) -> tuple[str, ...]:
        """The driven wheels, in the order of ``wheel_torques``."""
        return self._corners

    def channel_names(self) -> list[str]:
        """Names of the ``channels`` output entries, ``{name}_{unit}``."""
        return list(self._names)

    @property
    def state_layout(self) -> tuple[int, int]:
        """(number of driven wheels, number of channels): the discrete state is the wheel torques,
        the channels, the torque-vectoring integral, one traction-control integral per wheel and
        the acceleration estimate's two entries (forward speed, filtered acceleration)."""
        return self._n_out, self._n_ch

    @property
    def last_ax_state(self) -> tuple[float, float]:
        """The acceleration estimate's new state after the last :meth:`compute`."""
        return self._ax_new

    # -- events and outputs --------------------------------------------------

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        self._step(context, discrete_state, integrate=False)

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        self._step(context, discrete_state, integrate=True)

    def _calc_torques(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state_vector().value()[: self._n_out])

    def _calc_channels(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state_vector().value()[self._n_out : self._n_out + self._n_ch])

    def _step(self, context: Context, discrete_state: DiscreteValues, integrate: bool) -> None:
        old = context.get_discrete_state_vector().value()
        x = self._x_port.Eval(context)
        throttle = float(self._thr_port.Eval(context)[0])
        brake_N = float(self._brk_port.Eval(context)[0])
        limits = self._lim_port.Eval(context) if self._lim_port.HasValue(context) else None
        n = self._n_out
        tc_old = tuple(float(v) for v in old[self._i_tc : self._i_tc + n])
        ax_state = (float(old[self._i_ax]), float(old[self._i_ax + 1]))
        out, tv_int, tc_int = self.compute(
            x,
            throttle,
            brake_N,
            float(self._sw_port.Eval(context)[0]),
            float(old[self._i_tv]),
            tc_old,
            self._dt if integrate else 0.0,
            ax_state=ax_state,
            power_limits_W=limits,
        )
        new = discrete_state.get_mutable_vector().get_mutable_value()
        new[: self._i_tv] = out
        new[self._i_tv] = tv_int
        new[self._i_tc : self._i_tc + n] = tc_int
        new[self._i_ax : self._i_ax + 2] = self._ax_new

    def _axle_loads_front_share(self, v: float, ax_state: tuple[float, float], dt: float) -> float:
        """Front share of the axle loads: static split less the longitudinal weight transfer.

        ``ax_state`` is (forward speed at the last step, filtered acceleration);
        the new pair is kept in ``self._ax_new`` for the discrete state.
        """
        v_prev, ax = ax_state
        if dt > 0.0:
            alpha = dt / (AX_FILTER_TAU_S + dt)
            ax += alpha * ((v - v_prev) / dt - ax)
        else:
            ax = 0.0
        self._ax_new = (v, ax)
        geo = self._geo
        share = geo.static_front_share - ax * geo.cg_height_m / (G * geo.wheelbase_m)
        return min(1.0, max(0.0, share))

    def compute(
        self,
        x: np.ndarray,
        throttle: float,
        brake_N: float,
        steering_wheel_rad: float,
        tv_integral: float,
        tc_integral: tuple[float, ...],
        dt: float,
        ax_state: tuple[float, float] = (0.0, 0.0),
        power_limits_W: tuple[float, float] | np.ndarray | None = None,
    ) -> tuple[list[float], float, tuple[float, ...]]:
        """One controller step (no Drake): returns (outputs + channels, new integrals).

        ``dt`` is the time the integrators advance (0 at initialisation);
        ``tc_integral`` has one entry per driven wheel; ``ax_state`` is the
        acceleration estimate's state (forward speed at the last step, filtered
        acceleration), used by a four-wheel-drive car's load split;
        ``power_limits_W`` the battery's (discharge, charge) limits, if any.
        """
        pt, geo = self._pt, self._geo
        motor, gb = pt.motor, pt.gearbox
        n, eta_g = gb.ratio, gb.efficiency
        corners = self._corners
        ch = read_chassis(x, self._chassis)
        v = ch.forward_speed
        yaw = ch.yaw_rate
        w_wheel = [float(x[i]) for i in self._iv]
        w_mot = [w * n for w in w_wheel]
        t_max = [motor_torque_limit(w, motor) for w in w_mot]

        # Driver request: a fraction of what the slowest-limited motor can give,
        # so an equal split is equal torque (an open electronic differential).
        frac = throttle_fraction(throttle, self._map_x, self._map_y)
        base = frac * min(t_max)
        # Per-axle mean motor torque. With both axles driven and the load split,
        # the total request -- first cut to what the accumulator's power limit
        # allows at the motors' speed, so that the cut does not undo the split --
        # goes to the axles in proportion to their estimated loads, and what one
        # axle's motors cannot give goes to the other (full throttle at low speed
        # is every motor's full torque; traction control trims each wheel to its
        # grip). The power cap below then only trims what is left over.
        axles = [a for a, pair in (("front", ("fl", "fr")), ("rear", ("rl", "rr"))) if pair[0] in corners]
        mean = {a: base for a in axles}
        share_f = self._axle_loads_front_share(v, ax_state, dt)
        if len(axles) == 2 and pt.axle_split == "load":
            cap = min(t_max)
            half = 2.0 * base  # half the four motors' total: the two axles' means summed
            w_mean = sum(w_mot) / len(w_mot)
            if w_mean > 0.0:
                half = min(half, 0.5 * pt.accumulator.power_limit_W * motor.efficiency / w_mean)
            want_f = min(cap, half * share_f)
            want_r = min(cap, half - want_f)
            mean = {"front": min(cap, half - want_r), "rear": want_r}

        # Torque vectoring: yaw moment from a PI on the yaw-rate error, shared
        # by the driven axles in proportion to their torque.
        r_ref, m_yaw = 0.0, 0.0
        diff = {a: 0.0 for a in axles}
        total_mean = sum(mean.values())
        if pt.torque_split == "torque_vectoring":
            tv = pt.torque_vectoring
            if abs(v) >= tv.min_speed_mps and total_mean > 0.0:
                r_ref = reference_yaw_rate(
                    v,
                    steering_wheel_rad / geo.steering_ratio,
                    geo.wheelbase_m,
                    tv.target_understeer_gradient_rad_per_mps2,
                    tv.max_lateral_accel_mps2,
                )
                err = r_ref - yaw
                tv_integral += err * dt
                if tv.ki_yaw_moment_Nm_per_rad > 0.0:
                    # Anti-windup: the integral alone may not exceed the moment cap.
                    lim = tv.max_yaw_moment_Nm / tv.ki_yaw_moment_Nm_per_rad
                    tv_integral = max(-lim, min(lim, tv_integral))
                m_yaw = tv.kp_yaw_moment_Nm_per_radps * err + tv.ki_yaw_moment_Nm_per_rad * tv_integral
                m_yaw = max(-tv.max_yaw_moment_Nm, min(tv.max_yaw_moment_Nm, m_yaw))
                for a in axles:
                    track = geo.rear_track_m if a == "rear" else geo.front_track_m
                    m_a = m_yaw if len(axles) == 1 else m_yaw * mean[a] / total_mean
                    # Mz = (Fx_right - Fx_left) * track / 2, Fx = T_wheel / r.
                    diff[a] = m_a * 2.0 * geo.wheel_radius_m / track / (n * eta_g)
            else:
                tv_integral = 0.0
        t_mot = [0.0] * len(corners)
        for a in axles:
            il, ir = corners.index("fl" if a == "front" else "rl"), corners.index("fr" if a == "front" else "rr")
            t_mot[il], t_mot[ir] = split_torque(mean[a], diff[a], t_max[il], t_max[ir])

        # Traction control: cut each wheel's torque while it spins above the
        # slip target; the integral only ever cuts (clamped at >= 0). A front
        # wheel's speed over the ground is taken along its steered heading.
        slip = [0.0] * len(corners)
        tc_new = list(tc_integral)
        tc = pt.traction_control
        delta = steering_wheel_rad / geo.steering_ratio
        for i, c in enumerate(corners):
            half_track = 0.5 * (geo.rear_track_m if c[0] == "r" else geo.front_track_m)
            y_side = half_track if c[1] == "l" else -half_track
            v_wheel = v - yaw * y_side  # wheel-centre speed along x: v + (w x p)_x
            if c[0] == "f" and delta != 0.0:
                v_lat = ch.to_chassis(ch.v)[1] + yaw * geo.front_axle_x_m
                v_wheel = v_wheel * math.cos(delta) + v_lat * math.sin(delta)
            slip[i] = (w_wheel[i] * geo.wheel_radius_m - v_wheel) / max(abs(v_wheel), tc.slip_speed_floor_mps)
            if not tc.enabled:
                continue
            err = w_wheel[i] - target_wheel_speed(
                v_wheel, tc.target_slip_ratio, tc.slip_speed_floor_mps, geo.wheel_radius_m
            )
            tc_new[i] = max(0.0, tc_new[i] + err * dt)
            if tc.ki_Nm_per_rad > 0.0:
                tc_new[i] = min(tc_new[i], motor.peak_torque_Nm * n / tc.ki_Nm_per_rad)
            cut_wheel = max(0.0, tc.kp_Nm_per_radps * err + tc.ki_Nm_per_rad * tc_new[i])
            t_mot[i] = max(0.0, t_mot[i] - cut_wheel / (n * eta_g))

        # Regeneration on the brake pedal overrides the throttle (as the FS
        # brake/throttle plausibility rule would cut drive anyway), on every
        # driven wheel.
        rg = pt.regen
        if rg.enabled and brake_N > 0.0:
            fade = min(1.0, max(0.0, abs(v) / rg.min_speed_mps - 1.0))
            req = rg.max_motor_torque_Nm * min(1.0, brake_N / rg.pedal_force_for_max_N) * fade
            # Generator torque opposes the rotation of each motor.
            t_mot = [-math.copysign(min(req, tm), w) if w != 0.0 else 0.0 for tm, w in zip(t_max, w_mot)]

        acc = pt.accumulator
        limit_W, regen_limit_W = acc.power_limit_W, acc.regen_power_limit_W
        if power_limits_W is not None:  # what the battery can give and take at its state of charge
            limit_W = min(limit_W, float(power_limits_W[0]))
            regen_limit_W = min(regen_limit_W, float(power_limits_W[1]))
        t_mot, p_batt, scale = apply_power_cap_n(t_mot, w_mot, self._eta, limit_W, regen_limit_W)
        t_wheel = [wheel_torque(t, w, n, eta_g) for t, w in zip(t_mot, w_mot)]
        to_rpm = 1.0 / RPM_TO_RADPS
        out = t_wheel + [w * to_rpm for w in w_mot] + t_mot + [p_batt] + t_wheel + [scale, r_ref, m_yaw] + slip
        return out, tv_integral, tuple(tc_new)


def make_powertrain_system(car: CarModel) -> PowertrainSystem | None:
    """The car's powertrain from ``car.vehicle.powertrain`` (None if the car has none).

    Also puts the motors' rotor inertia and gear ratio on the driven wheels'
    actuators (``{corner}_motor`` in the car's model instance) as their
    defaults, so every context made afterwards has the reflected inertia.
    Geometry: wheel radius = the rear wheel centre's design height (the
    loaded radius), wheelbase and tracks from the wheel centres, the overall
    steering ratio estimated from the steering geometry, and the static
    weight split and CG height from the car's masses.
    """
    v = car.vehicle
    if v.powertrain is None:
        return None
    # The estimate lives with the events for now; imported here, late, so the
    # force package does not depend on the events package at import time.
    from fst_drake.plant.geometry import steering_ratio_estimate

    front, rear = v.front.hardpoints.wheel_center, v.rear.hardpoints.wheel_center
    wheelbase = float(front[0] - rear[0])
    mass, cg = v.mass_and_cg()
    geometry = DriveGeometry(
        wheel_radius_m=float(rear[2]),
        wheelbase_m=wheelbase,
        rear_track_m=2.0 * abs(float(rear[1])),
        steering_ratio=steering_ratio_estimate(v),
        front_track_m=2.0 * abs(float(front[1])),
        static_front_share=float((cg[0] - rear[0]) / wheelbase),
        cg_height_m=float(cg[2]),
        front_axle_x_m=float(front[0]),
    )
    system = PowertrainSystem(car.layout, v.powertrain, geometry, car.time_step)
    system.set_name("powertrain")
    for c in system.driven_corners:
        actuator = car.plant.GetJointActuatorByName(f"{c}_motor", car.car_instance)
        actuator.set_default_rotor_inertia(system.rotor_inertia)
        actuator.set_default_gear_ratio(system.gear_ratio)
    return system
