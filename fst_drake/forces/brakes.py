"""Hydraulic friction brakes as a Drake system, with a stick-slip model stable at 1 ms.

The hydraulic chain (pedal -> balance bar -> master cylinders -> calipers ->
pads) gives a torque *capacity* at each wheel; see
``fst_drake.vehicle.brakes_def`` for the piston convention. The friction
torque the brake actually applies is found by a stick-slip model:

Drake applies generalized forces explicitly (from the previous state), so a
plain ``-T_cap sign(omega)`` chatters around standstill, and a car braked to
a stop would creep or jitter. Instead each wheel has an *anchor angle*: the
brake acts as a stiff torsional spring-damper between the wheel's spin angle
and its anchor, ``T = -k (theta - theta_a) - c omega``, saturated at
``+-T_cap``. While the pads slide the anchor is dragged along so that the
spring never holds more than ``T_cap`` (``|theta - theta_a| <= T_cap / k``);
while they stick the anchor stays put and the wheel is held elastically.

Explicit stability. Symplectic Euler on ``I theta'' = -k theta - c omega`` with
step dt is stable for ``b < 2`` and ``a + 2 b < 4`` where ``a = k dt^2 / I`` and
``b = c dt / I``. The defaults ``a = 0.25, b = 0.8`` give real discrete poles
0.64 and 0.31 (a stuck wheel settles in a few steps) and remain stable for a
wheel down to 46 % of the assumed inertia. So k and c are set per wheel from
its spin inertia and the plant's time step. A heavier
effective inertia (reflected rotor, the car's mass through the tire) only
makes the numbers smaller, i.e. safer.

The brake torque acts between the wheel and its upright (the spin joint's
generalized force), which is where a caliper reacts it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from fst_drake.plant.layout import CORNERS, FRONT_CORNERS, CarLayout
from fst_drake.vehicle.brakes_def import AxleBrakeDef, BrakesDef

if TYPE_CHECKING:
    from fst_drake.plant.builder import CarModel

# ---------------------------------------------------------------------------
# Pure hydraulics.


def circle_area(diameter_m: float) -> float:
    """Area of a circle of this diameter, m^2."""
    return 0.25 * math.pi * diameter_m * diameter_m


def line_pressures(pedal_force_N: float, brakes: BrakesDef) -> tuple[float, float]:
    """Front and rear line pressures (Pa) for a pedal force (N).

    The balance bar splits the pedal output force ``F_pedal * pedal_ratio``
    into ``balance_front`` to the front master cylinder and the rest to the
    rear; each pressure is that force over its master cylinder's bore area.
    Negative pedal forces are treated as zero (the pedal cannot pull).
    """
    f = max(0.0, pedal_force_N) * brakes.pedal_ratio
    p_front = brakes.balance_front * f / circle_area(brakes.front.master_cylinder_bore_m)
    p_rear = (1.0 - brakes.balance_front) * f / circle_area(brakes.rear.master_cylinder_bore_m)
    return p_front, p_rear


def torque_per_pascal(axle: AxleBrakeDef) -> float:
    """Brake torque capacity per unit line pressure, N m / Pa.

    Clamp force on each pad = p * A_piston * pistons_per_side; the two pad
    faces each give mu * clamp at the effective radius.
    """
    return (
        2.0 * axle.pad_friction * circle_area(axle.piston_diameter_m) * axle.pistons_per_side * axle.effective_radius_m
    )


def torque_capacities(pedal_force_N: float, brakes: BrakesDef) -> tuple[float, float]:
    """Front and rear per-wheel brake torque capacity (N m) for a pedal force (N)."""
    p_f, p_r = line_pressures(pedal_force_N, brakes)
    return p_f * torque_per_pascal(brakes.front), p_r * torque_per_pascal(brakes.rear)


def stick_slip_torque(
    delta_rad: np.ndarray, omega_radps: np.ndarray, capacity_Nm: np.ndarray, k: np.ndarray, c: np.ndarray
) -> np.ndarray:
    """Brake torque on each wheel: spring-damper to the anchor, saturated at the capacity.

    ``delta_rad`` is spin angle minus anchor angle.
    """
    # np.minimum/np.maximum: np.clip costs twice as much on 4-element arrays.
    return np.minimum(np.maximum(-k * delta_rad - c * omega_radps, -capacity_Nm), capacity_Nm)


def slide_anchor(theta_rad: np.ndarray, delta_rad: np.ndarray, capacity_Nm: np.ndarray, k: np.ndarray) -> np.ndarray:
    """New anchor angles: dragged along so the spring holds at most the capacity."""
    limit = capacity_Nm / k
    return theta_rad - np.minimum(np.maximum(delta_rad, -limit), limit)


class BrakeModel:
    """The four brakes' arithmetic (no Drake): pedal to line pressure and capacity, the stick-slip
    torque about each wheel's anchor angle, and the anchors' slide. :class:`BrakeSystem` is the
    same physics on its own ports; the whole-car force system (:mod:`fst_drake.forces.whole_car`)
    uses this one.
    """

    def __init__(
        self, layout: CarLayout, brakes: BrakesDef, wheel_spin_inertia_kgm2: Mapping[str, float], time_step_s: float
    ):
        self.brakes = brakes
        self.iq = np.array([layout.wheel_spin_q[c] for c in CORNERS], dtype=int)
        self.iv = np.array([layout.wheel_spin_v[c] for c in CORNERS], dtype=int)
        self.ivdof = np.array([layout.wheel_spin_vdof[c] for c in CORNERS], dtype=int)
        inertia = np.array([float(wheel_spin_inertia_kgm2[c]) for c in CORNERS])
        dt = float(time_step_s)
        self.k = brakes.stick_stiffness_number * inertia / dt**2
        self.c = brakes.stick_damping_number * inertia / dt
        self.tpp = np.array([torque_per_pascal(brakes.front if c in FRONT_CORNERS else brakes.rear) for c in CORNERS])

    def pressures(self, pedal_N: float) -> np.ndarray:
        """Line pressure at each caliper (fl fr rl rr), Pa."""
        p_f, p_r = line_pressures(pedal_N, self.brakes)
        return np.array((p_f, p_f, p_r, p_r))

    def step(self, x: np.ndarray, anchor: np.ndarray, pedal_N: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The torques at state ``x`` about the ``anchor`` angles, the next anchors and the pressures.

        As :class:`BrakeSystem`: the stick spring-damper about the anchors,
        saturated at the capacity; the anchors then dragged along so the spring
        holds at most the capacity (off the pedal they follow the wheels).
        """
        theta = x[self.iq]
        p = self.pressures(pedal_N)
        cap = p * self.tpp
        delta = theta - anchor
        torques = stick_slip_torque(delta, x[self.iv], cap, self.k, self.c)
        if pedal_N <= 0.0:
            return torques, theta, p
        return torques, slide_anchor(theta, delta, cap, self.k), p


def spin_inertias(car: CarModel) -> dict[str, float]:
    """Each wheel's spin inertia the brake's stick spring is sized on: the wheel, plus at the rear
    the motor rotor reflected through the gear (``vehicle.powertrain``)."""
    v = car.vehicle
    pt = v.powertrain
    inertia = {}
    for c in CORNERS:
        i_spin = float(v.axle(c).unsprung.wheel_inertia[1])
        if pt is not None and c not in FRONT_CORNERS:
            i_spin += pt.reflected_rotor_inertia_kgm2
        inertia[c] = i_spin
    return inertia


# ---------------------------------------------------------------------------
# The Drake system.

# The ``channels`` output: line pressure at each caliper, the torque the brake
# applies (signed, on the wheel's spin joint) and its capacity, per wheel.
CHANNELS = (
    tuple(f"{c}_brake_pressure_Pa" for c in CORNERS)
    + tuple(f"{c}_brake_torque_Nm" for c in CORNERS)
    + tuple(f"{c}_brake_capacity_Nm" for c in CORNERS)
)


class BrakeSystem(LeafSystem):
    """Four-wheel hydraulic brakes with stick-slip friction.

    Input ports:
      - ``plant_state``: the plant's full state x (``plant.get_state_output_port()``).
      - ``brake_pedal_N``: pedal force, 1-vector, N (the driver's ``brake_pedal_N``).
    Output ports:
      - ``generalized_force``: a generalized-force vector of size ``layout.nv``,
        zero except at the four wheel spin DOFs (``layout.wheel_spin_vdof``),
        for the plant's ``applied_generalized_force`` input (through an Adder
        with the other generalized forces).
      - ``wheel_torques``: the same four torques as a 4-vector (fl fr rl rr,
        N m, signed: positive drives the wheel forward), for rigs and logs.
      - ``channels``: see :meth:`channel_names` (pressures, applied torques,
        capacities, per wheel fl fr rl rr).

    The outputs are computed from the current plant state (no lag) and the
    anchors, which are discrete state updated every ``time_step_s``: use the
    plant's time step, since the stability numbers are defined for it.
    """

    def __init__(
        self,
        layout: CarLayout,
        brakes: BrakesDef,
        wheel_spin_inertia_kgm2: Mapping[str, float] | float,
        time_step_s: float,
    ):
        super().__init__()
        self._brakes = brakes
        self._nv = int(layout.nv)
        self._iq = np.array([layout.wheel_spin_q[c] for c in CORNERS], dtype=int)
        self._iv = np.array([layout.wheel_spin_v[c] for c in CORNERS], dtype=int)
        self._ivdof = np.array([layout.wheel_spin_vdof[c] for c in CORNERS], dtype=int)
        if isinstance(wheel_spin_inertia_kgm2, Mapping):
            inertia = np.array([float(wheel_spin_inertia_kgm2[c]) for c in CORNERS])
        else:
            inertia = np.full(4, float(wheel_spin_inertia_kgm2))
        if np.any(inertia <= 0.0) or time_step_s <= 0.0:
            raise ValueError("wheel spin inertias and the time step must be positive")
        dt = float(time_step_s)
        self._k = brakes.stick_stiffness_number * inertia / dt**2
        self._c = brakes.stick_damping_number * inertia / dt
        self._tpp = np.array([torque_per_pascal(brakes.front if c in FRONT_CORNERS else brakes.rear) for c in CORNERS])

        self._zeros = np.zeros(self._nv)
        self._x_port = self.DeclareVectorInputPort("plant_state", layout.nq + layout.nv)
        self._pedal_port = self.DeclareVectorInputPort("brake_pedal_N", 1)
        self.DeclareDiscreteState(4)  # anchor angles, rad, fl fr rl rr
        self.DeclareVectorOutputPort("generalized_force", self._nv, self._calc_generalized)
        self.DeclareVectorOutputPort("wheel_torques", 4, self._calc_wheel_torques)
        self.DeclareVectorOutputPort("channels", len(CHANNELS), self._calc_channels)
        self.DeclarePeriodicDiscreteUpdateEvent(dt, 0.0, self._update)
        # Anchors start at the initial spin angles: the brakes start unloaded.
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)

    @property
    def stiffness(self) -> np.ndarray:
        """Stick spring stiffness per wheel (fl fr rl rr), N m/rad."""
        return self._k.copy()

    @property
    def damping(self) -> np.ndarray:
        """Stick damping per wheel (fl fr rl rr), N m s/rad."""
        return self._c.copy()

    @staticmethod
    def channel_names() -> list[str]:
        """Names of the ``channels`` output entries, ``{name}_{unit}``."""
        return list(CHANNELS)

    # -- internals -----------------------------------------------------------

    def _pressures(self, context: Context) -> np.ndarray:
        p_f, p_r = line_pressures(float(self._pedal_port.Eval(context)[0]), self._brakes)
        return np.array((p_f, p_f, p_r, p_r))  # CORNERS order: fl fr rl rr

    def _torques(self, context: Context, pressure: np.ndarray) -> np.ndarray:
        x = self._x_port.Eval(context)
        anchor = context.get_discrete_state_vector().value()
        return stick_slip_torque(x[self._iq] - anchor, x[self._iv], pressure * self._tpp, self._k, self._c)

    def _calc_generalized(self, context: Context, output: BasicVector) -> None:
        # Off the pedal (most of every event) the brakes apply nothing: skip the
        # per-wheel arithmetic, which runs every plant step.
        if float(self._pedal_port.Eval(context)[0]) <= 0.0:
            output.SetFromVector(self._zeros)
            return
        tau = np.zeros(self._nv)
        tau[self._ivdof] = self._torques(context, self._pressures(context))
        output.SetFromVector(tau)

    def _calc_wheel_torques(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self._torques(context, self._pressures(context)))

    def _calc_channels(self, context: Context, output: BasicVector) -> None:
        p = self._pressures(context)
        output.SetFromVector(np.concatenate((p, self._torques(context, p), p * self._tpp)))

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = self._x_port.Eval(context)
        discrete_state.get_mutable_vector().SetFromVector(x[self._iq])

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = self._x_port.Eval(context)
        theta = x[self._iq]
        if float(self._pedal_port.Eval(context)[0]) <= 0.0:
            discrete_state.get_mutable_vector().SetFromVector(theta)  # no capacity: the anchor slides with the wheel
            return
        anchor = context.get_discrete_state_vector().value()
        cap = self._pressures(context) * self._tpp
        discrete_state.get_mutable_vector().SetFromVector(slide_anchor(theta, theta - anchor, cap, self._k))


def make_brake_system(car: CarModel) -> BrakeSystem | None:
    """The car's brakes from ``car.vehicle.brakes`` (None if the car has none).

    Each wheel's stick spring is sized on its spin inertia plus, at the rear,
    the motor rotor reflected through the gear (``vehicle.powertrain``), at
    the plant's time step.
    """
    v = car.vehicle
    if v.brakes is None:
        return None
    system = BrakeSystem(car.layout, v.brakes, spin_inertias(car), car.time_step)
    system.set_name("brakes")
    return system
