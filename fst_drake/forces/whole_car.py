"""Every per-step force on the car in one Drake system: one state read, one generalized-force vector.

The tires, coilovers, anti-roll bars and heave springs, brakes, motors and the
driveshafts' reaction all act every plant step and depend on the plant state
(and on the driver's pedals). Run as separate ``LeafSystem`` s they cost one
Python callback each per step (and one per output port read), each reading the
plant state again, and more than the physics itself. :class:`WholeCarForces`
runs them as one computation at the plant's step:

- it reads the plant state ``x`` once (and the driver's controls, the aero
  system's held force and the battery's power limits, all served by Drake in C++);
- the wheels' poses and velocities follow from ``x`` with plain arithmetic: the
  uprights are free bodies whose origin is the wheel centre, and each wheel
  turns about a fixed axis in its upright, so no plant query is needed;
- every force goes into one generalized-force vector: a wrench on a wheel acts
  on its upright's six floating DOFs (moment about the wheel centre and force,
  both in W: Drake's quaternion floating joint takes exactly those) and on the
  spin DOF (the moment's component about the spin axis); the aero force likewise
  on the chassis's six;
- the motor torques and the powertrain's channels are discrete state, sent to
  the plant, the battery and the loggers by state output ports, which Drake
  serves without calling back into Python.

The physics stays in its own modules (:class:`~fst_drake.tires.tire_system.TireSet`,
:class:`~fst_drake.forces.suspension.SuspensionModel`,
:class:`~fst_drake.forces.brakes.BrakeModel`,
:class:`~fst_drake.forces.powertrain.PowertrainSystem` 's ``compute``); this module
gathers the state for them and scatters their forces.

Timing: the same as the separate systems, step for step (the car's plant has
live output ports). At step n the plant pulls ``generalized_force``, computed
from x_n in one cache entry (tires, suspension, brakes about their anchors, the
driveshaft reaction of the motor torques in the state, the aero force held in
the aero system's state); the periodic update at the same instant reads that
cache entry (no second computation) to advance the tire deflections and brake
anchors, and runs the motor controller on x_n, whose torques the plant gets at
the next step (an inverter's one-period lag, as before). So one plant step is
two calls into Python: the force output and the update.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce_
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer

from fst_drake.forces.brakes import CHANNELS as BRAKE_CHANNELS
from fst_drake.forces.brakes import BrakeModel, spin_inertias
from fst_drake.forces.compiled_powertrain import compile_powertrain
from fst_drake.forces.compiled_suspension import compile_suspension
from fst_drake.forces.drive_reaction import add_reaction
from fst_drake.forces.suspension import SuspensionModel
from fst_drake.plant.layout import CORNERS
from fst_drake.tires.compiled import N_FORCE, compile_tires
from fst_drake.tires.tire_system import DEFLECTIONS_PER_WHEEL, TireSet

__all__ = ["WholeCarForces", "CONTROLS"]

# The ``controls`` input: the driver's outputs in this order.
CONTROLS = ("steering_wheel_rad", "throttle", "brake_pedal_N")

_ExternalForce = ExternallyAppliedSpatialForce_[float]


def _rotate(qw: float, qx: float, qy: float, qz: float, u) -> tuple[float, float, float]:
    """R(q) u for a quaternion q the plant keeps only nearly unit (normalised here, as Drake does for poses)."""
    s = 2.0 / (qw * qw + qx * qx + qy * qy + qz * qz)
    ux, uy, uz = u
    xx, yy, zz = qx * qx * s, qy * qy * s, qz * qz * s
    xy, xz, yz = qx * qy * s, qx * qz * s, qy * qz * s
    wx, wy, wz = qw * qx * s, qw * qy * s, qw * qz * s
    return (
        (1.0 - yy - zz) * ux + (xy - wz) * uy + (xz + wy) * uz,
        (xy + wz) * ux + (1.0 - xx - zz) * uy + (yz - wx) * uz,
        (xz - wy) * ux + (yz + wx) * uy + (1.0 - xx - yy) * uz,
    )


class _WheelPath:
    """Where one wheel's state is in x and where its forces go in the generalized forces."""

    def __init__(self, car, corner: str):
        lay = car.layout
        ci = car.corners[corner]
        self.q0 = lay.upright_q[corner]  # upright [qw qx qy qz x y z]: its origin is the wheel centre
        self.w0 = ci.upright.floating_velocities_start_in_v()  # upright [w, v] in the generalized forces
        self.v0 = lay.nq + self.w0  # ... and in x
        self.spin_v = lay.wheel_spin_v[corner]
        self.spin_q = lay.wheel_spin_q[corner]
        self.spin_dof = lay.wheel_spin_vdof[corner]
        self.axis_U = tuple(float(a) for a in ci.geometry.R_wheel[:, 1])  # spin axis in the upright frame
        self.R_UH = np.array(ci.geometry.R_wheel, dtype=float)  # hub frame in the upright
        self.body_index = ci.wheel.index()

    def kinematics(self, x: list[float]) -> tuple[list, list, tuple[float, float, float]]:
        """The wheel's pose rows (spin-axis and centre columns filled) and spatial velocity, and the spin axis, in W."""
        q0 = self.q0
        a0, a1, a2 = _rotate(x[q0], x[q0 + 1], x[q0 + 2], x[q0 + 3], self.axis_U)
        v0 = self.v0
        spin = x[self.spin_v]
        X = [[0.0, a0, 0.0, x[q0 + 4]], [0.0, a1, 0.0, x[q0 + 5]], [0.0, a2, 0.0, x[q0 + 6]]]
        V = [x[v0] + spin * a0, x[v0 + 1] + spin * a1, x[v0 + 2] + spin * a2, x[v0 + 3], x[v0 + 4], x[v0 + 5]]
        return X, V, (a0, a1, a2)

    def rotation(self, x) -> np.ndarray:
        """R_WB of the wheel body (the spin angle included), for drawing."""
        from pydrake.common.eigen_geometry import Quaternion
        from pydrake.math import RotationMatrix

        q = np.asarray(x[self.q0 : self.q0 + 4], dtype=float)
        R_WU = RotationMatrix(Quaternion(q / np.linalg.norm(q))).matrix()
        return R_WU @ self.R_UH @ RotationMatrix.MakeYRotation(float(x[self.spin_q])).matrix()

    def add_wrench(self, tau: list[float], axis, m_W, f_W, r_W) -> None:
        """Add a wrench on the wheel: moment ``m_W`` and force ``f_W`` at ``r_W`` from the centre (W)."""
        fx, fy, fz = f_W
        rx, ry, rz = r_W
        mx = m_W[0] + ry * fz - rz * fy
        my = m_W[1] + rz * fx - rx * fz
        mz = m_W[2] + rx * fy - ry * fx
        w0 = self.w0
        tau[w0] += mx
        tau[w0 + 1] += my
        tau[w0 + 2] += mz
        tau[w0 + 3] += fx
        tau[w0 + 4] += fy
        tau[w0 + 5] += fz
        tau[self.spin_dof] += axis[0] * mx + axis[1] * my + axis[2] * mz


class WholeCarForces(LeafSystem):
    """Tires, suspension, brakes, motors and drive reaction (and the held aero force) of the car, as one system.

    Parameters:
        car: the built car (:class:`fst_drake.plant.builder.CarModel`).
        tire_set: the four wheels' tires and the road (:class:`TireSet`, corners in ``CORNERS`` order).
        powertrain: the car's :class:`~fst_drake.forces.powertrain.PowertrainSystem` (used
            for its controller arithmetic only, not added to the diagram), or None.
        aero_point_C: where the aero force acts (chassis coordinates; with an aero
            map its x comes from the aero state), to take the force in through an
            ``aero_state`` input (the aero system's ``state``); None: no aero input.
        battery: the car's :class:`~fst_drake.forces.battery_system.BatterySystem` (for its
            arithmetic only, not added to the diagram; its state of charge and power limits are
            this system's state, updated at the same instant as the separate system updates
            them), or None.
        compiled_tires: use the numba-compiled tires (:mod:`fst_drake.tires.compiled`),
            suspension (:mod:`fst_drake.forces.compiled_suspension`) and motor controller with
            the battery (:mod:`fst_drake.forces.compiled_powertrain`) where they apply; False:
            always the Python models.

    Input ports: ``plant_state``, ``controls`` (steering-wheel angle rad, throttle
    0..1, brake pedal N), and as declared ``aero_state``.
    Output ports: ``generalized_force`` (nv, to the plant's applied generalized
    force), ``tire_channels``, ``suspension_channels``, ``brake_channels`` (from
    the step's cache entry); with a powertrain ``wheel_torques`` (to the plant's
    actuation) and ``powertrain_channels`` (state output ports); with a battery
    ``battery_channels`` and ``battery_limits_W``; and
    ``tire_spatial_forces`` (the tire forces as the plant's spatial-force list,
    only for drawing, e.g. the live view).
    """

    def __init__(
        self,
        car,
        tire_set: TireSet,
        powertrain=None,
        aero_point_C=None,
        battery=None,
        compiled_tires: bool = True,
    ):
        super().__init__()
        lay = car.layout
        v = car.vehicle
        self._nv = lay.nv
        self._dt = float(car.time_step)
        if tire_set.corners != list(CORNERS):
            raise ValueError(f"the tire set must have the corners {CORNERS}, got {tire_set.corners}")
        self._tires = tire_set
        self._wheels = [_WheelPath(car, c) for c in CORNERS]
        # The tires compiled with numba where that applies (flat road, numba installed), else None:
        # the Python path, the same numbers (tests/tires/test_compiled_tires.py).
        self._compiled = compile_tires(tire_set, self._wheels) if compiled_tires else None
        self._susp = SuspensionModel(car)
        self._susp_compiled = compile_suspension(self._susp) if compiled_tires else None
        self._brakes = BrakeModel(lay, v.brakes, spin_inertias(car), car.time_step) if v.brakes is not None else None
        self._pt = powertrain
        self._reaction = []
        if powertrain is not None and v.powertrain.mount == "inboard":  # hub motors react on the upright themselves
            for c in powertrain.driven_corners:
                ci = car.corners[c]
                axis = tuple(float(a) for a in ci.geometry.R_wheel[:, 1])
                self._reaction.append((lay.upright_q[c], axis, ci.upright.floating_velocities_start_in_v()))
        self._chassis_q = lay.chassis_q[0]
        self._chassis_w0 = lay.chassis_v[0] - lay.nq

        # Internal state: tire deflections | brake anchors (4).
        self._nd = DEFLECTIONS_PER_WHEEL * len(CORNERS)
        self._x_port = self.DeclareVectorInputPort("plant_state", lay.nq + lay.nv)
        self._controls_port = self.DeclareVectorInputPort("controls", len(CONTROLS))
        self._aero_port = None
        if aero_point_C is not None:
            self._aero_port = self.DeclareVectorInputPort("aero_state", 9)
            self._aero_point = tuple(float(a) for a in aero_point_C)
        # One memory group (what no port serves): tire deflections | brake anchors (4) | with a
        # powertrain its torque-vectoring integral, traction-control integrals and acceleration
        # estimate | with a battery its state of charge. The groups the ports serve follow it.
        self._no_brake_channels = np.zeros(len(BRAKE_CHANNELS))
        self._i_pt = self._nd + 4
        self._i_soc = self._i_pt
        memory = [0.0] * (self._nd + 4)
        if powertrain is not None:
            n, n_ch = powertrain.state_layout
            self._n_pt = n
            memory += [0.0] * (1 + n + 2)
            self._i_soc = self._i_pt + 1 + n + 2
        self._battery = battery
        if battery is not None:
            soc0 = battery.battery.initial_soc
            memory.append(soc0)
        # The controller and battery compiled (numba installed), else None: the Python path, the same
        # numbers (tests/forces/test_compiled_powertrain.py).
        self._pt_compiled = None
        if powertrain is not None and compiled_tires:
            self._pt_compiled = compile_powertrain(powertrain, battery)
        self._no_limits = np.zeros(2)  # the compiled step's limits without a battery (never read)
        self._no_head = np.zeros(0)
        self._internal = self.DeclareDiscreteState(np.array(memory))
        if powertrain is not None:
            self._torques = self.DeclareDiscreteState(n)  # torque at each driven wheel, N m, sent next step
            self._pt_channels = self.DeclareDiscreteState(n_ch)
        if battery is not None:
            self._limits = self.DeclareDiscreteState(np.array(battery.battery.power_limits(soc0)))
        if self._pt_compiled is not None:  # the groups the compiled update writes, as plain ints (the fastest)
            self._pt_groups = (
                int(self._internal),
                int(self._torques),
                int(self._pt_channels),
                int(self._limits) if battery is not None else -1,
            )
        self._cache = self.DeclareCacheEntry(
            "the step's forces and channels",
            ValueProducer(allocate=lambda: AbstractValue.Make(()), calc=self._calc_step),
            {self.all_input_ports_ticket(), self.xd_ticket()},
        )
        ticket = {self._cache.ticket()}
        self.DeclareVectorOutputPort("generalized_force", lay.nv, self._out_force, ticket)
        sizes = (len(tire_set.channel_names()), len(self._susp.channel_names()), len(BRAKE_CHANNELS))
        for i, (name, size) in enumerate(zip(("tire_channels", "suspension_channels", "brake_channels"), sizes)):
            self.DeclareVectorOutputPort(name, BasicVector(size), self._out_channels(i + 1), ticket)
        if powertrain is not None:
            self.DeclareStateOutputPort("wheel_torques", self._torques)
            self.DeclareStateOutputPort("powertrain_channels", self._pt_channels)
        if battery is not None:
            self.DeclareStateOutputPort("battery_limits_W", self._limits)
            self.DeclareVectorOutputPort(
                "battery_channels", len(battery.channel_names()), self._out_battery, {self.xd_ticket()}
            )
        self.DeclareAbstractOutputPort(
            "tire_spatial_forces", lambda: AbstractValue.Make([_ExternalForce()]), self._calc_spatial, ticket
        )
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self.DeclarePeriodicDiscreteUpdateEvent(self._dt, 0.0, self._update)

    # -- names -------------------------------------------------------------------------------------
    def channel_names(self, group: str) -> list[str]:
        """The names of one channel output (``tire``, ``suspension``, ``brake``, ``powertrain``)."""
        if group == "tire":
            return self._tires.channel_names()
        if group == "suspension":
            return self._susp.channel_names()
        if group == "brake":
            return list(BRAKE_CHANNELS)
        if group == "powertrain":
            return self._pt.channel_names() if self._pt is not None else []
        if group == "battery":
            return self._battery.channel_names() if self._battery is not None else []
        raise KeyError(group)

    @property
    def has_brakes(self) -> bool:
        return self._brakes is not None

    @property
    def has_powertrain(self) -> bool:
        return self._pt is not None

    @property
    def has_reaction(self) -> bool:
        """True when the motors sit in the chassis (their reaction goes through the driveshafts)."""
        return bool(self._reaction)

    @property
    def tire_set(self) -> TireSet:
        return self._tires

    # -- the step ----------------------------------------------------------------------------------
    def _calc_step(self, context, value) -> None:
        """Everything that acts at this step, from x_n: (force, tire, suspension, brake channels, tire forces,
        next internal state, the plant state, the controls)."""
        xa = self._x_port.Eval(context)
        x = xa.tolist()
        controls = self._controls_port.Eval(context).tolist()
        pedal = controls[2]
        internal = context.get_discrete_state(self._internal).value()

        # Tires: poses from the state, forces onto the uprights' and wheels' DOFs.
        compiled = self._compiled
        if compiled is not None:
            tau = np.zeros(self._nv)
            compiled.evaluate(xa, internal, tau)
            tire_ch = compiled.channels.copy()
            deflections = compiled.next_deflections.copy()
            forces = compiled.forces.copy()
        else:
            tau = [0.0] * self._nv
            kin = [w.kinematics(x) for w in self._wheels]
            forces, tire_ch, deflections = self._tires.evaluate(
                [(X, V) for X, V, _ in kin], internal[: self._nd].tolist(), context.get_time()
            )
            for wheel, (_, _, axis), f in zip(self._wheels, kin, forces):
                if f is not None:
                    wheel.add_wrench(tau, axis, f[0], f[1], f[2])

        if self._susp_compiled is not None and compiled is not None:  # tau is an array: the compiled twin
            self._susp_compiled.evaluate(xa, tau)
            susp_ch = self._susp_compiled.channels.copy()
        else:
            susp_ch = self._susp.evaluate(x, tau)

        b = self._brakes
        if b is not None and pedal > 0.0:
            torques, anchors, pressures = b.step(xa, internal[self._nd : self._i_pt], pedal)
            for dof, t in zip(b.ivdof.tolist(), torques.tolist()):
                tau[dof] += t
            brake_ch = np.concatenate((pressures, torques, pressures * b.tpp))
        else:  # off the pedal: no pressure, no torque, the anchors follow the wheels (as BrakeModel.step)
            anchors = xa[b.iq] if b is not None else internal[self._nd : self._i_pt]
            brake_ch = self._no_brake_channels

        if self._aero_port is not None:
            self._add_aero(x, self._aero_port.Eval(context).tolist(), tau)
        if self._reaction:  # the motor torques the plant gets at this step
            # Inboard motors: each wheel's drive torque back onto its upright, off the chassis (as
            # DriveshaftReaction and the load analysis do it).
            torques = context.get_discrete_state(self._torques).value().tolist()
            add_reaction(tau, x, self._reaction, torques, self._chassis_w0)
        value.set_value(
            (
                np.asarray(tau, dtype=float),
                np.asarray(tire_ch, dtype=float),
                np.array(susp_ch),
                brake_ch,
                forces,
                np.concatenate((deflections, anchors)),
                xa,
                controls,
            )
        )

    def _add_aero(self, x: list[float], aero: list[float], tau: list[float]) -> None:
        """The aero force (W) at its point on the chassis, onto the chassis's floating DOFs."""
        q = self._chassis_q
        point = (aero[6], self._aero_point[1], self._aero_point[2])
        rx, ry, rz = _rotate(x[q], x[q + 1], x[q + 2], x[q + 3], point)
        fx, fy, fz = aero[0], aero[1], aero[2]
        w0 = self._chassis_w0
        tau[w0] += ry * fz - rz * fy
        tau[w0 + 1] += rz * fx - rx * fz
        tau[w0 + 2] += rx * fy - ry * fx
        tau[w0 + 3] += fx
        tau[w0 + 4] += fy
        tau[w0 + 5] += fz

    def _out_force(self, context, output) -> None:
        output.SetFromVector(self._cache.Eval(context)[0])

    def _out_channels(self, i: int):
        def calc(context, output) -> None:
            output.SetFromVector(self._cache.Eval(context)[i])

        return calc

    def _initialize(self, context, discrete_state) -> None:
        memory = context.get_discrete_state(self._internal).value().copy()
        if self._brakes is not None:  # the brakes start unloaded: anchors at the spin angles
            memory[self._nd : self._i_pt] = self._x_port.Eval(context)[self._brakes.iq]
        self._control(context, discrete_state, memory, integrate=False)
        discrete_state.get_mutable_vector(self._internal).SetFromVector(memory)

    def _update(self, context, discrete_state) -> None:
        cpt = self._pt_compiled
        if cpt is not None:  # the whole update in one compiled call, on the state in place
            step = self._cache.Eval(context)
            steer, throttle, pedal = step[7]
            dv = discrete_state
            g = self._pt_groups
            cpt.kernel(
                step[6],
                steer,
                throttle,
                pedal,
                step[5],
                dv.get_mutable_value(g[0]),
                dv.get_mutable_value(g[1]),
                dv.get_mutable_value(g[2]),
                self._no_limits if g[3] < 0 else dv.get_mutable_value(g[3]),
                self._dt,
                True,
                self._i_pt,
                self._i_soc,
                cpt.P,
                cpt.T,
                cpt.I,
            )
            return
        memory = context.get_discrete_state(self._internal).value().copy()
        memory[: self._i_pt] = self._cache.Eval(context)[5]
        self._control(context, discrete_state, memory, integrate=True)
        discrete_state.get_mutable_vector(self._internal).SetFromVector(memory)

    def _control(self, context, discrete_state, memory: np.ndarray, integrate: bool) -> None:
        """The motor controller on x_n: the torques for the next step and its channels into their
        groups, its memory (and the battery's charge) into ``memory``."""
        pt = self._pt
        if pt is None:
            return
        step = self._cache.Eval(context)  # the step's plant state and controls, read once
        steer, throttle, pedal = step[7]
        cpt = self._pt_compiled
        if cpt is not None:
            # Drake presets discrete_state to the state before the update; the compiled step reads
            # the old channels and limits there and writes the new ones (the memory is ``memory``).
            g = self._pt_groups
            cpt.step(
                step[6],
                steer,
                throttle,
                pedal,
                self._no_head,
                memory,
                discrete_state.get_mutable_value(g[1]),
                discrete_state.get_mutable_value(g[2]),
                self._no_limits if g[3] < 0 else discrete_state.get_mutable_value(g[3]),
                self._dt,
                integrate,
                self._i_pt,
                self._i_soc,
            )
            return
        limits = None
        if self._battery is not None:
            limits = context.get_discrete_state(self._limits).value()  # the limits before this update
            if integrate:
                # The battery's update at this instant: the charge drawn by the torques of the step
                # now ending (the powertrain channels before this update), the limits at the new charge.
                soc_new, limits_new = self._battery.step(
                    memory[self._i_soc], context.get_discrete_state(self._pt_channels).value()
                )
                memory[self._i_soc] = soc_new
                discrete_state.get_mutable_vector(self._limits).SetFromVector(limits_new)
        n = self._n_pt
        i = self._i_pt
        out, tv_int, tc_int = pt.compute(
            step[6],
            throttle,
            pedal,
            steer,
            float(memory[i]),
            tuple(memory[i + 1 : i + 1 + n].tolist()),
            self._dt if integrate else 0.0,
            ax_state=(float(memory[i + 1 + n]), float(memory[i + 2 + n])),
            power_limits_W=limits,
        )
        discrete_state.get_mutable_vector(self._torques).SetFromVector(out[:n])
        discrete_state.get_mutable_vector(self._pt_channels).SetFromVector(out[n:])
        memory[i] = tv_int
        memory[i + 1 : i + 1 + n] = tc_int
        memory[i + 1 + n : i + 3 + n] = pt.last_ax_state

    def _out_battery(self, context, output) -> None:
        soc = float(context.get_discrete_state(self._internal).value()[self._i_soc])
        pt_channels = context.get_discrete_state(self._pt_channels).value()
        limits = context.get_discrete_state(self._limits).value()
        if self._pt_compiled is not None:
            self._pt_compiled.battery_channels(soc, pt_channels, limits, output.get_mutable_value())
            return
        output.SetFromVector(self._battery.channels(soc, pt_channels, limits))

    # -- the tire forces as spatial forces, on demand ----------------------------------------------------
    def _calc_spatial(self, context, output) -> None:
        """The tire forces as ExternallyAppliedSpatialForce at the contact points (for drawing, not for the plant)."""
        x = self._x_port.Eval(context)
        out = []
        forces = self._cache.Eval(context)[4]
        if isinstance(forces, np.ndarray):  # the compiled tires' rows: NaN off the ground
            rows = [forces[N_FORCE * k : N_FORCE * (k + 1)] for k in range(len(self._wheels))]
            forces = [None if np.isnan(r[0]) else (r[0:3], r[3:6], r[6:9]) for r in rows]
        for wheel, f in zip(self._wheels, forces):
            if f is None:
                continue
            m, fw, r = f
            ext = _ExternalForce()
            ext.body_index = wheel.body_index
            ext.p_BoBq_B = wheel.rotation(x).T @ np.asarray(r)
            ext.F_Bq_W = SpatialForce(np.asarray(m), np.asarray(fw))
            out.append(ext)
        output.set_value(out)
