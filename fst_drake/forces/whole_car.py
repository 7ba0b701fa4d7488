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
- what it must remember from step to step (tire deflections, brake anchors, the
  motor controller's integrals, the state of charge, the torques for the next
  step) it hands to a zero-order hold beside it, which gives it back at the next
  step; a demultiplexer hands the parts of its one output to the plant, the hold
  and the loggers. Both are Drake's, in C++.

The physics stays in its own modules (:class:`~fst_drake.tires.tire_system.TireSet`,
:class:`~fst_drake.forces.suspension.SuspensionModel`,
:class:`~fst_drake.forces.brakes.BrakeModel`,
:class:`~fst_drake.forces.powertrain.PowertrainSystem` 's ``compute``); this module
gathers the state for them and scatters their forces.

Timing: the same as the separate systems, step for step (the car's plant has
live output ports). At step n the plant pulls ``generalized_force``, computed
from x_n and the held memory in one call (tires, suspension, brakes about their
anchors, the driveshaft reaction of the motor torques held, the aero force held
in the aero system's state); at the same instant the hold samples the next
memory from the same output (no second computation): the tire deflections and
brake anchors advanced, the battery's charge after this step's torques, and the
motor controller run on x_n, whose torques the plant gets at the next step (an
inverter's one-period lag, as before). So one plant step is one call into
Python. In a fresh context the hold's flag is 0 and the memory is the car's
initial one (no deflection, brakes unloaded, the battery file's charge, the
controller's answer to the first state), as a Drake initialization event would set it.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce_
from pydrake.systems.framework import Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import Demultiplexer, Multiplexer, ZeroOrderHold

from fst_drake.forces.brakes import CHANNELS as BRAKE_CHANNELS
from fst_drake.forces.brakes import BrakeModel, spin_inertias
from fst_drake.forces.compiled_powertrain import compile_powertrain
from fst_drake.forces.compiled_suspension import compile_suspension
from fst_drake.forces.compiled_wrenches import compiled_aero, compiled_reaction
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


def _spans(parts: list[tuple[str, int]]) -> tuple[dict[str, tuple[int, int]], int]:
    """Where each of the named ``parts`` (name, size) of a vector laid end to end starts and ends, and its size."""
    spans, at = {}, 0
    for name, size in parts:
        spans[name] = (at, at + size)
        at += size
    return spans, at


class _WholeCarCore(LeafSystem):
    """The computation of :class:`WholeCarForces`: one output ``step``, no state of its own.

    Input port: ``inputs``, the parts of :attr:`input_parts` joined: ``plant_state``,
    ``controls``, as declared ``aero_state``, and ``held`` (the memory the zero-order
    hold beside it keeps, :attr:`memory_size`).
    Output ports: ``step`` (the step vector, :meth:`parts` says where each part is)
    and ``tire_spatial_forces`` (for drawing), ``battery_channels`` with a battery.
    """

    def __init__(self, car, tire_set, powertrain, aero_point_C, battery, compiled_tires):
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
        # The aero and reaction sums compiled too, with the compiled tires (the same numbers).
        self._aero_kernel = compiled_aero() if self._compiled is not None else None
        self._reaction_kernel = compiled_reaction() if self._compiled is not None and self._reaction else None
        if self._reaction_kernel is not None:
            self._reaction_arrays = (
                np.array([r[0] for r in self._reaction], dtype=np.int64),
                np.array([r[1] for r in self._reaction], dtype=float),
                np.array([r[2] for r in self._reaction], dtype=np.int64),
                int(self._chassis_w0),
            )
        self._no_brake_channels = np.zeros(len(BRAKE_CHANNELS))
        self._battery = battery
        # The motor controller and battery compiled (numba installed), else None: the Python path, the
        # same numbers (tests/forces/test_compiled_powertrain.py).
        self._pt_compiled = None
        if powertrain is not None and compiled_tires:
            self._pt_compiled = compile_powertrain(powertrain, battery)
        self._no_limits = np.zeros(2)  # the compiled step's limits without a battery (never read)
        self._no_head = np.zeros(0)  # the compiled step's head: the deflections and anchors are set already

        # The memory (without the hold's flag): tire deflections | brake anchors (4) | with a
        # powertrain its torque-vectoring integral, traction-control integrals and acceleration
        # estimate | with a battery its state of charge || with a powertrain the wheel torques the
        # plant gets and its channels | with a battery its power limits.
        self._nd = DEFLECTIONS_PER_WHEEL * len(CORNERS)
        self._i_pt = self._nd + 4
        self._i_soc = self._i_pt
        memory = [0.0] * (self._nd + 4)
        n = n_ch = 0
        if powertrain is not None:
            n, n_ch = powertrain.state_layout
            memory += [0.0] * (1 + n + 2)
            self._i_soc = self._i_pt + 1 + n + 2
        self._n_pt = n
        if battery is not None:
            soc0 = battery.battery.initial_soc
            memory.append(soc0)
        self._n_internal = len(memory)
        self._s_torques = slice(len(memory), len(memory) + n)
        memory += [0.0] * n
        self._s_pt_ch = slice(len(memory), len(memory) + n_ch)
        memory += [0.0] * n_ch
        limits0 = list(battery.battery.power_limits(soc0)) if battery is not None else []
        self._s_limits = slice(len(memory), len(memory) + len(limits0))
        memory += limits0
        self._default = np.array(memory)  # the memory a fresh context starts from
        self.memory_size = 1 + len(memory)  # the hold's: a flag (0 in a fresh context, then 1) first

        # The step vector's parts, in order: (name, size).
        n_tire_ch = len(tire_set.channel_names())
        self._parts = [
            ("generalized_force", lay.nv),
            ("next_memory", self.memory_size),
            ("internal", self._n_internal),
            ("wheel_torques", n),
            ("powertrain_channels", n_ch),
            ("battery_limits_W", len(limits0)),
            ("tire_channels", n_tire_ch),
            ("suspension_channels", len(self._susp.channel_names())),
            ("brake_channels", len(BRAKE_CHANNELS)),
            ("tire_forces", N_FORCE * len(CORNERS)),
        ]
        self._at, self._n_step = _spans(self._parts)

        # One input, its parts in this order (a multiplexer beside it joins them in C++: one read a
        # step instead of four): the plant state, the controls, as declared the aero state, the memory.
        nx = lay.nq + lay.nv
        self._has_aero = aero_point_C is not None
        if self._has_aero:
            self._aero_point = tuple(float(a) for a in aero_point_C)
        self.input_parts = [("plant_state", nx), ("controls", len(CONTROLS))]
        self.input_parts += [("aero_state", 9)] if self._has_aero else []
        self.input_parts += [("held", self.memory_size)]
        self._in, n_inputs = _spans(self.input_parts)
        self._inputs_port = self.DeclareVectorInputPort("inputs", n_inputs)
        self._step_port = self.DeclareVectorOutputPort("step", self._n_step, self._calc_step)
        if battery is not None:
            self.DeclareVectorOutputPort(
                "battery_channels",
                len(battery.channel_names()),
                self._out_battery,
                {self.all_input_ports_ticket()},
            )
        self.DeclareAbstractOutputPort(
            "tire_spatial_forces",
            lambda: AbstractValue.Make([_ExternalForce()]),
            self._calc_spatial,
            {self.all_input_ports_ticket()},
        )

    def parts(self) -> list[tuple[str, int]]:
        """The step vector's parts, in order: (name, size); size 0: not on this car."""
        return list(self._parts)

    # -- the step ----------------------------------------------------------------------------------
    def _calc_step(self, context, output) -> None:
        """Everything at this step from x_n and the held memory: the generalized forces, the next
        memory (for the hold), the memory in force now, the channels and the drawn tire forces."""
        inputs = self._inputs_port.Eval(context)
        at = self._in
        xa = inputs[at["plant_state"][0] : at["plant_state"][1]]
        controls = inputs[at["controls"][0] : at["controls"][1]].tolist()
        held = inputs[at["held"][0] : at["held"][1]]
        # A fresh context (the flag 0): the memory at the first step, as a car standing ready.
        memory = held[1:] if held[0] != 0.0 else self._initial_memory(xa, controls)
        internal = memory[: self._n_internal]
        pedal = controls[2]
        compiled = self._compiled
        x = None if compiled is not None else xa.tolist()  # plain floats for the Python models

        # Tires: poses from the state, forces onto the uprights' and wheels' DOFs.
        if compiled is not None:
            tau = np.zeros(self._nv)
            compiled.evaluate(xa, internal, tau)
            tire_ch = compiled.channels
            deflections = compiled.next_deflections
            forces = compiled.forces
        else:
            tau = [0.0] * self._nv
            kin = [w.kinematics(x) for w in self._wheels]
            rows, tire_ch, deflections = self._tires.evaluate(
                [(X, V) for X, V, _ in kin], internal[: self._nd].tolist(), context.get_time()
            )
            for wheel, (_, _, axis), f in zip(self._wheels, kin, rows):
                if f is not None:
                    wheel.add_wrench(tau, axis, f[0], f[1], f[2])
            forces = np.concatenate(
                [np.full(N_FORCE, np.nan) if f is None else np.concatenate([np.ravel(a) for a in f]) for f in rows]
            )

        if self._susp_compiled is not None and compiled is not None:  # tau is an array: the compiled twin
            self._susp_compiled.evaluate(xa, tau)
            susp_ch = self._susp_compiled.channels
        else:
            susp_ch = self._susp.evaluate(x if x is not None else xa.tolist(), tau)

        b = self._brakes
        if b is not None and pedal > 0.0:
            torques, anchors, pressures = b.step(xa, internal[self._nd : self._i_pt], pedal)
            for dof, t in zip(b.ivdof.tolist(), torques.tolist()):
                tau[dof] += t
            brake_ch = np.concatenate((pressures, torques, pressures * b.tpp))
        else:  # off the pedal: no pressure, no torque, the anchors follow the wheels (as BrakeModel.step)
            anchors = xa[b.iq] if b is not None else internal[self._nd : self._i_pt]
            brake_ch = self._no_brake_channels

        if self._has_aero:
            aero = inputs[at["aero_state"][0] : at["aero_state"][1]]
            if self._aero_kernel is not None and compiled is not None:  # tau an array
                p = self._aero_point
                self._aero_kernel(xa, aero, tau, self._chassis_q, self._chassis_w0, p[1], p[2])
            else:
                self._add_aero(x, aero.tolist(), tau)
        if self._reaction:  # the motor torques the plant gets at this step
            # Inboard motors: each wheel's drive torque back onto its upright, off the chassis (as
            # DriveshaftReaction and the load analysis do it).
            torques = memory[self._s_torques]
            if self._reaction_kernel is not None and compiled is not None:  # tau an array
                self._reaction_kernel(xa, torques, tau, *self._reaction_arrays)
            else:
                add_reaction(tau, x, self._reaction, torques.tolist(), self._chassis_w0)

        nxt = self._next_memory(xa, controls, memory, deflections, anchors)
        output.SetFromVector(
            np.concatenate(
                (tau, nxt, memory, np.asarray(tire_ch, dtype=float), susp_ch, brake_ch, np.asarray(forces, float))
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

    def _initial_memory(self, xa: np.ndarray, controls: list[float]) -> np.ndarray:
        """The memory at the first step: no tire deflection, the brakes unloaded (anchors at the spin
        angles), the state of charge and limits of the battery file, the motor controller's answer
        to the first state and the driver's first command (nothing integrated). (An initialization
        event, as this memory once was, saw the driver's state before the driver's own first answer:
        zero torque at the first step of a lap event; a difference of 2e-5 in the autocross's lap.)"""
        memory = self._default.copy()
        if self._brakes is not None:
            memory[self._nd : self._i_pt] = xa[self._brakes.iq]
        if self._pt_compiled is not None:
            self._compiled_control(xa, controls, memory, integrate=False)
        elif self._pt is not None:
            self._control(xa, controls, memory, memory, memory[self._s_limits], 0.0)
        return memory

    def _next_memory(self, xa, controls, memory, deflections, anchors) -> np.ndarray:
        """The memory for the next step: the tire deflections and brake anchors advanced, the
        battery's charge after the torques of this step, the motor controller on x_n (its torques
        act from the next step: an inverter's one-period lag)."""
        nxt = np.empty(self.memory_size)
        nxt[0] = 1.0
        new = nxt[1:]
        new[:] = memory
        new[: self._nd] = deflections
        new[self._nd : self._i_pt] = anchors
        if self._pt_compiled is not None:
            self._compiled_control(xa, controls, new, integrate=True)
            return nxt
        if self._pt is None:
            return nxt
        limits = memory[self._s_limits]  # the limits before this step's charge: the controller's
        if self._battery is not None:
            soc_new, limits_new = self._battery.step(memory[self._i_soc], memory[self._s_pt_ch])
            new[self._i_soc] = soc_new
            new[self._s_limits] = limits_new
        self._control(xa, controls, memory, new, limits, self._dt)
        return nxt

    def _compiled_control(self, xa, controls, new: np.ndarray, integrate: bool) -> None:
        """The battery step (when ``integrate``) and the motor controller compiled, on ``new`` in
        place: it holds the memory before the step and is given the memory after it."""
        steer, throttle, pedal = controls
        limits = new[self._s_limits] if self._battery is not None else self._no_limits
        self._pt_compiled.step(
            xa,
            steer,
            throttle,
            pedal,
            self._no_head,
            new[: self._n_internal],
            new[self._s_torques],
            new[self._s_pt_ch],
            limits,
            self._dt,
            integrate,
            self._i_pt,
            self._i_soc,
        )

    def _control(self, xa, controls, memory, new, limits, dt: float) -> None:
        """The motor controller on x_n with the controller memory in ``memory``: its torques, channels
        and new memory into ``new`` (``dt`` 0: nothing integrated)."""
        pt = self._pt
        steer, throttle, pedal = controls
        n = self._n_pt
        i = self._i_pt
        out, tv_int, tc_int = pt.compute(
            xa,
            throttle,
            pedal,
            steer,
            float(memory[i]),
            tuple(memory[i + 1 : i + 1 + n].tolist()),
            dt,
            ax_state=(float(memory[i + 1 + n]), float(memory[i + 2 + n])),
            power_limits_W=limits if self._battery is not None else None,
        )
        new[self._s_torques] = out[:n]
        new[self._s_pt_ch] = out[n:]
        new[i] = tv_int
        new[i + 1 : i + 1 + n] = tc_int
        new[i + 1 + n : i + 3 + n] = pt.last_ax_state

    def _memory_now(self, context) -> np.ndarray:
        a, b = self._at["internal"][0], self._at["battery_limits_W"][1]
        return self._step_port.Eval(context)[a:b]

    def _out_battery(self, context, output) -> None:
        memory = self._memory_now(context)
        if self._pt_compiled is not None:
            self._pt_compiled.battery_channels(
                float(memory[self._i_soc]), memory[self._s_pt_ch], memory[self._s_limits], output.get_mutable_value()
            )
            return
        output.SetFromVector(
            self._battery.channels(float(memory[self._i_soc]), memory[self._s_pt_ch], memory[self._s_limits])
        )

    # -- the tire forces as spatial forces, on demand ----------------------------------------------------
    def _calc_spatial(self, context, output) -> None:
        """The tire forces as ExternallyAppliedSpatialForce at the contact points (for drawing, not for the plant)."""
        x = self._inputs_port.Eval(context)[: self._in["plant_state"][1]]
        a, b = self._at["tire_forces"]
        forces = self._step_port.Eval(context)[a:b]
        out = []
        for k, wheel in enumerate(self._wheels):
            r = forces[N_FORCE * k : N_FORCE * (k + 1)]
            if np.isnan(r[0]):  # off the ground
                continue
            ext = _ExternalForce()
            ext.body_index = wheel.body_index
            ext.p_BoBq_B = wheel.rotation(x).T @ np.asarray(r[6:9])
            ext.F_Bq_W = SpatialForce(np.asarray(r[0:3]), np.asarray(r[3:6]))
            out.append(ext)
        output.set_value(out)


class WholeCarForces(Diagram):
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
            in this system's memory, updated at the same instant as the separate system updates
            them), or None.
        compiled_tires: use the numba-compiled tires (:mod:`fst_drake.tires.compiled`), suspension
            (:mod:`fst_drake.forces.compiled_suspension`), aero and reaction sums
            (:mod:`fst_drake.forces.compiled_wrenches`) and motor controller with the battery
            (:mod:`fst_drake.forces.compiled_powertrain`) where they apply; False: always the Python models.

    Input ports: ``plant_state``, ``controls`` (steering-wheel angle rad, throttle
    0..1, brake pedal N), and as declared ``aero_state``.
    Output ports: ``generalized_force`` (nv, to the plant's applied generalized
    force), ``tire_channels``, ``suspension_channels``, ``brake_channels``; with a
    powertrain ``wheel_torques`` (to the plant's actuation) and
    ``powertrain_channels``; with a battery ``battery_channels`` and
    ``battery_limits_W``; and ``tire_spatial_forces`` (the tire forces as the
    plant's spatial-force list, only for drawing, e.g. the live view).

    Inside: the computation (:class:`_WholeCarCore`, one Python call a step: its
    ``step`` output), a multiplexer that joins its inputs, a demultiplexer that hands the step vector's parts to the
    ports above, and a zero-order hold at the plant's step that keeps the memory
    (tire deflections, brake anchors, the controller's integrals, the state of
    charge, the torques for the next step) and feeds it back: both in C++.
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
        core = _WholeCarCore(car, tire_set, powertrain, aero_point_C, battery, compiled_tires)
        core.set_name("car_forces_step")
        builder = DiagramBuilder()
        builder.AddSystem(core)
        # The step vector's parts to the ports (a part of size 0 is not on this car: no port).
        present = [(name, size) for name, size in core.parts() if size > 0]
        split = builder.AddSystem(Demultiplexer([size for _, size in present]))
        split.set_name("car_forces_parts")
        builder.Connect(core.GetOutputPort("step"), split.get_input_port())
        port = {name: split.get_output_port(i) for i, (name, _) in enumerate(present)}
        hold = builder.AddSystem(ZeroOrderHold(float(car.time_step), core.memory_size))
        hold.set_name("car_forces_memory")
        builder.Connect(port["next_memory"], hold.get_input_port())
        join = builder.AddSystem(Multiplexer([size for _, size in core.input_parts]))
        join.set_name("car_forces_inputs")
        builder.Connect(join.get_output_port(), core.GetInputPort("inputs"))
        for i, (name, _) in enumerate(core.input_parts):
            if name == "held":
                builder.Connect(hold.get_output_port(), join.get_input_port(i))
            else:
                builder.ExportInput(join.get_input_port(i), name)
        for name in ("generalized_force", "tire_channels", "suspension_channels", "brake_channels"):
            builder.ExportOutput(port[name], name)
        if powertrain is not None:
            builder.ExportOutput(port["wheel_torques"], "wheel_torques")
            builder.ExportOutput(port["powertrain_channels"], "powertrain_channels")
        if battery is not None:
            builder.ExportOutput(port["battery_limits_W"], "battery_limits_W")
            builder.ExportOutput(core.GetOutputPort("battery_channels"), "battery_channels")
        builder.ExportOutput(core.GetOutputPort("tire_spatial_forces"), "tire_spatial_forces")
        builder.BuildInto(self)
        self.core = core

    # -- names -------------------------------------------------------------------------------------
    def channel_names(self, group: str) -> list[str]:
        """The names of one channel output (``tire``, ``suspension``, ``brake``, ``powertrain``, ``battery``)."""
        c = self.core
        if group == "tire":
            return c._tires.channel_names()
        if group == "suspension":
            return c._susp.channel_names()
        if group == "brake":
            return list(BRAKE_CHANNELS)
        if group == "powertrain":
            return c._pt.channel_names() if c._pt is not None else []
        if group == "battery":
            return c._battery.channel_names() if c._battery is not None else []
        raise KeyError(group)

    @property
    def has_brakes(self) -> bool:
        return self.core._brakes is not None

    @property
    def has_powertrain(self) -> bool:
        return self.core._pt is not None

    @property
    def has_reaction(self) -> bool:
        """True when the motors sit in the chassis (their reaction goes through the driveshafts)."""
        return bool(self.core._reaction)

    @property
    def tire_set(self) -> TireSet:
        return self.core._tires
