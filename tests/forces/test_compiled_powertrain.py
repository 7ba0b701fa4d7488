"""The numba-compiled motor controller and battery step give the Python model's numbers, bit for bit.

Independent reference: :meth:`PowertrainSystem.compute` and :meth:`BatterySystem.step` (the
Python controller and pack, held to their physics by test_powertrain_physics.py,
test_traction_control.py, test_torque_vectoring.py, test_motor_efficiency.py and
test_battery*.py) on the same random states and inputs, for both built-in cars with their own
options and with every other option of the powertrain file switched on (traction control,
regeneration, equal and vectored torque split, load and equal axle split, an efficiency map),
under power limits from generous to a few kW (the power cap acting, both ways). Each case
counts that the branch it is meant to reach was reached.
"""

from __future__ import annotations

import dataclasses as dc
import sys
from pathlib import Path

import numpy as np
import pytest
from pydrake.systems.framework import BasicVector, DiagramBuilder, LeafSystem

pytest.importorskip("numba")

from fst_drake.assembly.car_diagram import build_car_diagram  # noqa: E402
from fst_drake.events.initial import place, settled_state  # noqa: E402
from fst_drake.forces.battery_system import BatterySystem, make_battery_system  # noqa: E402
from fst_drake.forces.compiled_powertrain import compile_powertrain  # noqa: E402
from fst_drake.forces.powertrain import PowertrainSystem, make_powertrain_system  # noqa: E402
from fst_drake.plant.builder import build_car  # noqa: E402
from fst_drake.tires.compiled import numba_available  # noqa: E402
from fst_drake.vehicle.battery_def import BatteryDef  # noqa: E402
from fst_drake.vehicle.motor_map_def import EfficiencyMapDef  # noqa: E402
from fst_drake.vehicle.vehicle import load_vehicle  # noqa: E402

pytestmark = pytest.mark.skipif(not numba_available(), reason="FST_DRAKE_NUMBA=0: no compiled path to compare")
REPO = Path(__file__).resolve().parents[2]
DT = 0.002
# A map of the usual shape (poor at low torque and speed), spanning both cars' motors.
SHAPED = EfficiencyMapDef(
    torque_Nm=[0.0, 10.0, 40.0, 120.0],
    speed_rpm=[0.0, 2000.0, 7000.0, 20000.0],
    efficiency=[[0.60, 0.70, 0.80, 0.78], [0.70, 0.85, 0.90, 0.88], [0.75, 0.94, 0.95, 0.93], [0.70, 0.90, 0.92, 0.9]],
)


@pytest.fixture(scope="module", params=["fst05e", "ev4wd"])
def car(request):
    vehicle = load_vehicle(REPO / "models" / request.param)
    return request.param, build_car(DiagramBuilder(), vehicle, time_step=DT)


def _variants(d):
    """The car's own powertrain, then every option of the file switched the other way."""
    on = dict(
        traction_control=dc.replace(d.traction_control, enabled=True),
        regen=dc.replace(d.regen, enabled=True),
    )
    split = "equal" if d.torque_split == "torque_vectoring" else "torque_vectoring"
    yield "own", d
    yield "tc+regen", dc.replace(d, **on)
    yield "other split", dc.replace(d, torque_split=split, **on)
    yield "equal axles", dc.replace(d, axle_split="equal", **on)
    mapped = dc.replace(d.motor, efficiency_map=SHAPED)
    yield "efficiency map", dc.replace(d, motor=mapped, regen=dc.replace(d.regen, enabled=False))
    yield "efficiency map, tc+regen", dc.replace(d, motor=mapped, **on)
    # No integral gains: the anti-windup and integral clamps' other branch.
    tv = dc.replace(d.torque_vectoring, ki_yaw_moment_Nm_per_rad=0.0)
    tc = dc.replace(on["traction_control"], ki_Nm_per_rad=0.0)
    yield "no integral gains", dc.replace(d, torque_vectoring=tv, traction_control=tc, regen=on["regen"])


def _random_state(rng, lay, pt: PowertrainSystem, radius: float) -> np.ndarray:
    """A car state: chassis yawed, slightly rolled and pitched, moving (either way, or standing), wheels
    spinning near rolling (with slip of either sign, some locked, some spun up past the motor's top speed)."""
    x = np.zeros(lay.nq + lay.nv)
    q = np.array([1.0, *rng.normal(0.0, 0.03, 2), rng.normal(0.0, 1.0)]) * rng.uniform(0.98, 1.02)
    x[lay.chassis_q[:4]] = q
    speed = rng.choice([0.0, rng.uniform(-3.0, 3.0), rng.uniform(0.0, 35.0)])
    yaw = rng.uniform(-np.pi, np.pi)
    v = lay.chassis_v
    x[v[3]], x[v[4]], x[v[5]] = speed * np.cos(yaw), speed * np.sin(yaw), rng.normal(0.0, 0.1)
    x[v[0]], x[v[1]], x[v[2]] = rng.normal(0.0, 0.1), rng.normal(0.0, 0.1), rng.normal(0.0, 1.0)
    for iv in pt._iv:
        kind = rng.integers(8)
        x[iv] = (
            0.0
            if kind == 0
            else rng.uniform(80.0, 140.0)
            if kind == 1
            else abs(speed) / radius * (1.0 + rng.normal(0.0, 0.1)) + rng.normal(0.0, 1.0)
        )
    return x


def test_compiled_controller_equals_the_python_one(car):
    name, model = car
    base = make_powertrain_system(model)
    battery = make_battery_system(base, model)
    lay = model.layout
    rng = np.random.default_rng(7)
    for label, d in _variants(model.vehicle.powertrain):
        pt = PowertrainSystem(lay, d, base._geo, DT)
        compiled = compile_powertrain(pt, battery)
        assert compiled is not None, label
        n = len(pt.driven_corners)
        seen = dict(capped=0, regen=0, regen_capped=0, tc=0, tv=0, tv_clamped=0)
        for _ in range(800):
            x = _random_state(rng, lay, pt, base._geo.wheel_radius_m)
            throttle = rng.uniform(-0.1, 1.1)
            brake = 0.0 if rng.random() < 0.7 else rng.uniform(0.0, 600.0)
            steer = rng.choice([0.0, rng.normal(0.0, 1.5)])
            tv_int = rng.normal(0.0, 0.1)
            tc_int = tuple(rng.choice([0.0, rng.uniform(0.0, 0.2)]) for _ in range(n))
            dt = DT if rng.random() < 0.9 else 0.0
            ax = (rng.normal(0.0, 10.0), rng.normal(0.0, 10.0))
            limits = None if rng.random() < 0.3 else (rng.uniform(0.0, 9e4), rng.uniform(0.0, 4e4))
            want = pt.compute(x, throttle, brake, steer, tv_int, tc_int, dt, ax_state=ax, power_limits_W=limits)
            got = compiled.compute(x, throttle, brake, steer, tv_int, tc_int, dt, ax, limits)
            np.testing.assert_array_equal(got[0], np.array(want[0]), err_msg=label)
            assert got[1] == want[1] and got[2] == want[2] and got[3] == pt.last_ax_state, label
            ch = dict(zip(pt.channel_names(), want[0][n:]))
            t_mot = [ch[f"{c}_motor_torque_Nm"] for c in pt.driven_corners]
            seen["capped"] += ch["power_limit_factor_frac"] < 1.0
            seen["regen"] += min(t_mot) < 0.0
            regen_limit = d.accumulator.regen_power_limit_W
            if limits is not None:
                regen_limit = min(regen_limit, limits[1])
            seen["regen_capped"] += abs(ch["battery_power_W"] + regen_limit) <= 1e-6 * regen_limit
            seen["tc"] += any(a > b for a, b in zip(want[2], tc_int))  # a wheel over its slip target
            seen["tv"] += ch["tv_yaw_moment_Nm"] != 0.0
            seen["tv_clamped"] += abs(ch["tv_yaw_moment_Nm"]) == d.torque_vectoring.max_yaw_moment_Nm
        # Traction control cuts most torques below the power limit: fewer capped cases with it.
        assert seen["capped"] > (3 if d.traction_control.enabled else 50), (label, seen)
        if d.regen.enabled:
            assert seen["regen"] > 50 and seen["regen_capped"] > 20, (label, seen)
        else:
            assert seen["regen"] == 0, (label, seen)
        if d.traction_control.enabled:
            assert seen["tc"] > 100, (label, seen)
        if d.torque_split == "torque_vectoring":
            assert seen["tv"] > 100 and seen["tv_clamped"] > 10, (label, seen)


def test_compiled_battery_step_equals_the_python_one(car):
    """The pack's step and channels over its whole range: empty to full, discharging past its maximum power, charging
    into its voltage limit and above its no-regeneration state of charge."""
    name, model = car
    pt = make_powertrain_system(model)
    pack = model.vehicle.powertrain.accumulator.battery
    if pack is None:  # the ev4wd has none: the fst05e's pack on it
        pack = load_vehicle(REPO / "models" / "fst05e").powertrain.accumulator.battery
    names = pt.channel_names()
    rng = np.random.default_rng(11)
    for d in (pack, dc.replace(pack, regen_max_soc=0.9), dc.replace(pack, interconnect_resistance_ohm=0.5)):
        assert isinstance(d, BatteryDef)
        battery = BatterySystem(d, names, DT)
        compiled = compile_powertrain(pt, battery)
        i_power = names.index("battery_power_W")
        channels = np.zeros(len(names))
        beyond = 0
        for _ in range(2000):
            soc = rng.choice([0.0, 1.0, rng.uniform(-0.05, 1.05)])
            power = rng.choice([0.0, rng.uniform(-6e4, 3e5)])
            channels[i_power] = power
            want = battery.step(soc, channels)
            got = compiled.battery_step(soc, power)
            assert got == want
            channels[: 2 * len(pt.driven_corners)] = rng.uniform(-20000.0, 20000.0, 2 * len(pt.driven_corners))
            limits = rng.uniform(0.0, 9e4, 2)
            want_ch = battery.channels(soc, channels, limits)
            np.testing.assert_array_equal(compiled.battery_channels(soc, channels, limits), np.array(want_ch))
            e = battery.battery.ocv(soc)
            beyond += e * e < 4.0 * battery.battery.resistance_ohm * power
        assert beyond > 10  # past the pack's maximum power: the held operating point


class _Controls(LeafSystem):
    """Driver outputs held in its state (entries 0-2, as DriverSystem, and one more the diagram ignores),
    so a test can set them per trial."""

    def __init__(self):
        super().__init__()
        group = self.DeclareDiscreteState(4)
        self.DeclareStateOutputPort("discrete_state", group)
        for i, name in enumerate(("steering_wheel_rad", "throttle", "brake_pedal_N")):
            self.DeclareVectorOutputPort(
                name, 1, lambda ctx, out, i=i: out.SetFromVector(ctx.get_discrete_state_vector().value()[i : i + 1])
            )


@pytest.fixture(scope="module", params=["fst05e", "ev4wd"])
def diagram(request):
    vehicle = load_vehicle(REPO / "models" / request.param)
    driver = _Controls()
    cd = build_car_diagram(vehicle, time_step=DT, driver=driver)
    return request.param, vehicle, cd, driver


def _both(core, cctx, calc, size):
    """``calc`` (the core's ``_calc_step`` or ``_out_battery``) at the context, with the compiled
    powertrain and with the Python path (called directly: a port's cache would answer the second)."""
    compiled = core._pt_compiled
    out = []
    for which in (compiled, None):
        value = BasicVector(size)
        core._pt_compiled = which
        try:
            calc(cctx, value)
        finally:
            core._pt_compiled = compiled
        out.append(value.get_value().copy())
    return out


def test_whole_car_step_compiled_equals_python(diagram):
    """The whole-car force system's step (controller, battery and memory: the next memory it hands
    its hold, from a held memory and, in a fresh context, from the initial one) and its battery
    channels, compiled and in Python, on random states and memories."""
    name, vehicle, cd, driver = diagram
    core = cd.systems["car_forces"].core
    assert core._pt_compiled is not None
    hold = cd.systems["car_forces"].GetSubsystemByName("car_forces_memory")
    ctx = cd.diagram.CreateDefaultContext()
    cctx, pctx = core.GetMyContextFromRoot(ctx), cd.plant.GetMyContextFromRoot(ctx)
    hctx, dctx = hold.GetMyContextFromRoot(ctx), driver.GetMyContextFromRoot(ctx)
    lay = cd.car.layout
    settled = settled_state(vehicle, True, DT)
    rng = np.random.default_rng(5)
    n, n_ch = core._pt.state_layout
    a, b = core._at["next_memory"]
    for _ in range(40):
        x = place(settled, cd.car, speed=rng.uniform(0.0, 25.0))
        x[lay.nq :] += rng.normal(0.0, 0.5, lay.nv)
        cd.plant.SetPositionsAndVelocities(pctx, x)
        dctx.SetDiscreteState(np.array([rng.normal(0.0, 1.0), rng.uniform(0.0, 1.0), rng.choice([0.0, 300.0]), 0.0]))
        memory = core._default.copy()
        i = core._i_pt
        memory[i : i + 3 + n] = rng.normal(0.0, 0.2, 3 + n)
        if core._battery is not None:
            memory[core._i_soc] = rng.uniform(0.0, 1.0)
            memory[core._s_limits] = rng.uniform(0.0, 9e4, 2)
        memory[core._s_pt_ch] = rng.uniform(-3e4, 8e4, n_ch)
        for flag in (1.0, 0.0):  # a held memory, then a fresh context's first step
            hctx.SetDiscreteState(np.concatenate(([flag], memory)))
            got, want = _both(core, cctx, core._calc_step, core._n_step)
            np.testing.assert_array_equal(got, want, err_msg=f"{name} flag {flag}")
            assert not np.array_equal(got[a + 1 :][core._s_pt_ch], memory[core._s_pt_ch])  # the controller ran
        if core._battery is not None:
            hctx.SetDiscreteState(np.concatenate(([1.0], memory)))
            got, want = _both(core, cctx, core._out_battery, len(core._battery.channel_names()))
            np.testing.assert_array_equal(got, want)


def test_compiled_sum_is_pythons_sum():
    """The kernels' float sum is the running Python's ``sum`` (plain left to right before 3.12,
    compensated from 3.12), signed zeros included, on sums that lose digits."""
    import fst_drake.forces.compiled_powertrain as cp

    cp._compiled()
    rng = np.random.default_rng(2)
    neumaier = int(sys.version_info >= (3, 12))
    for _ in range(5000):
        n = int(rng.integers(1, 5))
        values = np.array(
            [
                rng.choice([0.0, -0.0, rng.uniform(-1e5, 1e5), rng.normal() * 10.0 ** rng.integers(-20, 20)])
                for _ in range(n)
            ]
        )
        want = sum(values.tolist())
        got = cp._fsum(values, n, neumaier)
        assert got == want and np.copysign(1.0, got) == np.copysign(1.0, want)
