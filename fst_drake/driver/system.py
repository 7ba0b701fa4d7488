"""The driver as a discrete Drake system: steering-wheel angle, throttle and brake pedal.

Each input follows its own channel setting (constant, table against time or
distance travelled, or closed loop) from a :class:`~fst_drake.driver.config.
DriverDef`. The controller runs at ``update_rate_Hz`` (200 Hz by default): it
reads the plant state, computes the three inputs and stores them in its
discrete state, and the output ports are slices of that state. So its outputs
are held between updates (as a driver's or a robot driver's are) and cost one
array copy per plant step.

Closed-loop steering is pure pursuit from the rear axle to a preview point on
the path, plus an integral of the cross-track error (which removes the
steady offset an understeering car leaves) and an optional understeer
feed-forward; the road-wheel steer is converted to a steering-wheel angle
through the overall steering ratio, then rate and range limited. Closed-loop
throttle and brake share one PI on the speed error.

The cross-track error is measured at the rear axle centre (the point pure
pursuit steers), positive when the car is left of the path.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from fst_drake.driver.config import DriverDef, InputChannelDef, build_path
from fst_drake.driver.control import pure_pursuit, rate_limit, speed_pi
from fst_drake.driver.path import Path
from fst_drake.plant.chassis_state import ChassisIndex, read_chassis
from fst_drake.plant.layout import CarLayout

# The ``channels`` output (and the first entries of the discrete state, in this
# order, which subclasses such as the skid-pad driver read): the three driver
# inputs, distance travelled (odometer), the rear axle's arc length along the
# path and signed cross-track error (left of the path positive), the target
# speed and the measured forward speed.
CHANNELS = (
    "steering_wheel_rad",
    "throttle_frac",
    "brake_pedal_N",
    "driver_distance_m",
    "driver_path_s_m",
    "driver_cross_track_error_m",
    "driver_target_speed_mps",
    "driver_speed_mps",
)
# Discrete state: the channels, then the controller memory, then a subclass's
# own state (from N_BASE_STATE on).
I_PATH_S = CHANNELS.index("driver_path_s_m")
I_CROSS_TRACK = CHANNELS.index("driver_cross_track_error_m")
_I_SPEED_INT = len(CHANNELS)
_I_CTE_INT = _I_SPEED_INT + 1
_N_STATE = _I_CTE_INT + 1
N_BASE_STATE = _N_STATE


class _Schedule:
    """A channel's open-loop value: constant, or a table against time or distance."""

    def __init__(self, mode: str, value: float, table: list[list[float]]):
        self.mode = mode
        self.value = float(value)
        tab = np.asarray(table, dtype=float).reshape(-1, 2) if table else np.zeros((0, 2))
        self.x = tab[:, 0].copy()
        self.y = tab[:, 1].copy()

    def __call__(self, t: float, distance: float) -> float:
        if self.mode == "time":
            return float(np.interp(t, self.x, self.y))
        if self.mode == "distance":
            return float(np.interp(distance, self.x, self.y))
        return self.value


def _schedule(ch: InputChannelDef) -> _Schedule:
    return _Schedule(ch.mode, ch.value, ch.table)


class DriverSystem(LeafSystem):
    """Produces the driver's three inputs from a DriverDef and the plant state.

    Input port:
      - ``plant_state``: the plant's full state x (``plant.get_state_output_port()``).
    Output ports (1-vectors):
      - ``steering_wheel_rad``: steering-wheel angle, rad, positive turns left
        (to the steering rack / the powertrain's torque vectoring);
      - ``throttle``: pedal travel 0..1 (to ``PowertrainSystem.throttle``);
      - ``brake_pedal_N``: pedal force, N (to ``BrakeSystem.brake_pedal_N`` and
        ``PowertrainSystem.brake_pedal_N``);
      - ``channels``: see :meth:`channel_names`.

    ``path`` overrides the DriverDef's path (events build theirs in code);
    ``rear_axle_x_m`` is the rear axle's x in vehicle coordinates (default
    ``-wheelbase_m``, the front axle being the origin).

    Discrete state: the channels in :meth:`channel_names` order, then the speed
    PI's integral and the cross-track integral. :meth:`compute` is one update
    and may be overridden (it is pure apart from the attributes it reads).
    """

    def __init__(
        self,
        layout: CarLayout,
        driver: DriverDef,
        wheelbase_m: float,
        steering_ratio: float,
        rear_axle_x_m: float | None = None,
        path: Path | None = None,
        extra_state: np.ndarray | None = None,
    ):
        super().__init__()
        if wheelbase_m <= 0.0 or steering_ratio <= 0.0:
            raise ValueError("wheelbase and steering ratio must be positive")
        self._d = driver
        self._chassis = ChassisIndex.from_layout(layout)
        self._L = float(wheelbase_m)
        self._ratio = float(steering_ratio)
        self._x_rear = -self._L if rear_axle_x_m is None else float(rear_axle_x_m)
        self._period = 1.0 / driver.update_rate_Hz
        self._steer = _schedule(driver.steering)
        self._throttle = _schedule(driver.throttle)
        self._brake = _schedule(driver.brake)
        sc = driver.speed_control
        self._target = None if sc is None else _Schedule(sc.target.mode, sc.target.value_mps, sc.target.table)
        if path is None and driver.path_follow is not None and driver.path_follow.path is not None:
            path = build_path(driver.path_follow.path)
        self._path = path
        if driver.steering.mode == "closed_loop" and path is None:
            raise ValueError("closed-loop steering needs a path")
        if "closed_loop" in (driver.throttle.mode, driver.brake.mode) and sc is None:
            raise ValueError("closed-loop throttle or brake needs speed_control")

        self._x_port = self.DeclareVectorInputPort("plant_state", layout.nq + layout.nv)
        # A subclass's own memory (e.g. the skid pad's limit search) follows the
        # base state, so it lives in the context too and resets with it.
        extra = np.zeros(0) if extra_state is None else np.asarray(extra_state, float)
        index = self.DeclareDiscreteState(np.concatenate([np.zeros(_N_STATE), extra]))
        # The whole state as a port Drake serves in C++ (no Python call): the car's
        # diagram picks the controls out of it (entries 0-2) with a matrix gain.
        self.DeclareStateOutputPort("discrete_state", index)
        for i, name in enumerate(("steering_wheel_rad", "throttle", "brake_pedal_N")):
            self.DeclareVectorOutputPort(name, 1, self._slice_calc(i, i + 1), prerequisites_of_calc={self.xd_ticket()})
        self.DeclareVectorOutputPort(
            "channels", len(CHANNELS), self._slice_calc(0, len(CHANNELS)), prerequisites_of_calc={self.xd_ticket()}
        )
        self.DeclarePeriodicDiscreteUpdateEvent(self._period, 0.0, self._update)
        # The outputs at t = 0 are the driver's answer to the initial state.
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)

    @staticmethod
    def channel_names() -> list[str]:
        """Names of the ``channels`` output entries, ``{name}_{unit}``."""
        return list(CHANNELS)

    @property
    def path(self) -> Path | None:
        """The path the steering follows (None without path following)."""
        return self._path

    @property
    def update_period_s(self) -> float:
        """Time between driver updates, s."""
        return self._period

    # -- internals -----------------------------------------------------------

    @staticmethod
    def _slice_calc(i0: int, i1: int):
        def calc(context: Context, output: BasicVector) -> None:
            output.SetFromVector(context.get_discrete_state_vector().value()[i0:i1])

        return calc

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        self._step(context, discrete_state, first=True)

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        self._step(context, discrete_state, first=False)

    def _step(self, context: Context, discrete_state: DiscreteValues, first: bool) -> None:
        old = context.get_discrete_state_vector().value()
        new = self.compute(self._x_port.Eval(context), context.get_time(), old, first)
        discrete_state.get_mutable_vector().SetFromVector(new)

    def compute(
        self, x: np.ndarray, t: float, old: np.ndarray, first: bool = False, target_mps: float | None = None
    ) -> np.ndarray:
        """One driver update (no Drake): the new discrete state from the old one.

        ``first`` marks initialisation: nothing is integrated, the path is
        searched whole, and the steering is not rate limited. ``target_mps``
        replaces the speed target of the settings for this update (a subclass
        that adapts it).
        """
        d = self._d
        dt = 0.0 if first else self._period
        ch = read_chassis(x, self._chassis)
        v = ch.forward_speed
        old = old.tolist() if isinstance(old, np.ndarray) else list(old)  # plain floats: numpy scalars cost
        new = list(old)
        distance = old[3] + ch.ground_speed * dt
        new[3] = distance

        # Path: where the rear axle is relative to it.
        s_path, cte = 0.0, 0.0
        if self._path is not None:
            rx, ry, _ = ch.point_in_world((self._x_rear, 0.0, 0.0))
            proj = self._path.project((rx, ry), s_hint=None if first else old[4])
            s_path, cte = proj.s, proj.lateral
        new[4], new[5] = s_path, cte

        # Steering.
        if d.steering.mode == "closed_loop":
            pf = d.path_follow
            cte_int = old[_I_CTE_INT]
            if abs(cte) < pf.cross_track_integral_band_m:
                cte_int += cte * dt
            if pf.ki_cross_track_rad_per_m_s > 0.0:
                # The integral alone may not ask for more than ~6 deg of road-wheel steer.
                lim = 0.1 / pf.ki_cross_track_rad_per_m_s
                cte_int = max(-lim, min(lim, cte_int))
            new[_I_CTE_INT] = cte_int
            look = pf.preview_distance_m + pf.preview_time_s * abs(v)
            tx, ty = self._path.point_at(s_path + look)
            steer, kappa = pure_pursuit(rx, ry, ch.heading, tx, ty, self._L)
            steer += pf.understeer_gradient_rad_per_mps2 * v * v * kappa
            steer -= pf.ki_cross_track_rad_per_m_s * cte_int
            desired = steer * self._ratio
        else:
            desired = self._steer(t, distance)
        if first:
            sw = max(-d.max_steering_wheel_rad, min(d.max_steering_wheel_rad, desired))
        else:
            sw = rate_limit(old[0], desired, d.max_steering_wheel_rate_radps, dt, d.max_steering_wheel_rad)
        new[0] = sw

        # Throttle and brake.
        thr_closed = d.throttle.mode == "closed_loop"
        brk_closed = d.brake.mode == "closed_loop"
        target = 0.0
        u = 0.0
        if target_mps is not None:
            target = float(target_mps)
        elif self._target is not None:
            target = self._target(t, distance)
        hold = False
        if thr_closed or brk_closed:
            sc = d.speed_control
            # Asked to stop and (nearly) stopped: hold the car on the brake
            # rather than let a PI hunt around zero speed.
            hold = brk_closed and target < 0.05 and abs(v) < sc.standstill_speed_mps
            if hold:
                new[_I_SPEED_INT] = 0.0
            else:
                u, new[_I_SPEED_INT] = speed_pi(
                    target - v,
                    old[_I_SPEED_INT],
                    dt,
                    sc.kp_per_mps,
                    sc.ki_per_m,
                    -1.0 if brk_closed else 0.0,
                    1.0 if thr_closed else 0.0,
                    sc.integral_band_mps,
                )
        new[1] = max(0.0, u) if thr_closed else self._throttle(t, distance)
        if hold:
            new[2] = d.speed_control.standstill_brake_N
        elif brk_closed:
            new[2] = max(0.0, -u) * d.speed_control.brake_pedal_full_N
        else:
            new[2] = self._brake(t, distance)
        new[6], new[7] = target, v
        return np.array(new)
