"""Aerodynamic drag and downforce on the chassis as a Drake system.

One force at the aero reference point (vehicle coordinates, see
``fst_drake.vehicle.aero_def``): drag along -x_C and downforce along -z_C,
both ``0.5 rho CxA u^2`` with ``u`` the chassis-x component of the chassis
velocity relative to the air (the wind is a parameter). Only the x component
is used because FS aero maps are given against forward speed; crosswind
and yaw-angle effects are not modelled. Because the force acts at the point,
the plant itself produces the front/rear load split and the drag's pitching
moment. With an aero map the coefficients and the balance follow the ride
heights at the two axles, and the point moves along x to give that balance.

Rolling resistance is the tire's job (its My), not aero's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import BasicVector, Context, LeafSystem

from fst_drake.plant.chassis_state import ChassisIndex, ChassisState, read_chassis
from fst_drake.plant.layout import CarLayout
from fst_drake.vehicle.aero_def import AeroDef
from fst_drake.vehicle.aero_map import map_coefficients

if TYPE_CHECKING:
    from fst_drake.plant.builder import CarModel


@dataclass(frozen=True)
class AeroLoads:
    """Aero forces at one instant: magnitudes in N, force vector in W."""

    drag_N: float  # along -x_C when moving forward
    downforce_N: float  # along -z_C
    airspeed_mps: float  # chassis-x component of the velocity relative to the air
    force_W: tuple[float, float, float]
    point_x_m: float = 0.0  # x of the point the force acts at (vehicle coordinates)
    ride_height_m: tuple[float, float] = (0.0, 0.0)  # [front, rear], with a map


def aero_loads(ch: ChassisState, aero: AeroDef, axles_x_m: tuple[float, float] | None = None) -> AeroLoads:
    """Drag and downforce for a chassis state (pure function, no Drake).

    ``axles_x_m`` (front, rear axle x, vehicle coordinates) is needed with an
    aero map: the ride heights are taken there.
    """
    wind = aero.wind_velocity_W_mps
    u = ch.to_chassis((ch.v[0] - wind[0], ch.v[1] - wind[1], ch.v[2] - wind[2]))[0]
    q = 0.5 * aero.air_density_kgpm3 * u * u
    ref = aero.reference_point
    x_point = ref[0]
    heights = (0.0, 0.0)
    if aero.map is not None:
        m = aero.map
        x_f, x_r = axles_x_m
        # The reference plane's height at each axle: its design value plus the
        # height change of the chassis point on the ground under that axle.
        heights = (
            m.design_ride_height_m[0] + ch.point_in_world((x_f, 0.0, 0.0))[2],
            m.design_ride_height_m[1] + ch.point_in_world((x_r, 0.0, 0.0))[2],
        )
        cla, cda, share = map_coefficients(m, heights[0], heights[1])
        cda = max(0.0, cda)
        x_point = x_r + share * (x_f - x_r)
    else:
        dh = ch.point_in_world((ref[0], ref[1], ref[2]))[2] - ref[2]
        pitch = ch.pitch
        cda = max(0.0, aero.cda_m2 + aero.dcda_dride_height_m2_per_m * dh + aero.dcda_dpitch_m2_per_rad * pitch)
        cla = aero.cla_m2 + aero.dcla_dride_height_m2_per_m * dh + aero.dcla_dpitch_m2_per_rad * pitch
    drag = q * cda
    down = q * cla
    fx = -math.copysign(drag, u)  # drag opposes the relative air motion
    fz = -down
    ex, ez = ch.ex, ch.ez
    f_W = (ex[0] * fx + ez[0] * fz, ex[1] * fx + ez[1] * fz, ex[2] * fx + ez[2] * fz)
    return AeroLoads(
        drag_N=drag, downforce_N=down, airspeed_mps=u, force_W=f_W, point_x_m=x_point, ride_height_m=heights
    )


def axle_split(
    downforce_N: float, x_point_m: float, front_axle_x_m: float, rear_axle_x_m: float
) -> tuple[float, float]:
    """Front and rear axle shares (N) of a vertical force at ``x_point_m`` (static lever rule)."""
    span = front_axle_x_m - rear_axle_x_m
    front = downforce_N * (x_point_m - rear_axle_x_m) / span
    return front, downforce_N - front


# The ``channels`` output: drag, downforce as equivalent front/rear axle loads,
# and the airspeed used (chassis-x component, m/s).
CHANNELS = ("aero_drag_N", "aero_downforce_front_N", "aero_downforce_rear_N", "aero_airspeed_mps")
# With an aero map, also the ride heights it was read at.
MAP_CHANNELS = ("aero_front_ride_height_m", "aero_rear_ride_height_m")


class AeroSystem(LeafSystem):
    """Drag and downforce on the chassis body.

    Input port:
      - ``plant_state``: the plant's full state x (``plant.get_state_output_port()``).
    Output ports:
      - ``spatial_forces``: a list with one ``ExternallyAppliedSpatialForce`` on
        the chassis body (``layout.chassis_body``) at the aero reference point,
        for the plant's ``applied_spatial_force`` input (multiplex it with the
        tire forces).
      - ``channels``: see :meth:`channel_names`; the front/rear downforce are the
        equivalent axle loads from the point's x position between the axles.

    The loads are sampled every ``update_period_s`` (default 5 ms) into discrete
    state and held in between: they follow the car's speed, which moves little
    in 5 ms (0.07 m/s at 1.4 g, under 1 % of the drag), and a held output is a
    cache hit for the plant's every step instead of a Python call.
    """

    def __init__(
        self,
        layout: CarLayout,
        aero: AeroDef,
        front_axle_x_m: float,
        rear_axle_x_m: float,
        update_period_s: float = 0.005,
    ):
        super().__init__()
        if not front_axle_x_m > rear_axle_x_m:
            raise ValueError("the front axle must be ahead of the rear axle (larger x)")
        self._aero = aero
        self._chassis = ChassisIndex.from_layout(layout)
        self._x_front = float(front_axle_x_m)
        self._x_rear = float(rear_axle_x_m)
        self._body = BodyIndex(int(layout.chassis_body))
        self._point = np.array(aero.reference_point, dtype=float)
        self._names = list(CHANNELS) + (list(MAP_CHANNELS) if aero.map is not None else [])
        self._x_port = self.DeclareVectorInputPort("plant_state", layout.nq + layout.nv)
        # Discrete state: force in W (3), drag, downforce, airspeed, point x, ride heights (2).
        self._xd = self.DeclareDiscreteState(9)
        # The same state as a port Drake serves in C++: the whole-car force system reads the
        # force (entries 0-2) and its point's x (entry 6) from it and applies it on the chassis.
        self.DeclareStateOutputPort("state", self._xd)
        self.DeclarePeriodicDiscreteUpdateEvent(update_period_s, 0.0, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._update)
        self.DeclareAbstractOutputPort(
            "spatial_forces",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_forces,
            prerequisites_of_calc={self.xd_ticket()},
        )
        self.DeclareVectorOutputPort(
            "channels", len(self._names), self._calc_channels, prerequisites_of_calc={self.xd_ticket()}
        )

    def channel_names(self) -> list[str]:
        """Names of the ``channels`` output entries, ``{name}_{unit}``."""
        return list(self._names)

    @property
    def reference_point(self) -> np.ndarray:
        """Where the aero force acts, in chassis (vehicle) coordinates, m (with a map its x moves:
        the ``state`` output's entry 6)."""
        return self._point.copy()

    def _loads(self, context: Context) -> AeroLoads:
        return aero_loads(
            read_chassis(self._x_port.Eval(context), self._chassis), self._aero, (self._x_front, self._x_rear)
        )

    def _update(self, context: Context, discrete_state) -> None:
        loads = self._loads(context)
        discrete_state.get_mutable_vector().SetFromVector(
            [*loads.force_W, loads.drag_N, loads.downforce_N, loads.airspeed_mps, loads.point_x_m, *loads.ride_height_m]
        )

    def _calc_forces(self, context: Context, output: AbstractValue) -> None:
        xd = context.get_discrete_state_vector().value()
        f = ExternallyAppliedSpatialForce()
        f.body_index = self._body
        if self._aero.map is None:
            f.p_BoBq_B = self._point
        else:
            f.p_BoBq_B = np.array([xd[6], self._point[1], self._point[2]])
        f.F_Bq_W = SpatialForce(np.zeros(3), xd[0:3].copy())
        output.set_value([f])

    def _calc_channels(self, context: Context, output: BasicVector) -> None:
        xd = context.get_discrete_state_vector().value()
        front, rear = axle_split(float(xd[4]), float(xd[6]), self._x_front, self._x_rear)
        extra = [xd[7], xd[8]] if self._aero.map is not None else []
        output.SetFromVector([xd[3], front, rear, xd[5], *extra])


def make_aero_system(car: CarModel) -> AeroSystem | None:
    """The car's aero from ``car.vehicle.aero`` (None if the car has none); axles at the wheel centres."""
    v = car.vehicle
    if v.aero is None:
        return None
    system = AeroSystem(
        car.layout,
        v.aero,
        front_axle_x_m=float(v.front.hardpoints.wheel_center[0]),
        rear_axle_x_m=float(v.rear.hardpoints.wheel_center[0]),
    )
    system.set_name("aero")
    return system
