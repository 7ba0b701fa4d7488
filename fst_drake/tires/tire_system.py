"""One Drake system for the tires of all wheels: Magic Formula forces on the wheel bodies.

:class:`TireSystem` reads the wheel bodies' poses and spatial velocities from
the plant, finds each wheel's contact point on the :class:`~fst_drake.tires.road.Road`,
computes load, slips and the Magic Formula forces and moments, and returns them
as externally applied spatial forces on the wheel bodies at the contact point.
The contact-patch deflections of the transient slip model are its discrete
state, updated every ``time_step`` (the plant's step).

Timing and cost. The deflections must be advanced with the slip speeds of the
plant state the forces act from (see :mod:`fst_drake.tires.transient` for why
that keeps a light wheel stable at 1 ms). A discrete MultibodyPlant works in
one of two ways, and the system follows it so that everything is computed
once per step, in one Python callback:

- *sampled output ports* (``MultibodyPlantConfig.use_sampled_output_ports``,
  Drake's default): the plant advances in an unrestricted update, so when
  this system's discrete update runs the plant already shows the new state
  x_{n+1}. The update then computes the next step's deflections and forces
  from x_{n+1} and stores them in the discrete state; the output ports only
  read the state (no direct feedthrough). An initialization event does the
  same for the initial state.
- *live output ports*: the plant and this system update from the same x_n.
  The forces are computed from the live inputs in a cache entry that the
  force output, the channel output and the discrete update all read.

Both give the same dynamics: deflection d_n = advance(d_{n-1}, x_n), forces
F(d_n, x_n) applied at step n. The arithmetic is plain Python floats; for four
wheels that is several times faster than numpy, whose per-call overhead
dominates at n = 4.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce, SpatialVelocity
from pydrake.multibody.plant import ExternallyAppliedSpatialForce_, MultibodyPlant
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer

from fst_drake.tires.axes import contact_frame
from fst_drake.tires.magic_formula import TireModel
from fst_drake.tires.mf_equations import SCALAR_OPS, load_properties
from fst_drake.tires.road import FlatRoad, Road
from fst_drake.tires.specialize import specialize
from fst_drake.tires.transient import SlipDynamics
from fst_drake.tires.vertical import VerticalModel

__all__ = ["TireSystem", "TireSet", "CHANNELS", "DEFLECTIONS_PER_WHEEL", "corner_side"]

# Per-corner output channels, in order. Forces and moments in the tire's ISO-W axes.
CHANNELS = (
    "Fx_N",
    "Fy_N",
    "Fz_N",
    "Mz_Nm",
    "Mx_Nm",
    "My_Nm",
    "slip_ratio",
    "slip_angle_rad",
    "inclination_rad",
    "loaded_radius_m",
    "contact_speed_mps",
    "effective_radius_m",
)
# Deflection state per wheel: u, v (m) and the last Fx, Fy (N, for the load's Q_FCX/Q_FCY terms).
DEFLECTIONS_PER_WHEEL = 4
# Applied force per wheel in the sampled mode's state: torque and force in W at the contact point, and the point in B.
_FORCE_PER_WHEEL = 9

_ExternalForce = ExternallyAppliedSpatialForce_[float]


def corner_side(corner: str, default: str) -> str:
    """The side of the car a corner is on: ``fl``/``rl`` left, ``fr``/``rr`` right; else ``default``."""
    if len(corner) == 2 and corner[0] in "fr" and corner[1] in "lr":
        return "left" if corner[1] == "l" else "right"
    return default


class _Wheel:
    """Everything about one wheel that does not change during a simulation."""

    def __init__(self, corner: str, body, tire: TireModel, time_step: float, zeta: float):
        self.corner = corner
        self.body_index = body.index()
        self.index = int(body.index())
        self.tire = tire
        self.c = tire.c
        self.pressure = tire.pressure_Pa
        self.vertical = VerticalModel(tire.c, tire.tir, tire.pressure_Pa)
        inertia = body.default_spatial_inertia().CalcRotationalInertia().get_moments()
        kxk, kya, _, _ = load_properties(tire.c, tire.c.FNOMIN, 0.0, tire.pressure_Pa)
        self.slip = SlipDynamics(
            tire.c,
            time_step,
            spin_inertia=float(inertia[1]),
            mass=body.default_mass(),
            zeta=zeta,
            pressure_Pa=tire.pressure_Pa,
            Kxk_nominal=kxk,
            Kya_nominal=kya,
        )
        self.m = -1.0 if tire.mirrored else 1.0  # file-side inclination for load_properties
        self.load_properties = specialize(load_properties, tire.c, SCALAR_OPS)
        self.free_radius = self.vertical.free_radius(0.0)
        self._by_friction: dict[float, tuple] = {1.0: (tire, tire.c, self.load_properties)}

    def at_friction(self, scale: float) -> tuple:
        """(tire model, coefficients, load_properties) on a road patch of friction ``scale`` (cached)."""
        got = self._by_friction.get(scale)
        if got is None:
            t = self.tire.variant(friction_scale=self.tire.friction_scale * scale)
            got = self._by_friction[scale] = (t, t.c, specialize(load_properties, t.c, SCALAR_OPS))
        return got


class TireSet:
    """The tires of a set of wheels and the road under them: the tire physics, no Drake.

    :meth:`evaluate` takes each wheel's pose and spatial velocity and its
    contact-patch deflection state, asks the road for the contact point, and
    returns the forces, the channels and the next deflections. Used by
    :class:`TireSystem` (poses from the plant's body ports) and by the whole-car
    force system (poses from the plant state, :mod:`fst_drake.forces.whole_car`).
    """

    def __init__(
        self,
        wheel_bodies: Mapping[str, object],
        tires: Mapping[str, TireModel],
        road: Road | None = None,
        friction_scale: float = 1.0,
        time_step: float = 1e-3,
        low_speed_damping_ratio: float = 0.5,
    ):
        if set(wheel_bodies) != set(tires):
            raise ValueError(f"wheel_bodies {sorted(wheel_bodies)} and tires {sorted(tires)} name different corners")
        if not time_step > 0.0:
            raise ValueError(f"time_step must be positive, got {time_step}")
        self.road = road if road is not None else FlatRoad()
        self.wheels: list[_Wheel] = []
        for corner, body in wheel_bodies.items():
            tire = tires[corner]
            side = corner_side(corner, tire.mount_side)
            tire = tire.variant(mount_side=side, friction_scale=tire.friction_scale * friction_scale)
            self.wheels.append(_Wheel(corner, body, tire, time_step, low_speed_damping_ratio))

    @property
    def corners(self) -> list[str]:
        """Corner names, in the order of the channels and the state."""
        return [w.corner for w in self.wheels]

    def channel_names(self) -> list[str]:
        """``<corner>_<quantity>_<unit>`` for every wheel (see :meth:`TireSystem.channel_names`)."""
        return [f"{w.corner}_{ch}" for w in self.wheels for ch in CHANNELS]

    def evaluate(
        self, kinematics: list, deflections: list[float], t: float = 0.0
    ) -> tuple[list, list[float], list[float]]:
        """Forces, channels and next deflections of every wheel.

        ``kinematics``: per wheel ``(X, V)``, the rows of its 3x4 pose ``[R | p]``
        in W (only the spin axis, column 1, and the centre, column 3, are read)
        and its spatial velocity ``[w, v]`` in W (``v`` of the wheel centre);
        ``t`` the time of that state (for a road that moves).
        Returns per wheel ``(tau_W, f_W, r_W)`` (moment and force in W at the
        contact point, and the contact point from the wheel centre in W) or
        ``None`` off the ground; the channels in :data:`CHANNELS` order per
        wheel; and the next deflection state.
        """
        road = self.road
        if road.time_varying:
            road.set_time(t)
        zoned = road.has_friction_zones
        forces: list = []
        channels: list[float] = []
        next_state: list[float] = []
        k = 0
        for wheel, (X, V) in zip(self.wheels, kinematics):
            u, v, fx_prev, fy_prev = deflections[k : k + DEFLECTIONS_PER_WHEEL]
            k += DEFLECTIONS_PER_WHEEL
            frame = contact_frame(X, V, road)
            fz = 0.0
            if frame is not None:
                fz, _, re = wheel.vertical.load(frame.loaded_radius, -frame.vz, frame.spin, fx_prev, fy_prev)
            if fz <= 0.0:
                # Off the ground: no force, and the patch deflections relax at once.
                if frame is None:
                    channels.extend((0.0,) * 8 + (0.0, math.nan, 0.0, wheel.free_radius))
                else:
                    channels.extend((0.0,) * 8 + (frame.inclination, frame.loaded_radius, frame.vx, wheel.free_radius))
                next_state.extend((0.0, 0.0, 0.0, 0.0))
                forces.append(None)
                continue
            if zoned:
                tire, c, props = wheel.at_friction(road.friction_scale(frame.point[0], frame.point[1]))
            else:
                tire, c, props = wheel.tire, wheel.c, wheel.load_properties
            omega = frame.spin
            gamma = frame.inclination
            vx = frame.vx
            vsx = vx - omega * re
            vsy = frame.vy
            kxk, kya, mux, muy = props(c, fz, gamma * wheel.m, wheel.pressure)
            u, v, kappa_mf, alpha_mf, w = wheel.slip.step(u, v, vx, vsx, vsy, fz, kxk, kya, mux, muy, gamma)
            Fx, Fy, Mz, Mx, My = tire.forces(fz, kappa_mf, alpha_mf, gamma, vx, wheel.pressure, w, omega * re)[:5]
            forces.append((frame.to_world(Mx, My, Mz), frame.to_world(Fx, Fy, fz), frame.r_wc))
            channels.extend((Fx, Fy, fz, Mz, Mx, My, kappa_mf, alpha_mf, gamma, frame.loaded_radius, vx, re))
            next_state.extend((u, v, Fx, Fy))
        return forces, channels, next_state


class TireSystem(LeafSystem):
    """Magic Formula tires for a set of wheel bodies, as one Drake LeafSystem.

    Parameters:
        plant: the finalized MultibodyPlant the wheel bodies belong to.
        wheel_bodies: corner name -> wheel body. Any subset of ``"fl", "fr",
            "rl", "rr"`` (or other names, e.g. the one wheel of a test rig).
        tires: corner name -> :class:`TireModel` (built from the axle's .tir
            file). At ``fl``/``rl`` the tire is mounted left, at ``fr``/``rr``
            right (mirrored when its file was fitted for the other side); other
            names keep the model's own mount side.
        road: the road surface (default: flat at z = 0).
        friction_scale: road friction relative to the fitted surface; scales
            LMUX and LMUY on top of any scale the models carry (1 dry; a wet
            pad is about 0.6-0.7).
        time_step: period of the update, s; must be the plant's time step for
            a discrete plant.
        low_speed_damping_ratio: damping ratio of the standstill wheel-tire
            mode below VXLOW (see :mod:`fst_drake.tires.transient`).

    Wheel body frames: origin at the wheel centre, y along the spin axis
    pointing to the car's left on both sides, positive spin rolling forward.

    Ports: inputs ``body_poses`` (from ``plant.get_body_poses_output_port()``)
    and ``body_spatial_velocities`` (``plant.get_body_spatial_velocities_output_port()``);
    outputs ``spatial_forces`` (to ``plant.get_applied_spatial_force_input_port()``)
    and ``channels`` (named by :meth:`channel_names`). With a plant that has
    sampled output ports the outputs are valid after ``Simulator.Initialize()``.
    """

    def __init__(
        self,
        plant: MultibodyPlant,
        wheel_bodies: Mapping[str, object],
        tires: Mapping[str, TireModel],
        road: Road | None = None,
        friction_scale: float = 1.0,
        time_step: float = 1e-3,
        low_speed_damping_ratio: float = 0.5,
    ):
        LeafSystem.__init__(self)
        self._set = TireSet(wheel_bodies, tires, road, friction_scale, time_step, low_speed_damping_ratio)
        if plant.time_step() > 0.0 and abs(plant.time_step() - time_step) > 1e-12:
            raise ValueError(f"time_step {time_step} must equal the plant's time step {plant.time_step()}")
        self._road = self._set.road
        self._time_step = float(time_step)
        self._wheels = self._set.wheels
        n = len(self._wheels)
        self._n = n
        self._nd = DEFLECTIONS_PER_WHEEL * n
        self._nf = _FORCE_PER_WHEEL * n
        self._nc = len(CHANNELS) * n
        self._sampled = bool(plant.time_step() > 0.0 and plant.has_sampled_output_ports())
        self._ext = []
        for wheel in self._wheels:
            ext = _ExternalForce()
            ext.body_index = wheel.body_index
            self._ext.append(ext)

        self._poses_port = self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self._velocities_port = self.DeclareAbstractInputPort(
            "body_spatial_velocities", AbstractValue.Make([SpatialVelocity()])
        )
        alloc_forces = lambda: AbstractValue.Make([_ExternalForce()])  # noqa: E731
        if self._sampled:
            # State: deflections | applied forces | channels, all computed in the update.
            self._state_index = self.DeclareDiscreteState(self._nd + self._nf + self._nc)
            self._memo_key: list[float] | None = None
            self._memo_forces: list = []
            self.DeclareAbstractOutputPort("spatial_forces", alloc_forces, self._forces_from_state, {self.xd_ticket()})
            self.DeclareVectorOutputPort(
                "channels", BasicVector(self._nc), self._channels_from_state, {self.xd_ticket()}
            )
            self.DeclareInitializationDiscreteUpdateEvent(self._update_sampled)
            self.DeclarePeriodicDiscreteUpdateEvent(self._time_step, 0.0, self._update_sampled)
        else:
            self._state_index = self.DeclareDiscreteState(self._nd)

            def allocate():
                return AbstractValue.Make(([], np.zeros(self._nc), np.zeros(self._nd)))

            self._step_cache = self.DeclareCacheEntry(
                "tire forces, channels and next deflections",
                ValueProducer(allocate=allocate, calc=self._calc_live),
                {self.all_input_ports_ticket(), self.xd_ticket()},
            )
            self.DeclareAbstractOutputPort(
                "spatial_forces", alloc_forces, self._forces_live, {self._step_cache.ticket()}
            )
            self.DeclareVectorOutputPort(
                "channels", BasicVector(self._nc), self._channels_live, {self._step_cache.ticket()}
            )
            self.DeclarePeriodicDiscreteUpdateEvent(self._time_step, 0.0, self._update_live)

    # -- public helpers ------------------------------------------------------------------
    @property
    def corners(self) -> list[str]:
        """Corner names, in the order of the channels and the state."""
        return [w.corner for w in self._wheels]

    @property
    def uses_sampled_plant_outputs(self) -> bool:
        """True if the plant has sampled output ports (the update computes the forces)."""
        return self._sampled

    def channel_names(self) -> list[str]:
        """Names of the ``channels`` output, ``<corner>_<quantity>_<unit>`` (e.g. ``fl_Fx_N``).

        Fx, Fy, Mz, Mx, My are in the tire's ISO-W axes (x forward along the
        wheel heading in the road plane, y left, z up along the road normal);
        Fz is the load (positive up); slip ratio and slip angle are the
        transient slips the Magic Formula was evaluated at; the contact speed is
        the forward speed of the contact centre.
        """
        return [f"{w.corner}_{ch}" for w in self._wheels for ch in CHANNELS]

    def tire(self, corner: str) -> TireModel:
        """The tire model in use at ``corner`` (mounted side and friction applied)."""
        for w in self._wheels:
            if w.corner == corner:
                return w.tire
        raise KeyError(corner)

    def set_deflections(self, context, deflections: np.ndarray | None = None) -> None:
        """Set the contact-patch deflection state (default zero: an unstrained tire).

        ``deflections`` has ``4 * len(corners)`` entries, per corner ``u, v`` (m)
        and the last ``Fx, Fy`` (N). Call before ``Simulator.Initialize()``.
        """
        value = context.get_discrete_state(self._state_index).value().copy()
        value[: self._nd] = 0.0 if deflections is None else np.asarray(deflections, dtype=float)
        context.SetDiscreteState(self._state_index, value)

    def refresh(self, context) -> None:
        """Recompute the stored forces from the plant state now in ``context`` (this system's context).

        Only needed with sampled plant outputs, and only outside a simulation
        (e.g. to read the tire forces at a state set by hand, for a static
        solution): the simulator does it itself at initialization and every
        step. With live plant outputs it does nothing.
        """
        if not self._sampled:
            return
        values = self.AllocateDiscreteVariables()
        self._update_sampled(context, values)
        context.SetDiscreteState(self._state_index, values.get_vector(self._state_index).CopyToVector())

    # -- the computation, shared by both modes ----------------------------------------------------
    def _evaluate(self, context, deflections: list[float]) -> tuple[list, list[float], list[float]]:
        """Forces (per wheel ``(tau_W, f_W, p_B)`` or ``None``), channels and next deflections."""
        poses = self._poses_port.Eval(context)
        velocities = self._velocities_port.Eval(context)
        # The state these inputs show is that of the step's end with sampled plant outputs.
        t = context.get_time() + (self._time_step if self._sampled else 0.0)
        kinematics = []
        for wheel in self._wheels:
            kinematics.append(
                (poses[wheel.index].GetAsMatrix34().tolist(), velocities[wheel.index].get_coeffs().tolist())
            )
        forces, channels, next_state = self._set.evaluate(kinematics, deflections, t)
        out = []
        for (X, _), f in zip(kinematics, forces):
            if f is None:
                out.append(None)
                continue
            r = f[2]
            r0, r1, r2 = X
            # Contact point in the wheel body frame: R_WB^T (C - p).
            p_B = (
                r0[0] * r[0] + r1[0] * r[1] + r2[0] * r[2],
                r0[1] * r[0] + r1[1] * r[1] + r2[1] * r[2],
                r0[2] * r[0] + r1[2] * r[1] + r2[2] * r[2],
            )
            out.append((f[0], f[1], p_B))
        return out, channels, next_state

    def _external_forces(self, forces: list) -> list:
        """The plant's force list for per-wheel ``(tau_W, f_W, p_B)`` (``None``: no contact).

        The ExternallyAppliedSpatialForce objects are reused from step to step
        (creating them is a measurable part of the step); that is safe because
        the output port copies them into the plant's input value at once.
        """
        out = []
        for ext, f in zip(self._ext, forces):
            if f is None:
                continue
            tau, fw, p_B = f
            ext.p_BoBq_B = p_B
            ext.F_Bq_W = SpatialForce(np.array((tau[0], tau[1], tau[2], fw[0], fw[1], fw[2])))
            out.append(ext)
        return out

    # -- live plant outputs: one cache entry read by both outputs and the update --------------------
    def _calc_live(self, context, abstract_value) -> None:
        deflections = context.get_discrete_state(self._state_index).value().tolist()
        forces, channels, next_state = self._evaluate(context, deflections)
        abstract_value.set_value((forces, np.array(channels), np.array(next_state)))

    def _forces_live(self, context, output) -> None:
        output.set_value(self._external_forces(self._step_cache.Eval(context)[0]))

    def _channels_live(self, context, output) -> None:
        output.SetFromVector(self._step_cache.Eval(context)[1])

    def _update_live(self, context, discrete_state) -> None:
        discrete_state.get_mutable_vector(self._state_index).SetFromVector(self._step_cache.Eval(context)[2])

    # -- sampled plant outputs: the update computes, the outputs read the state -----------------------
    def _update_sampled(self, context, discrete_state) -> None:
        deflections = context.get_discrete_state(self._state_index).value()[: self._nd].tolist()
        forces, channels, next_state = self._evaluate(context, deflections)
        flat = []
        for f in forces:
            if f is None:
                flat.extend((math.nan,) * _FORCE_PER_WHEEL)  # NaN marks "no contact"
            else:
                flat.extend(f[0])
                flat.extend(f[1])
                flat.extend(f[2])
        discrete_state.get_mutable_vector(self._state_index).SetFromVector(np.array(next_state + flat + channels))
        # Keep the plant-ready force list for the output, keyed by exactly these numbers.
        self._memo_key = flat
        self._memo_forces = self._external_forces(forces)

    def _forces_from_state(self, context, output) -> None:
        flat = context.get_discrete_state(self._state_index).value()[self._nd : self._nd + self._nf].tolist()
        if flat != self._memo_key:
            # Another context, or a state set by hand: rebuild from the state (NaN never compares equal,
            # so a wheel off the ground forces a rebuild; that costs a few microseconds).
            forces = []
            for i in range(self._n):
                f = flat[i * _FORCE_PER_WHEEL : (i + 1) * _FORCE_PER_WHEEL]
                forces.append(None if math.isnan(f[0]) else (f[0:3], f[3:6], f[6:9]))
            self._memo_key = flat
            self._memo_forces = self._external_forces(forces)
        output.set_value(self._memo_forces)

    def _channels_from_state(self, context, output) -> None:
        output.SetFromVector(context.get_discrete_state(self._state_index).value()[self._nd + self._nf :])
